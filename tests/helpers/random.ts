/** Deterministic inputs: mulberry32, a small seeded PRNG (uniform in [0,1)). */
export function seededRandom(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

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
