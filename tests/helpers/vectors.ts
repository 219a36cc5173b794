import { seededRandom } from './random';
import type { Vec3 } from '@shoal/reference';

/** Seeded unit vectors, uniform on the sphere. */
export function unitVectors(n: number, seed: number): Vec3[] {
  const random = seededRandom(seed);
  return Array.from({ length: n }, () => {
    const z = 2 * random() - 1;
    const phi = 2 * Math.PI * random();
    const r = Math.sqrt(1 - z * z);
    return [r * Math.cos(phi), r * Math.sin(phi), z];
  });
}

/** Packs vectors (up to 4 components each) as one vec4 per evaluation. */
export function pack(vectors: ReadonlyArray<ReadonlyArray<number>>): Float32Array {
  const out = new Float32Array(vectors.length * 4);
  vectors.forEach((v, i) => out.set(v.slice(0, 4), i * 4));
  return out;
}

/** Float64 results packed like the GPU's output (one vec4 per evaluation, unused lanes 0). */
export function packExpected(vectors: ReadonlyArray<ReadonlyArray<number>>): Float64Array {
  const out = new Float64Array(vectors.length * 4);
  vectors.forEach((v, i) => out.set(v.slice(0, 4), i * 4));
  return out;
}
