// The inputs each chunk function is evaluated on: per parameter name, the domain it is meant for
// (unit vectors for directions, [0, 1] for cosines and colours, exact integers for the hash), so
// both paths are compared where the shading uses them. Deterministic: the same on every run.
export type GlslType = 'float' | 'vec2' | 'vec3' | 'vec4' | 'bool';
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
  m: [7, 289], x: 'integer1e4',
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

/** `count` values of parameter `name` of `type`, each as 4 floats (unused components 0). */
export function inputsFor(fn: string, name: string, type: GlslType, count: number, seed: number): Float32Array {
  const next = random(seed);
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
