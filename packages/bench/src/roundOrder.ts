// The order configurations are drawn in within one round of a timed sweep. A fixed order makes a
// configuration always follow the same one, and what that one leaves behind (a busy rasterizer,
// cold caches) lands on it every round: the floor, drawn first after the heaviest configuration,
// measured 1.01× Shoal's own frame in one run. A different permutation each round turns that into
// noise the median removes; seeded by the round, so runs are repeatable.

/** A permutation of 0 … count − 1 for `round` (Fisher–Yates over a mulberry32 stream). */
export function roundOrder(count: number, round: number): number[] {
  let state = (round * 0x9e3779b9 + 0x6d2b79f5) >>> 0;
  const random = (): number => {
    state = (state + 0x6d2b79f5) >>> 0;
    let t = state;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
  const order = Array.from({ length: count }, (_, i) => i);
  for (let i = count - 1; i > 0; i--) {
    const j = Math.floor(random() * (i + 1));
    [order[i], order[j]] = [order[j]!, order[i]!];
  }
  return order;
}
