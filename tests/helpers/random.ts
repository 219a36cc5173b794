import { seededRandom } from '@shoal/reference';

/** Deterministic inputs: mulberry32, a small seeded PRNG (uniform in [0,1)), shared with the reference's sampler. */
export { seededRandom };

/** n vec4 inputs with each component uniform in [lo, hi) (one [lo, hi] pair per component). */
export function randomInputs(n: number, ranges: ReadonlyArray<readonly [number, number]>, seed = 1): Float32Array {
  const random = seededRandom(seed);
  const out = new Float32Array(n * 4);
  for (let i = 0; i < n; i++) {
    for (let c = 0; c < 4; c++) {
      const range = ranges[c];
      out[i * 4 + c] = range ? range[0] + (range[1] - range[0]) * random() : 0;
    }
  }
  return out;
}
