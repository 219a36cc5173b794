// The absorption's shore check both engines' tests share: a white bed rising out of flat, still
// water at depth 2 + 0.25 x, seen straight down by an orthographic view `half` units either side,
// `size` pixels wide, through a separate refraction at half size. Each pixel of the middle row over
// the water must lie between its own depth's colour and the colour of the water a texel of that
// pass further out, to 8-bit rounding.

const encode = (v: number): number => (v <= 0.0031308 ? 12.92 * v : 1.055 * v ** (1 / 2.4) - 0.055);

/**
 * How far (8-bit sRGB levels) the middle row's pixels (rows top-down, RGBA) fall outside those
 * bounds at worst (≤ 0: within), and how many channel values were compared. `sigma` per world
 * unit, `transmitted` the share the surface lets through (1 − Fresnel's reflectance).
 */
export function absorptionShoreMiss(pixels: ArrayLike<number>, size: number, half: number, sigma: readonly number[], transmitted: number): { worst: number; compared: number } {
  const shoreDepth = (x: number): number => 2 + 0.25 * x;
  // a texel of the pass at half the view's size
  const texel = (2 * 2 * half) / size;
  const row = size >> 1;
  let worst = -Infinity;
  let compared = 0;
  for (let column = 4; column < size - 4; column++) {
    const x = -half + (2 * half * (column + 0.5)) / size;
    if (shoreDepth(x) <= 0) continue; // the land
    for (let c = 0; c < 3; c++) {
      const lit = (depth: number): number => 255 * encode(transmitted * Math.exp(-sigma[c]! * depth));
      const value = pixels[(row * size + column) * 4 + c]!;
      worst = Math.max(worst, lit(shoreDepth(x + texel)) - 1.5 - value, value - lit(shoreDepth(x)) - 1.5);
      compared++;
    }
  }
  return { worst, compared };
}
