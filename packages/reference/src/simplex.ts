// Float64 reference of 3D simplex noise, written from Gustavson's "Simplex noise demystified"
// (skew/unskew, corner ranking, radial kernels) with the hashing and gradient set that
// shoal_snoiseGrad documents (permutation (34x²+x) mod 289, 49 gradients on an octahedron,
// Taylor-normalised). Scalar, one corner at a time, exact integer hashing — a different
// implementation of the same function, not a port of the GLSL.

export interface SimplexKernel {
  radius2: number;
  scale: number;
  /**
   * The 2011 code divides its integer hashes by multiplying with a rounded reciprocal in float32,
   * so an exact multiple k·m can floor to k − 1. The legacy variant reproduces that rounding with
   * Math.fround; the corrected one hashes exactly.
   */
  float32Hash: boolean;
}
export const CORRECTED_KERNEL: SimplexKernel = { radius2: 0.5, scale: 105, float32Hash: false };
export const LEGACY_KERNEL: SimplexKernel = { radius2: 0.6, scale: 42, float32Hash: true };

const f = Math.fround;
const mod = (a: number, m: number): number => ((a % m) + m) % m;
/** a mod m as the legacy float32 code computes it: a − floor(fl(a · fl(1/m)))·m. */
const legacyMod = (a: number, m: number): number => a - Math.floor(f(a * f(1 / m))) * m;

function permute(v: number, kernel: SimplexKernel): number {
  const product = (34 * v + 1) * v; // an integer below 2^24: exact in float32 too
  return kernel.float32Hash ? legacyMod(product, 289) : mod(product, 289);
}

/** The gradient for a corner hash: a 7×7 grid over [-1,1]² lifted onto |x|+|y|+|z| = 1. */
function cornerGradient(hash: number, kernel: SimplexKernel): [number, number, number] {
  const seventh = f(1 / 7);
  const j = kernel.float32Hash ? hash - 49 * Math.floor(f(f(hash * seventh) * seventh)) : hash % 49;
  const column = kernel.float32Hash ? Math.floor(f(j * seventh)) : Math.floor(j / 7);
  const row = j - 7 * column;
  let gx: number;
  let gy: number;
  let gz: number;
  if (kernel.float32Hash) {
    // The 2011 float32 sequence, whose rounding decides the fold where |x| + |y| = 1 exactly.
    const step = f(2 * seventh);
    const start = f(f(0.5 * seventh) - 1);
    gx = f(f(column * step) + start);
    gy = f(f(row * step) + start);
    gz = f(f(1 - Math.abs(gx)) - Math.abs(gy));
  } else {
    gx = (2 * column + 0.5) / 7 - 1;
    gy = (2 * row + 0.5) / 7 - 1;
    gz = 1 - Math.abs(gx) - Math.abs(gy);
    // |x| + |y| = 1 exactly must read as z = 0 despite float64 rounding: decide it on the integers.
    if (Math.abs(2 * column - 6.5) + Math.abs(2 * row - 6.5) === 7) gz = 0;
  }
  if (gz <= 0) {
    // Fold the lower half of the octahedron: move x and y one unit towards zero.
    gx -= gx >= 0 ? 1 : -1;
    gy -= gy >= 0 ? 1 : -1;
  }
  const inv = 1.79284291400159 - 0.85373472095314 * (gx * gx + gy * gy + gz * gz);
  return [gx * inv, gy * inv, gz * inv];
}

/** [value, d/dx, d/dy, d/dz] of 3D simplex noise at (x, y, z). */
export function simplexNoiseGrad(x: number, y: number, z: number, kernel: SimplexKernel = CORRECTED_KERNEL): [number, number, number, number] {
  const skew = (x + y + z) / 3;
  const i = Math.floor(x + skew);
  const j = Math.floor(y + skew);
  const k = Math.floor(z + skew);
  const unskew = (i + j + k) / 6;
  const x0 = x - i + unskew;
  const y0 = y - j + unskew;
  const z0 = z - k + unskew;

  // Corner order: step along the largest offset component first, then the middle one, ranked by
  // x ≥ y, y ≥ z, z > x as the shader ranks them (one comparison strict, so a triple tie still
  // picks a proper simplex).
  const first: [number, number, number] = [
    x0 >= y0 && x0 >= z0 ? 1 : 0,
    y0 >= z0 && y0 > x0 ? 1 : 0,
    z0 > x0 && z0 > y0 ? 1 : 0,
  ];
  const second: [number, number, number] = [
    x0 >= y0 || x0 >= z0 ? 1 : 0,
    y0 >= z0 || y0 > x0 ? 1 : 0,
    z0 > x0 || z0 > y0 ? 1 : 0,
  ];
  const corners: Array<[number, number, number]> = [[0, 0, 0], first, second, [1, 1, 1]];

  const cellMod = kernel.float32Hash ? legacyMod : mod;
  const ci = cellMod(i, 289);
  const cj = cellMod(j, 289);
  const ck = cellMod(k, 289);
  let value = 0;
  let dx = 0;
  let dy = 0;
  let dz = 0;
  corners.forEach(([a, b, c], n) => {
    const hash = permute(permute(permute(ck + c, kernel) + cj + b, kernel) + ci + a, kernel);
    const [gx, gy, gz] = cornerGradient(hash, kernel);
    const px = x0 - a + n / 6;
    const py = y0 - b + n / 6;
    const pz = z0 - c + n / 6;
    const m = kernel.radius2 - (px * px + py * py + pz * pz);
    if (m <= 0) return;
    const dot = gx * px + gy * py + gz * pz;
    const m3 = m * m * m;
    value += m3 * m * dot;
    // d/dp (m⁴ dot) = m⁴ g + 4 m³ dot · dm/dp, dm/dp = −2p
    dx += m3 * m * gx - 8 * m3 * dot * px;
    dy += m3 * m * gy - 8 * m3 * dot * py;
    dz += m3 * m * gz - 8 * m3 * dot * pz;
  });
  return [kernel.scale * value, kernel.scale * dx, kernel.scale * dy, kernel.scale * dz];
}

/** Octave sum matching shoal_fbmGrad's definition (its shift per octave included). */
export const FBM_SHIFT: [number, number, number] = [17.13, 31.71, 5.37];
export function fbmGrad(x: number, y: number, z: number, octaves: number, lacunarity: number, gain: number): [number, number, number, number] {
  const sum: [number, number, number, number] = [0, 0, 0, 0];
  for (let k = 0; k < octaves; k++) {
    const f = lacunarity ** k;
    const a = gain ** k;
    const n = simplexNoiseGrad(x * f + k * FBM_SHIFT[0], y * f + k * FBM_SHIFT[1], z * f + k * FBM_SHIFT[2]);
    sum[0] += a * n[0];
    sum[1] += a * f * n[1];
    sum[2] += a * f * n[2];
    sum[3] += a * f * n[3];
  }
  return sum;
}

/** The variance of ∂n/∂x (and of ∂n/∂y) of simplexNoiseGrad over all points, per kernel: noise/fbm-filtered.glsl's SHOAL_SNOISE_GRADIENT_VARIANCE. */
export const SNOISE_GRADIENT_VARIANCE = { corrected: 2.6, legacy: 2.3 } as const;

/**
 * shoal_fbmGradFiltered's definition: fbmGrad with octave k weighted by 1 / (1 + 4 (footprint·f_k)²)
 * and skipped below 1/64; `unresolved` is the gradient variance per axis the weights removed.
 */
export function fbmGradFiltered(x: number, y: number, z: number, octaves: number, lacunarity: number, gain: number, footprint: number, gradientVariance: number = SNOISE_GRADIENT_VARIANCE.corrected): { sum: [number, number, number, number]; unresolved: number } {
  const sum: [number, number, number, number] = [0, 0, 0, 0];
  let unresolved = 0;
  for (let k = 0; k < octaves; k++) {
    const f = lacunarity ** k;
    const a = gain ** k;
    const cells = footprint * f;
    const weight = 1 / (1 + 4 * cells * cells);
    const slope2 = gradientVariance * (a * f) ** 2;
    if (weight < 1 / 64) {
      unresolved += slope2;
      continue;
    }
    const n = simplexNoiseGrad(x * f + k * FBM_SHIFT[0], y * f + k * FBM_SHIFT[1], z * f + k * FBM_SHIFT[2]);
    sum[0] += weight * a * n[0];
    sum[1] += weight * a * f * n[1];
    sum[2] += weight * a * f * n[2];
    sum[3] += weight * a * f * n[3];
    unresolved += (1 - weight * weight) * slope2;
  }
  return { sum, unresolved };
}
