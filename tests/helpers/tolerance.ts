import { terrainHeight, type TerrainParameters } from '@shoal/reference';

/** float32 machine epsilon, 2^-23: the unit every GPU tolerance below is stated in. */
export const EPS32 = 2 ** -23;

export interface Deviation {
  /** Largest |actual − expected| / bound over all compared values (≤ 1 passes). */
  worstRatio: number;
  worstIndex: number;
  worstActual: number;
  worstExpected: number;
  /** Values whose error exceeded their bound. */
  failures: number;
  count: number;
}

/**
 * Compares GPU results with a float64 reference. `bound(i)` gives the allowed absolute error for
 * value i, so each test states its own (absolute + relative) tolerance and why. NaN or Inf in the
 * actual values always fails.
 */
export function deviation(
  actual: ArrayLike<number>,
  expected: ArrayLike<number>,
  bound: (i: number, expected: number) => number,
  pick: (i: number) => boolean = () => true,
): Deviation {
  if (actual.length !== expected.length) throw new RangeError(`length ${actual.length} vs ${expected.length}`);
  const result: Deviation = { worstRatio: 0, worstIndex: -1, worstActual: NaN, worstExpected: NaN, failures: 0, count: 0 };
  for (let i = 0; i < actual.length; i++) {
    if (!pick(i)) continue;
    const a = actual[i] ?? NaN;
    const e = expected[i] ?? NaN;
    const ratio = Number.isFinite(a) ? Math.abs(a - e) / bound(i, e) : Infinity;
    result.count++;
    if (!(ratio <= 1)) result.failures++;
    if (!(ratio <= result.worstRatio)) {
      result.worstRatio = ratio;
      result.worstIndex = i;
      result.worstActual = a;
      result.worstExpected = e;
    }
  }
  return result;
}

/** `abs + rel·|expected|`, the usual mixed bound. */
export const mixedBound = (abs: number, rel: number) => (_: number, expected: number) => abs + rel * Math.abs(expected);

/**
 * How far shoal_terrainHeight in float32 may be from the float64 height at (x, y). The noise
 * lookups carry shoal_snoiseGrad's float32 error, which grows with the size of their coordinates q
 * (noise.test.ts: 3·8·EPS32·|q| + 4e-7): the bound is the float64 height's own change when each
 * noise value is off by that much, plus the Gaussian's arithmetic: exp(−u) with u carrying ~4 ulp
 * relative error moves A·G by |A|·G·u·4·EPS32 ≤ |A|/e·4·EPS32, and the sum base + A·G adds ulps of
 * |h| (8 of each, to spare), and 1e-7 absolute.
 */
export function terrainHeightBound(x: number, y: number, t: TerrainParameters): number {
  const q = Math.max(Math.abs(x * t.noiseScale), Math.abs(y * t.noiseScale)) + 7 + Math.abs(t.seed);
  const dn = 24 * EPS32 * q + 4e-7;
  const h = terrainHeight(x, y, t);
  let spread = 0;
  for (const error of [[dn, 0, 0], [0, dn, 0], [0, 0, dn]] as const) {
    spread += Math.max(Math.abs(terrainHeight(x, y, t, [...error]) - h), Math.abs(terrainHeight(x, y, t, [-error[0], -error[1], -error[2]]) - h));
  }
  return spread + 8 * EPS32 * (Math.abs(h) + (Math.abs(t.amplitude) * (1 + t.noiseStrength)) / Math.E) + 1e-7;
}
