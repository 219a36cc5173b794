// Stratified sample positions in a pixel: an n × n grid of cells, one jittered point in each
// (the variance of a stratified estimate falls faster than of n² independent points where the
// integrand is smooth within cells). Deterministic: seeded by pixel, pass and set.

/** mulberry32, a small seeded PRNG uniform in [0, 1). */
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

/** A seed from a pixel index, a pass and a sample set: independent streams for each. */
export function sampleSeed(pixel: number, pass: number, set: number): number {
  let h = Math.imul(pixel ^ 0x9e3779b9, 0x85ebca6b) ^ Math.imul(pass + 1, 0xc2b2ae35) ^ Math.imul(set + 7, 0x27d4eb2f);
  h ^= h >>> 16;
  return Math.imul(h, 0x7feb352d) >>> 0;
}

/** Calls `visit(dx, dy)` for n × n stratified points in the unit pixel square. */
export function stratified(n: number, seed: number, visit: (dx: number, dy: number) => void): void {
  const next = seededRandom(seed);
  for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) visit((i + next()) / n, (j + next()) / n);
}
