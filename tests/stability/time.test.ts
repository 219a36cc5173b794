import { resolveChunks } from '@shoal/shaders';
import { useEvaluator } from '../helpers/gpu';
import { fmt, recordStability } from '../helpers/stability';
import { simplexNoiseGrad } from '@shoal/reference';

// Case 1: ripples after a long time. The naive form feeds t · speed straight into the noise's z.
const gpu = useEvaluator();
const source = resolveChunks(['water/ripple.glsl', 'water/ripple-clock.glsl']);
const SIZE = 192;
const SPACING = 0.12; // world units between samples: ~0.04 noise units at scale 0.35
const grid = new Float32Array(SIZE * SIZE * 4);
for (let j = 0; j < SIZE; j++) for (let i = 0; i < SIZE; i++) grid.set([i * SPACING, j * SPACING], (j * SIZE + i) * 4);

interface RippleStats {
  variance: number;
  meanStep: number;
  equalNeighbours: number;
}

function stats(out: Float32Array): RippleStats {
  let sum = 0;
  let sum2 = 0;
  let steps = 0;
  let equal = 0;
  for (let j = 0; j < SIZE; j++) {
    for (let i = 0; i < SIZE; i++) {
      const v = out[(j * SIZE + i) * 4]!;
      sum += v;
      sum2 += v * v;
      if (i + 1 < SIZE) {
        const w = out[(j * SIZE + i + 1) * 4]!;
        steps += Math.abs(w - v);
        if (w === v) equal++;
      }
    }
  }
  const n = SIZE * SIZE;
  return { variance: sum2 / n - (sum / n) ** 2, meanStep: steps / (SIZE * (SIZE - 1)), equalNeighbours: equal / (SIZE * (SIZE - 1)) };
}

interface Run {
  out: Float32Array;
  /** float64 reference of the same eq 7 offsets, at the noise coordinates that float64 would use */
  reference: Float64Array;
}

/** What a renderer feeding seconds since start into eqs 7–8 computes (time is a float32 uniform). */
function naive(t: number): Run {
  const time = Math.fround(t);
  const out = gpu.evaluate({ source, expression: `shoal_rippleOffset(x.xy, ${time.toExponential(9)}, 0.35, 0.4, 0.02)`, inputs: grid });
  const z = t * 0.4;
  const reference = Float64Array.from({ length: SIZE * SIZE }, (_, k) => 0.02 * simplexNoiseGrad(grid[k * 4]! * 0.35, grid[k * 4 + 1]! * 0.35, z)[0]);
  return { out, reference };
}

/** What WaterSystem computes: time kept modulo the period in double precision, then the loop clock. */
function shoal(t: number): Run {
  const time = Math.fround(t % 3600);
  const out = gpu.evaluate({ source, expression: `shoal_rippleOffsetAt(x.xy * 0.35 + vec2(shoal_rippleClock(${time.toExponential(9)}, 0.4, 3600.0).x, 0.0), shoal_rippleClock(${time.toExponential(9)}, 0.4, 3600.0).y, 0.02)`, inputs: grid });
  const radius = (3600 * 0.4) / (2 * Math.PI);
  const angle = 2 * Math.PI * ((t % 3600) / 3600);
  const [dx, z] = [radius * (Math.cos(angle) - 1), radius * Math.sin(angle)];
  const reference = Float64Array.from({ length: SIZE * SIZE }, (_, k) => 0.02 * simplexNoiseGrad(grid[k * 4]! * 0.35 + dx, grid[k * 4 + 1]! * 0.35, z)[0]);
  return { out, reference };
}

/** RMS of (GPU − float64) over RMS of the signal: how much of the ripple is rounding noise. */
function relativeError(run: Run): number {
  let e = 0;
  let r = 0;
  for (let k = 0; k < SIZE * SIZE; k++) {
    e += (run.out[k * 4]! - run.reference[k]!) ** 2;
    r += run.reference[k]! ** 2;
  }
  return Math.sqrt(e / r);
}

const TIMES = [1e3, 1e4, 1e5, 1e6, 1e7];

it('keeps the ripple statistics within 10% of t = 0 up to 1e7 s, and its float32 error small; the naive clock decays', () => {
  const base = stats(shoal(0).out);
  const rows: string[] = [];
  const naiveErrors: number[] = [];
  for (const t of TIMES) {
    const s = shoal(t);
    const n = naive(t);
    const st = stats(s.out);
    // variance and the mean step between neighbouring samples (a gradient measure), relative to t = 0
    for (const key of ['variance', 'meanStep'] as const) expect(Math.abs(st[key] / base[key] - 1)).toBeLessThan(0.1);
    // the looped clock's coordinates stay below ~500 noise units: rounding stays under 1% of the signal
    expect(relativeError(s)).toBeLessThan(0.01);
    const ns = stats(n.out);
    naiveErrors.push(relativeError(n));
    rows.push(`t = ${fmt(t, 0)} s: naive error ${fmt(100 * relativeError(n), 1)}% of the signal, ${fmt(100 * ns.equalNeighbours, 1)}% equal neighbours; Shoal error ${fmt(100 * relativeError(s), 2)}%, step ×${fmt(st.meanStep / base.meanStep, 2)}, variance ×${fmt(st.variance / base.variance, 2)}`);
  }
  // measured, not assumed: the naive error grows with t (float32 keeps ulp(t·speed) of the noise's z);
  // at 1e7 s (about four months) a fifth or more of what is drawn is rounding noise
  expect(naiveErrors[0]!).toBeLessThan(0.01);
  expect(naiveErrors[naiveErrors.length - 1]!).toBeGreaterThan(0.2);
  for (let i = 1; i < naiveErrors.length; i++) expect(naiveErrors[i]!).toBeGreaterThan(naiveErrors[i - 1]!);
  recordStability({
    id: '01',
    case: 'Ripples after a long time (t = 1e3 … 1e7 s)',
    breaks: 'eqs 7–8 feed t·speed into the noise; skewing mixes it into every coordinate, and float32 cancellation leaves rounding noise of ulp(t·speed)',
    naive: `rounding error ${fmt(100 * naiveErrors[3]!, 0)}% of the ripple signal at 1e6 s, ${fmt(100 * naiveErrors[4]!, 0)}% at 1e7 s (under 1% at 1e3 s)`,
    shoal: 'time kept modulo the ripple period in double precision, then a loop through the noise (water/ripple-clock.glsl): error under 1% and statistics within 10% of t = 0 at every t',
    measured: rows.join('<br>'),
  });
});

it('the noise repeats exactly every 867 units along x, y and z (so wrapping there is invisible)', () => {
  // 867 = 3·289: a shift of (867, 0, 0) moves the skewed lattice by (4, 1, 1)·289 and the hash is mod 289.
  let worst = 0;
  for (let i = 0; i < 2000; i++) {
    const p = [Math.sin(i) * 9, Math.cos(i * 1.3) * 9, Math.sin(i * 0.7) * 9] as const;
    const a = simplexNoiseGrad(p[0], p[1], p[2])[0];
    for (const shift of [[867, 0, 0], [0, 867, 0], [0, 0, 867], [-867, 867, 0]] as const) {
      worst = Math.max(worst, Math.abs(simplexNoiseGrad(p[0] + shift[0], p[1] + shift[1], p[2] + shift[2])[0] - a));
    }
  }
  expect(worst).toBeLessThan(1e-9); // float64 rounding of coordinates near 870 only
  // and a shift that is not a period changes it
  expect(Math.abs(simplexNoiseGrad(1.1, 2.2, 3.3 + 289)[0] - simplexNoiseGrad(1.1, 2.2, 3.3)[0])).toBeGreaterThan(1e-3);
});
