// shoal_caustics against an independent model of the same light: the sun's rays traced forward in
// float64, refracted through the unfiltered ripple normals (@shoal/reference's fbm) and counted
// where they land on the bed. The chunk works backward, from a bed point to the surface point
// that lit it; the two agree only if both follow the light.
import { resolveChunks } from '@shoal/shaders';
import { fbmGradFiltered, refractRay } from '@shoal/reference';
import { useEvaluator } from '../helpers/gpu';

const gpu = useEvaluator();
const source = resolveChunks(['caustics/caustics.glsl']);

type Vec3 = [number, number, number];
const unit = (v: Vec3): Vec3 => v.map((c) => c / Math.hypot(...v)) as Vec3;
// the lake's ripples (normalStrength 0.12 at rippleScale 0.35, three octaves) under a sun 22° from
// the zenith; and rougher ones (0.1) under a sun 53° from it
const LAKE = { slope: 0.12 * 0.35, sun: unit([0.3, 0.9, 0.2]) };
const ROUGH = { slope: 0.1, sun: unit([0.8, 0.6, 0]) };
type Light = typeof LAKE;
const IOR = 1.333;
const SLICE = 1.3;
// the bed patch compared: PATCH² noise cells, in CELLS² cells
const PATCH = 4;
const CELLS = 32;
const CELL = PATCH / CELLS;

/** The refracted sun ray's run along the plane per unit of depth, through a surface of normal n: float64. */
function runThrough(n: Vec3, { sun }: Light): [number, number] {
  const ray = refractRay([-sun[0], -sun[1], -sun[2]], unit(n), 1 / IOR)!;
  return [ray[0] / -ray[1], ray[2] / -ray[1]];
}

/** The same leaving the rippled surface at (x, z): the normal from the unfiltered fbm's gradient. */
function run(x: number, z: number, light: Light): [number, number] {
  const g = fbmGradFiltered(x, z, SLICE, 3, 2, 0.5, 0).sum;
  return runThrough([-light.slope * g[1], 1, -light.slope * g[2]], light);
}

/** Light per cell of the patch at `depth` (noise cells), rays sent from a grid `spacing` apart: 1 is flat water's. */
function tracedForward(depth: number, spacing: number, light: Light): Float64Array {
  const cells = new Float64Array(CELLS * CELLS);
  // wider than the farthest a ray runs at these depths (0.1 noise cells)
  const margin = 0.25;
  const n = Math.round((PATCH + 2 * margin) / spacing);
  for (let i = 0; i < n; i++) {
    for (let j = 0; j < n; j++) {
      const x = -margin + (i + 0.5) * spacing;
      const z = -margin + (j + 0.5) * spacing;
      const [dx, dz] = run(x, z, light);
      const cx = Math.floor((x + depth * dx) / CELL);
      const cz = Math.floor((z + depth * dz) / CELL);
      if (cx >= 0 && cz >= 0 && cx < CELLS && cz < CELLS) cells[cz * CELLS + cx]! += (spacing * spacing) / (CELL * CELL);
    }
  }
  return cells;
}

/** The chunk's ratio averaged over each cell (8 × 8 points, stratified): float32 on the GPU. */
function chunkPerCell(depth: number, light: Light): Float64Array {
  const k = 8;
  const inputs = new Float32Array(CELLS * CELLS * k * k * 4);
  let w = 0;
  for (let cz = 0; cz < CELLS; cz++) {
    for (let cx = 0; cx < CELLS; cx++) {
      for (let a = 0; a < k; a++) {
        for (let b = 0; b < k; b++) {
          inputs[w++] = (cx + (a + 0.5) / k) * CELL;
          inputs[w++] = (cz + (b + 0.5) / k) * CELL;
          inputs[w++] = depth;
          inputs[w++] = 0;
        }
      }
    }
  }
  const out = gpu.evaluate({ source, expression: `vec4(shoal_caustics(x.xy, ${SLICE.toFixed(2)}, ${light.slope.toFixed(6)}, x.w, x.z, ${vec3(light.sun)}, ${IOR}), 0.0, 0.0, 0.0)`, inputs });
  const cells = new Float64Array(CELLS * CELLS);
  for (let i = 0; i < CELLS * CELLS * k * k; i++) cells[Math.floor(i / (k * k))]! += out[i * 4]! / (k * k);
  return cells;
}

const vec3 = (v: Vec3): string => `vec3(${v.map((c) => c.toFixed(8)).join(', ')})`;
const mean = (a: Float64Array): number => a.reduce((s, v) => s + v, 0) / a.length;

// the depth the chunk holds the pattern at (its SHOAL_CAUSTICS_FOCUS over slope · s · (2³ − 1))
function heldDepth(light: Light): number {
  const flat = runThrough([0, 1, 0], light);
  const x = runThrough([-1e-2, 1, 0], light);
  const z = runThrough([0, 1, -1e-2], light);
  const s = Math.max(Math.hypot(x[0] - flat[0], x[1] - flat[1]), Math.hypot(z[0] - flat[0], z[1] - flat[1])) / 1e-2;
  return 0.022 / (light.slope * s * 7);
}

/** The smallest determinant of the surface-to-bed map's Jacobian over the patch at `depth`, in float64: > 0, one-to-one. */
function leastDeterminant(depth: number, light: Light): number {
  const h = 1e-5;
  let least = Infinity;
  for (let x = 0; x < PATCH; x += 1 / 64) {
    for (let z = 0; z < PATCH; z += 1 / 64) {
      const r = run(x, z, light);
      const rx = run(x + h, z, light);
      const rz = run(x, z + h, light);
      const a = 1 + (depth * (rx[0] - r[0])) / h;
      const b = (depth * (rz[0] - r[0])) / h;
      const c = (depth * (rx[1] - r[1])) / h;
      const d = 1 + (depth * (rz[1] - r[1])) / h;
      least = Math.min(least, a * d - b * c);
    }
  }
  return least;
}

/** Pearson's correlation of two patterns over the patch's cells. */
function correlation(a: Float64Array, b: Float64Array): number {
  const [ma, mb] = [mean(a), mean(b)];
  let ab = 0;
  let aa = 0;
  let bb = 0;
  for (let i = 0; i < a.length; i++) {
    ab += (a[i]! - ma) * (b[i]! - mb);
    aa += (a[i]! - ma) ** 2;
    bb += (b[i]! - mb) ** 2;
  }
  return ab / Math.sqrt(aa * bb);
}

/** How far the chunk's cells are from the traced ones: mean and worst absolute difference, and the traced pattern's own contrast. */
function compared(chunk: Float64Array, forward: Float64Array): { mean: number; worst: number; contrast: number; gain: number } {
  let sum = 0;
  let worst = 0;
  let contrast = 0;
  let along = 0;
  let square = 0;
  for (let i = 0; i < forward.length; i++) {
    const d = Math.abs(chunk[i]! - forward[i]!);
    sum += d;
    worst = Math.max(worst, d);
    contrast += Math.abs(forward[i]! - 1);
    along += (chunk[i]! - 1) * (forward[i]! - 1);
    square += (forward[i]! - 1) ** 2;
  }
  // gain: the least-squares slope of the chunk's pattern on the traced one (1: the same strength)
  return { mean: sum / forward.length, worst, contrast: contrast / forward.length, gain: along / square };
}

describe('shoal_caustics', () => {
  it.each([
    ['the lake\'s ripples', LAKE],
    ['rougher ripples under a lower sun', ROUGH],
  ])('before the light first focuses, is the light the sun\'s rays traced forward bring to each patch of the bed (%s), and makes none', (_, light) => {
    const held = heldDepth(light);
    // at 0.8 of the held depth (0.2 noise cells, 0.57 m, for the lake's): in float64 the map from
    // surface to bed is one-to-one there, and still at the held depth
    const depth = 0.8 * held;
    expect(leastDeterminant(held, light)).toBeGreaterThan(0);
    const forward = tracedForward(depth, 0.005, light);
    const chunk = chunkPerCell(depth, light);
    const { mean: off, worst, contrast, gain } = compared(chunk, forward);
    // the pattern has contrast, and the chunk follows it cell by cell, as strong: measured 0.095, 0.011, 0.049, 0.99 (lake) and 0.077, 0.011, 0.047, 1.00
    expect(contrast).toBeGreaterThan(0.05);
    expect(off).toBeLessThan(0.2 * contrast);
    expect(worst).toBeLessThan(0.12);
    expect(Math.abs(gain - 1)).toBeLessThan(0.05);
    // the light that reaches the patch, the same as under flat water
    expect(Math.abs(mean(forward) - 1)).toBeLessThan(0.01);
    expect(Math.abs(mean(chunk) - 1)).toBeLessThan(0.01);
  });

  it.each([
    ['twice the held depth', 2],
    ['four times', 4],
  ])('deeper (%s), focuses as at the held depth but lies where the light entered: nearer the light traced to the true depth than that pattern left in place', (_, times) => {
    const held = heldDepth(LAKE);
    // half as deep again, the map folds (float64; here it first does at 1.34 of it): holding is needed
    expect(leastDeterminant(1.5 * held, LAKE)).toBeLessThan(0);
    const depth = times * held;
    const deep = chunkPerCell(depth, LAKE);
    const inPlace = chunkPerCell(held, LAKE);
    const truth = tracedForward(depth, 0.005, LAKE);
    // measured 0.97 against 0.38 (twice), 0.86 against −0.09 (four times); the pattern left in place (the chunk before) fails it
    const [r, r0] = [correlation(deep, truth), correlation(inPlace, truth)];
    expect(r).toBeGreaterThan(0.8);
    expect(r).toBeGreaterThan(r0 + 0.4);
    // and it makes no light and loses none
    expect(Math.abs(mean(deep) - 1)).toBeLessThan(0.01);
  });

  it('is 1 at the surface, with the sun below the plane and where the pixel cannot resolve the ripples', () => {
    const inputs = new Float32Array([0.3, 1.7, 0, 0, 0.3, 1.7, 0.5, 0, 0.3, 1.7, 0.5, 500, 2.1, -0.4, 0.2, 0]);
    const out = gpu.evaluate({ source, expression: `vec4(shoal_caustics(x.xy, 1.3, ${LAKE.slope}, x.w, x.z, ${vec3(LAKE.sun)}, 1.333), shoal_caustics(x.xy, 1.3, ${LAKE.slope}, x.w, x.z, vec3(0.6, -0.8, 0.0), 1.333), 0.0, 0.0)`, inputs });
    expect(out[0]).toBe(1);
    expect(out[4 + 1]).toBe(1);
    // unresolved (500 cells a pixel: every octave skipped): flat water's light
    expect(out[8]).toBe(1);
    // resolved, at depth: not flat water's
    expect(Math.abs(out[4]! - 1) + Math.abs(out[12]! - 1)).toBeGreaterThan(0.01);
  });
});
