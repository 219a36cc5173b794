import { resolveChunks } from '@shoal/shaders';
import { useEvaluator } from '../helpers/gpu';
import { randomInputs } from '../helpers/random';
import { deviation, EPS32 } from '../helpers/tolerance';
import { simplexNoiseGrad } from '../reference/simplex';

const gpu = useEvaluator();
const N = 20_000;

describe('shoal_rippleOffset (eqs 7–8)', () => {
  const source = resolveChunks(['water/ripple.glsl']);

  it('is strength · (snoise(u, v, t), snoise(u, v + t, c)) on 20,000 inputs', () => {
    // uv in [-20, 20], time in [0, 100] s, scale 0.35, speed 0.6, strength in [0, 0.05]
    const x = randomInputs(N, [[-20, 20], [-20, 20], [0, 100], [0, 0.05]], 51);
    const out = gpu.evaluate({ source, expression: 'shoal_rippleOffset(x.xy, x.z, 0.35, 0.6, x.w)', inputs: x });
    const expected = new Float64Array(N * 4);
    const bound = new Float64Array(N * 4);
    for (let i = 0; i < N; i++) {
      const [u, v, time, strength] = [x[i * 4]! * Math.fround(0.35), x[i * 4 + 1]! * Math.fround(0.35), x[i * 4 + 2]! * Math.fround(0.6), x[i * 4 + 3]!];
      expected[i * 4] = strength * simplexNoiseGrad(u, v, time)[0];
      expected[i * 4 + 1] = strength * simplexNoiseGrad(u, v + time, 7.31)[0];
      // simplex value bound at these coordinates (|q| ≤ 7 + 60), times the strength
      const q = Math.max(Math.abs(u), Math.abs(v) + time, time);
      bound[i * 4] = bound[i * 4 + 1] = strength * (24 * EPS32 * q + 4e-7) + 1e-9;
    }
    expect(deviation(out, expected, (i) => bound[i]!, (i) => i % 4 < 2)).toMatchObject({ failures: 0 });
  });

  it('moves with time and scales with strength', () => {
    const out = gpu.evaluate({
      source,
      expression: 'vec4(shoal_rippleOffset(x.xy, 0.0, 0.35, 0.6, 0.02), shoal_rippleOffset(x.xy, 1.0, 0.35, 0.6, 0.02) - shoal_rippleOffset(x.xy, 1.0, 0.35, 0.6, 0.01) * 2.0)',
      inputs: randomInputs(2000, [[-20, 20], [-20, 20]], 53),
    });
    const moved = gpu.evaluate({ source, expression: 'shoal_rippleOffset(x.xy, 1.0, 0.35, 0.6, 0.02)', inputs: randomInputs(2000, [[-20, 20], [-20, 20]], 53) });
    let change = 0;
    for (let i = 0; i < 2000; i++) {
      change += Math.abs(moved[i * 4]! - out[i * 4]!);
      expect(Math.abs(out[i * 4 + 2]!)).toBeLessThan(1e-8); // linear in strength (exact doubling)
      expect(Math.abs(out[i * 4]!)).toBeLessThanOrEqual(0.02);
    }
    expect(change / 2000).toBeGreaterThan(0.002);
  });
});

describe('shoal_projectiveUV', () => {
  it('maps clip space to [0,1]² texture space after the perspective divide', () => {
    const source = resolveChunks(['water/projective.glsl']);
    const x = randomInputs(N, [[-3, 3], [-3, 3], [-3, 3], [0.1, 3]], 61);
    const out = gpu.evaluate({ source, expression: 'shoal_projectiveUV(x)', inputs: x });
    const expected = Float64Array.from({ length: N * 4 }, (_, k) => (k % 4 < 2 ? (x[k]! / x[k - (k % 4) + 3]!) * 0.5 + 0.5 : 0));
    // one division and a multiply-add: 3 ulp of the result
    expect(deviation(out, expected, (_, e) => 3 * EPS32 * Math.max(1, Math.abs(e)), (i) => i % 4 < 2)).toMatchObject({ failures: 0 });
  });
});

describe('shoal_edgeSafeUV and shoal_sampleEdgeSafe', () => {
  const source = resolveChunks(['water/edge-safe.glsl', 'water/sample-edge-safe.glsl']);
  const texel = 1 / 256;

  it('never leaves [texel/2, 1 − texel/2]², whatever the offset', () => {
    const x = randomInputs(N, [[-0.1, 1.1], [-0.1, 1.1], [-0.5, 0.5], [-0.5, 0.5]], 71);
    const out = gpu.evaluate({ source, expression: `shoal_edgeSafeUV(x.xy, x.zw, vec2(${texel}), 0.05)`, inputs: x });
    for (let i = 0; i < N; i++) {
      for (let c = 0; c < 2; c++) {
        expect(out[i * 4 + c]!).toBeGreaterThanOrEqual(texel / 2 - 1e-7);
        expect(out[i * 4 + c]!).toBeLessThanOrEqual(1 - texel / 2 + 1e-7);
      }
    }
  });

  it('is exactly uv + offset away from the borders', () => {
    const x = randomInputs(N, [[0.2, 0.8], [0.2, 0.8], [-0.05, 0.05], [-0.05, 0.05]], 73);
    const out = gpu.evaluate({ source, expression: `shoal_edgeSafeUV(x.xy, x.zw, vec2(${texel}), 0.05) - (x.xy + x.zw)`, inputs: x });
    for (let i = 0; i < N; i++) expect(Math.max(Math.abs(out[i * 4]!), Math.abs(out[i * 4 + 1]!))).toBe(0);
  });

  it('fades the offset continuously and monotonically towards both edges', () => {
    // offset −0.03 with margin 0.05: slope 1 ± 0.6 near the edges, 1 inside; no jumps, no fold
    for (const offset of [-0.03, 0.03]) {
      const x = Array.from({ length: 2001 }, (_, i) => [i / 2000, 0.5, offset, 0.0]);
      const out = gpu.evaluate({ source, expression: `shoal_edgeSafeUV(x.xy, x.zw, vec2(${texel}), 0.05).x`, inputs: x });
      for (let i = 1; i < 2001; i++) {
        const step = out[i * 4]! - out[(i - 1) * 4]!;
        expect(step).toBeGreaterThanOrEqual(-1e-7);
        expect(step).toBeLessThanOrEqual(1.6 * 0.0005 + 1e-6);
      }
    }
  });

  it('keeps pixels near the border distinct (a clamp would map a whole band to one texel)', () => {
    const x = Array.from({ length: 101 }, (_, i) => [(0.5 + i * 0.1) / 256, 0.5, -0.03, 0.0]); // the first 10 texels
    const out = gpu.evaluate({ source, expression: `shoal_edgeSafeUV(x.xy, x.zw, vec2(${texel}), 0.05).x`, inputs: x });
    const distinct = new Set(Array.from({ length: 101 }, (_, i) => Math.floor(out[i * 4]! * 256)));
    expect(distinct.size).toBeGreaterThan(3); // clamp(uv − 0.03) would give texel 0 for all of them
  });

  it('samples the texel the kept-inside coordinate names (sampling the evaluator\'s own input texture)', () => {
    // The evaluator's first input texture (shoal_evalInputs0, NEAREST) holds x; its layout is one
    // row of N texels here, so a lookup at u lands on texel floor(u·N).
    const n = 256;
    const x = Array.from({ length: n }, (_, i) => [i, (i * 7) % n / n, 0, 0]);
    const out = gpu.evaluate({
      source,
      expression: `shoal_sampleEdgeSafe(shoal_evalInputs0, vec2(x.y, 0.5), vec2(-0.2, 0.0), vec2(${1 / n}, 1.0), 0.25).x`,
      inputs: x,
    });
    for (let i = 0; i < n; i++) {
      const u = ((i * 7) % n) / n;
      const lo = 0.5 / n;
      const room = Math.max(Math.min(u - lo, 1 - lo - u), 0);
      const kept = Math.min(Math.max(u - 0.2 * Math.min(room / 0.25, 1), lo), 1 - lo);
      expect(out[i * 4]!).toBe(Math.min(n - 1, Math.floor(kept * n + 1e-9)));
    }
  });
});
