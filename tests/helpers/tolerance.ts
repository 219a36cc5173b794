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
