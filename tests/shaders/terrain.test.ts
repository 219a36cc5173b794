import { resolveChunks } from '@shoal/shaders';
import { useEvaluator } from '../helpers/gpu';
import { randomInputs } from '../helpers/random';
import { deviation, EPS32, terrainHeightBound } from '../helpers/tolerance';
import { gaussian2, terrainColor, type Vec3, terrainGradient, terrainHeight, type TerrainParameters } from '@shoal/reference';

const gpu = useEvaluator();
const N = 20_000;

describe('shoal_gaussian2 (eq 9)', () => {
  it('matches the float64 Gaussian on 20,000 inputs', () => {
    const source = resolveChunks(['terrain/gaussian.glsl']);
    const x = randomInputs(N, [[-50, 50], [-50, 50], [0.5, 30], [0.5, 30]], 31);
    const out = gpu.evaluate({ source, expression: 'shoal_gaussian2(x.xy, vec2(3.0, -2.0), x.zw, -4.5)', inputs: x });
    const expected = Float64Array.from({ length: N * 4 }, (_, k) => (k % 4 ? 0 : gaussian2(x[k]!, x[k + 1]!, 3, -2, x[k + 2]!, x[k + 3]!, -4.5)));
    // exp(−u) with u = ½|d/σ|² of size up to ~1e4: float32 forms u with relative error ~4 ulp,
    // so f carries relative error 4·EPS32·u (plus exp's own 2 ulp); values below 1e-30 are 0 either way.
    const bound = (i: number, e: number): number => {
      const k = i - (i % 4);
      const u = 0.5 * (((x[k]! - 3) / x[k + 2]!) ** 2 + ((x[k + 1]! + 2) / x[k + 3]!) ** 2);
      return 1e-30 + Math.abs(e) * EPS32 * (4 * u + 4);
    };
    expect(deviation(out, expected, bound)).toMatchObject({ failures: 0 });
  });
});

describe('shoal_terrainHeight (eq 9 with noise on amplitude and spreads)', () => {
  const source = resolveChunks(['terrain/height.glsl']);
  const cases: Array<[string, TerrainParameters]> = [
    ['calm (noise 0.3)', { center: [0, 0], sigma: [30, 22], amplitude: -6, base: 2, noiseStrength: 0.3, noiseScale: 0.04, seed: 1 }],
    ['rugged (noise 1.2)', { center: [5, -3], sigma: [25, 30], amplitude: -8, base: 3, noiseStrength: 1.2, noiseScale: 0.06, seed: 7 }],
    ['no noise', { center: [0, 0], sigma: [20, 20], amplitude: -5, base: 1, noiseStrength: 0, noiseScale: 0.05, seed: 3 }],
  ];
  const glsl = (t: TerrainParameters): string =>
    `shoal_terrainHeight(x.xy, vec2(${t.center.join(', ')}), vec2(${t.sigma.join(', ')}), ${t.amplitude.toFixed(6)}, ${t.base.toFixed(6)}, ${t.noiseStrength.toFixed(6)}, ${t.noiseScale.toFixed(6)}, ${t.seed.toFixed(6)})`;

  it.each(cases)('%s: height and analytic gradient match float64 (gradient by finite differences)', (_name, t) => {
    const x = randomInputs(N, [[-80, 80], [-80, 80]], 41);
    const out = gpu.evaluate({ source, expression: glsl(t), inputs: x });
    const expected = new Float64Array(N * 4);
    for (let i = 0; i < N; i++) {
      const [px, py] = [x[i * 4]!, x[i * 4 + 1]!];
      expected.set([terrainHeight(px, py, t), ...terrainGradient(px, py, t)], i * 4);
    }
    // Height bound: tests/helpers/tolerance.ts (terrainHeightBound). Gradient bound: the noise-gradient
    // error (noise.test.ts: 40·8·EPS32·|q| + 4e-6) enters scaled by noiseScale·s·|A|(1+s)·G·(1 + 2u)
    // ≤ noiseScale·s·|A|(1+s)·(1 + 2/e); the finite-difference reference (h = 1e-5) is good to
    // ~1e-9, and float32 rounding of terms of size |A|/σ adds ≤ 2e-6.
    const valueBound = new Float64Array(N);
    const gradientBound = new Float64Array(N);
    for (let i = 0; i < N; i++) {
      const [px, py] = [x[i * 4]!, x[i * 4 + 1]!];
      const q = Math.max(Math.abs(px * t.noiseScale), Math.abs(py * t.noiseScale)) + 7 + Math.abs(t.seed);
      const dg = 320 * EPS32 * q + 4e-6;
      valueBound[i] = terrainHeightBound(px, py, t);
      const s = t.noiseStrength;
      gradientBound[i] = 2e-6 + dg * t.noiseScale * s * Math.abs(t.amplitude) * (1 + s) * (1 + 2 / Math.E) + 8 * EPS32 * Math.hypot(expected[i * 4 + 1]!, expected[i * 4 + 2]!);
    }
    expect(deviation(out, expected, (i) => valueBound[Math.floor(i / 4)]!, (i) => i % 4 === 0)).toMatchObject({ failures: 0 });
    expect(deviation(out, expected, (i) => gradientBound[Math.floor(i / 4)]!, (i) => i % 4 === 1 || i % 4 === 2)).toMatchObject({ failures: 0 });
  });

  it('changes with the seed and with the noise strength (one number changes the look)', () => {
    const x = randomInputs(2000, [[-60, 60], [-60, 60]], 43);
    const [base] = cases[0]!.slice(1) as [TerrainParameters];
    const heights = (t: TerrainParameters): Float32Array => gpu.evaluate({ source, expression: glsl(t), inputs: x }).filter((_, k) => k % 4 === 0);
    const meanDifference = (a: Float32Array, b: Float32Array): number => a.reduce((sum, v, i) => sum + Math.abs(v - b[i]!), 0) / a.length;
    const h0 = heights(base);
    expect(meanDifference(h0, heights({ ...base, seed: 2 }))).toBeGreaterThan(0.05);
    expect(meanDifference(h0, heights({ ...base, noiseStrength: 1.0 }))).toBeGreaterThan(0.2);
    expect(meanDifference(h0, heights({ ...base }))).toBe(0);
  });
});

describe('shoal_terrainColor', () => {
  const source = resolveChunks(['terrain/color.glsl']);
  const colours = 'vec3(0.2, 0.5, 0.1), vec3(0.3, 0.2, 0.1), vec3(0.8, 0.7, 0.5)'; // grass, mud, sand
  const [grass, mud, sand]: Vec3[] = [[0.2, 0.5, 0.1], [0.3, 0.2, 0.1], [0.8, 0.7, 0.5]];

  it('matches the float64 smoothstep/mix definition on 20,000 inputs', () => {
    const x = randomInputs(N, [[-3, 4], [-1, 1], [-1, 2], [0.1, 1]], 47); // height, noise, shore, blend
    const out = gpu.evaluate({ source, expression: `shoal_terrainColor(x.x, x.z, x.w, x.y, ${colours})`, inputs: x });
    const expected = new Float64Array(N * 4);
    for (let i = 0; i < N; i++) expected.set(terrainColor(x[i * 4]!, x[i * 4 + 2]!, x[i * 4 + 3]!, x[i * 4 + 1]!, grass!, mud!, sand!), i * 4);
    // smoothstep of (h + b·n − s + b)/(2b): the quotient carries ~4 ulp of |h|+|s|+b ≤ 7 relative to 2b ≥ 0.2,
    // and smoothstep's slope is ≤ 1.5, so the weights are good to 1.5·4·EPS32·7/0.2 ≈ 2.5e-5; colours ≤ 1.
    expect(deviation(out, expected, () => 3e-5, (i) => i % 4 < 3)).toMatchObject({ failures: 0 });
  });

  it('is mud well below the shore line, grass well above it, sand where the noise is high', () => {
    const out = gpu.evaluate({
      source,
      expression: `shoal_terrainColor(x.x, 0.5, 0.4, x.y, ${colours})`,
      inputs: [[-3, 0], [3, 0], [-3, 0.95], [3, 0.95]],
    });
    const rgb = (i: number): number[] => Array.from(out.slice(i * 4, i * 4 + 3));
    const close = (a: number[], b: number[]): boolean => a.every((v, k) => Math.abs(v - b[k]!) < 1e-6);
    expect(close(rgb(0), [0.3, 0.2, 0.1])).toBe(true);
    expect(close(rgb(1), [0.2, 0.5, 0.1])).toBe(true);
    expect(close(rgb(2), [0.8, 0.7, 0.5])).toBe(true);
    expect(close(rgb(3), [0.8, 0.7, 0.5])).toBe(true);
  });

  it('blends continuously across the shore line, moved by the noise', () => {
    const x = Array.from({ length: 1001 }, (_, i) => [-1 + (2 * i) / 1000, -0.2]);
    const out = gpu.evaluate({ source, expression: `shoal_terrainColor(x.x, 0.5, 0.4, x.y, ${colours}).g`, inputs: x });
    let largestStep = 0;
    for (let i = 1; i < 1001; i++) largestStep = Math.max(largestStep, Math.abs(out[i * 4]! - out[(i - 1) * 4]!));
    // green goes 0.2 → 0.5 over a smoothstep of width 0.8 sampled every 0.002: steps ≤ 0.3·1.5·0.002/0.8
    expect(largestStep).toBeLessThan(0.0012);
    // noise −0.2 shifts the boundary up by 0.08: at height 0.5 the grass weight is below ½
    const at = gpu.evaluate({ source, expression: 'vec2(shoal_terrainGrassWeight(0.5, 0.5, 0.4, -0.2), shoal_terrainGrassWeight(0.5, 0.5, 0.4, 0.0))', inputs: [[0]] });
    expect(at[0]!).toBeLessThan(0.5);
    expect(at[1]!).toBeCloseTo(0.5, 6);
  });
});
