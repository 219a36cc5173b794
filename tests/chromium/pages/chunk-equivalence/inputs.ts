// The inputs each chunk function is evaluated on: per parameter name, the domain it is meant for
// (unit vectors for directions, [0, 1] for cosines and colours, exact integers for the hash), so
// both paths are compared where the shading uses them. Deterministic: the same on every run.
export type GlslType = 'float' | 'vec2' | 'vec3' | 'vec4' | 'bool' | 'mat3' | 'mat4' | 'sampler2D';

/** Rows of the input texture a parameter of `type` takes: a column each for a matrix, none for a sampler (one fixed texture, depthField). */
export function rowsOf(type: GlslType): number {
  return type === 'mat4' ? 4 : type === 'mat3' ? 3 : type === 'sampler2D' ? 0 : 1;
}
type Domain = readonly [number, number] | 'unit' | 'bool' | 'integer289' | 'integer1e4';

const DOMAINS: Record<string, Domain> = {
  facing: 'unit', toEye: 'unit', planeNormal: 'unit', n: 'unit', v: 'unit', N: 'unit', L: 'unit', V: 'unit', n0: 'unit', dir: 'unit', sunDir: 'unit', sunDirection: 'unit',
  below: 'bool', exactFresnel: 'bool',
  cosTheta: [0, 1], n1: [1, 2], n2: [1, 2], ior: [1, 2], alpha: [1, 300], shininess: [1, 300],
  ka: [0, 1], kd: [0, 1], ks: [0, 1], iAmbient: [0, 1], iDiffuse: [0, 1], iSpecular: [0, 2], horizon: [0, 1], zenith: [0, 1], sunColor: [0, 2],
  reflected: [0, 1], behind: [0, 1], waterColor: [0, 1], grass: [0, 1], mud: [0, 1], sand: [0, 1],
  specular: [0, 1], transmittance: [0, 1], slopeVariance: [0, 0.05], footprint: [0, 4], cells: [0, 4], slope: [0, 1], strength: [0, 0.05],
  time: [0, 100], period: [10, 200], speed: [0, 2], scale: [0.1, 4], margin: [0, 0.05], texel: [1e-3, 1e-2], uv: [0, 1], offset: [-0.05, 0.05],
  sigma: [1, 30], amplitude: [-5, 5], base: [-5, 5], seed: [0, 100], noiseScale: [0.01, 1], noiseStrength: [0, 2], minCos: [0, 0.1],
  center: [-20, 20], p: [-8, 8], q: [-20, 20], t: [0, 10], g: [-2, 2], height: [-5, 10], shoreHeight: [-1, 2], blend: [0.1, 2], noise: [-1, 1],
  m: [7, 289], x: 'integer1e4', ndcZ: [-1, 1], z: [-150, -0.2],
};

/** A small deterministic generator (mulberry32). */
function random(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** `count` values of parameter `name` of `type`, each as 4 floats a row (unused components 0); a matrix takes rowsOf(type) rows, column by column. */
export function inputsFor(fn: string, name: string, type: GlslType, count: number, seed: number): Float32Array {
  const next = random(seed);
  if (type === 'mat4') return columns(count, 4, () => perspective(next));
  if (type === 'mat3') return columns(count, 3, () => rotation(next));
  const domain: Domain = fn === 'shoal_simplexPermute' && name === 'x' ? 'integer289' : DOMAINS[name] ?? [-8, 8];
  const size = type === 'float' || type === 'bool' ? 1 : Number(type.slice(3));
  const out = new Float32Array(count * 4);
  for (let i = 0; i < count; i++) {
    const v = [0, 0, 0, 0];
    if (domain === 'unit') {
      let len = 0;
      do {
        for (let c = 0; c < size; c++) v[c] = next() * 2 - 1;
        len = Math.hypot(...v.slice(0, size));
      } while (len < 0.1 || len > 1);
      for (let c = 0; c < size; c++) v[c] = v[c]! / len;
    } else {
      for (let c = 0; c < size; c++) {
        const u = next();
        v[c] = domain === 'bool' ? (u < 0.5 ? 0 : 1)
          : domain === 'integer289' ? Math.floor(u * 289)
          : domain === 'integer1e4' ? Math.floor(u * 2e4) - 1e4
          : domain[0] + (domain[1] - domain[0]) * u;
      }
    }
    out.set(v, i * 4);
  }
  return out;
}

const NEAR = 0.1;
const FAR = 200;

/** A camera's projection (three's layout, column-major): a random field of view and aspect, in OpenGL's depth range or WebGPU's [0, 1]. */
function perspective(next: () => number): { m: number[]; zeroToOne: boolean } {
  const f = 1 / Math.tan((((35 + 40 * next()) * Math.PI) / 180) / 2);
  const aspect = 0.75 + next();
  const zeroToOne = next() < 0.5;
  const [c, d] = zeroToOne ? [-FAR / (FAR - NEAR), (-FAR * NEAR) / (FAR - NEAR)] : [-(FAR + NEAR) / (FAR - NEAR), (-2 * FAR * NEAR) / (FAR - NEAR)];
  return { m: [f / aspect, 0, 0, 0, 0, f, 0, 0, 0, 0, c, -1, 0, 0, d, 0], zeroToOne };
}

/** A random rotation (column-major 3×3), from a random unit quaternion. */
function rotation(next: () => number): { m: number[] } {
  let [x, y, z, w] = [0, 0, 0, 0];
  let len = 0;
  do {
    [x, y, z, w] = [next() * 2 - 1, next() * 2 - 1, next() * 2 - 1, next() * 2 - 1];
    len = Math.hypot(x, y, z, w);
  } while (len < 0.1 || len > 1);
  [x, y, z, w] = [x / len, y / len, z / len, w / len];
  return { m: [1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w), 2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w), 2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y)] };
}

/** `count` matrices of n columns, column j of sample i at row j: [row][sample][4]. */
function columns(count: number, n: number, make: () => { m: number[] }): Float32Array {
  const out = new Float32Array(count * 4 * n);
  for (let i = 0; i < count; i++) {
    const { m } = make();
    for (let j = 0; j < n; j++) out.set(m.slice(j * n, j * n + n), (j * count + i) * 4);
  }
  return out;
}

/** The window depth [0, 1] of a point `distance` in front of the camera (the same in OpenGL's and WebGPU's convention). */
const windowDepth = (distance: number): number => FAR / (FAR - NEAR) - (FAR * NEAR) / ((FAR - NEAR) * distance);

/**
 * The one depth map every function with a sampler2D is given (64², nearest): a scene 3–60 units
 * from the camera, with a band of nothing drawn (depth 1) across its top, as a lake's opaque pass.
 */
export function depthField(size = 64): Float32Array {
  const next = random(424242);
  const out = new Float32Array(size * size * 4);
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size; x++) {
      const distance = 3 + 57 * (0.5 + 0.5 * Math.sin(x * 0.31 + 2.1 * Math.sin(y * 0.17))) * (0.7 + 0.3 * next());
      out[(y * size + x) * 4] = y > size * 0.8 ? 1 : windowDepth(distance);
    }
  }
  return out;
}

/**
 * Inputs for shoal_screenSpaceReflection as a renderer gives them, by parameter: an eye 0.5–10
 * above the water, a water point 2–60 away that it sees (start), that point's mirror direction
 * (dir), the camera's view rotation looking near that point, its projection in either depth
 * convention with the matching ndcFromDepth, no clear depth but 1, the far distance as the reach,
 * and the water's thickness. Rows in the order the function takes them.
 */
export function screenSpaceInputs(count: number): Float32Array {
  const next = random(31337);
  const rows = { start: 0, dir: 1, viewRotation: 2, projection: 5, ndcFromDepth: 9, clearDepth: 10, reach: 11, thickness: 12 };
  const out = new Float32Array(count * 4 * 13);
  const put = (row: number, i: number, v: number[]) => out.set(v, (row * count + i) * 4);
  for (let i = 0; i < count; i++) {
    const height = 0.5 + 9.5 * next();
    const angle = next() * 2 * Math.PI;
    const reach = 2 + 58 * next();
    const start = [Math.cos(angle) * reach, -height, Math.sin(angle) * reach];
    const length = Math.hypot(...start);
    put(rows.start, i, start);
    put(rows.dir, i, [start[0]! / length, height / length, start[2]! / length]);
    // looking at the water point, a little above or below it: forward is −z of the view
    const target = [start[0]! + (next() - 0.5) * 4, start[1]! + (next() - 0.3) * 4, start[2]! + (next() - 0.5) * 4];
    const fl = Math.hypot(...target);
    const back = target.map((t) => -t / fl);
    const right = [back[2]!, 0, -back[0]!];
    const rl = Math.hypot(...right);
    for (let k = 0; k < 3; k++) right[k] = right[k]! / rl;
    const up = [back[1]! * right[2]! - back[2]! * right[1]!, back[2]! * right[0]! - back[0]! * right[2]!, back[0]! * right[1]! - back[1]! * right[0]!];
    // world → view: the rows of the view rotation are the camera's axes, so its columns are their components
    const m = [right[0]!, up[0]!, back[0]!, right[1]!, up[1]!, back[1]!, right[2]!, up[2]!, back[2]!];
    for (let j = 0; j < 3; j++) put(rows.viewRotation + j, i, m.slice(j * 3, j * 3 + 3));
    const { m: p, zeroToOne } = perspective(next);
    for (let j = 0; j < 4; j++) put(rows.projection + j, i, p.slice(j * 4, j * 4 + 4));
    put(rows.ndcFromDepth, i, zeroToOne ? [1, 0] : [2, -1]);
    put(rows.clearDepth, i, [1]);
    put(rows.reach, i, [FAR]);
    put(rows.thickness, i, [0.05]);
  }
  return out;
}
