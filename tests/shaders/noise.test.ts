import { resolveChunks } from '@shoal/shaders';
import glslify from 'glslify';
import { useEvaluator } from '../helpers/gpu';
import { randomInputs } from '../helpers/random';
import { deviation, EPS32 } from '../helpers/tolerance';
import { CORRECTED_KERNEL, LEGACY_KERNEL, SNOISE_GRADIENT_VARIANCE, simplexNoiseGrad, fbmGrad, fbmGradFiltered, seededRandom, type SimplexKernel } from '@shoal/reference';

const gpu = useEvaluator();
const simplex = resolveChunks(['noise/simplex3d.glsl']);
const legacySimplex = `#define SHOAL_SNOISE_LEGACY\n${simplex}`;
const N = 100_000;
const SPAN = 8; // inputs in [-8, 8]³: ~50 lattice cells along each axis

function reference(inputs: Float32Array, kernel: SimplexKernel): Float64Array {
  const out = new Float64Array(inputs.length);
  for (let i = 0; i < inputs.length; i += 4) {
    out.set(simplexNoiseGrad(inputs[i]!, inputs[i + 1]!, inputs[i + 2]!, kernel), i);
  }
  return out;
}

// Float32 error budget for the value and gradient: the cell offset d0 = p − cell + (Σcell)/6 is
// formed from numbers of size |p|, so it carries a few ulps of |p|; the value moves by
// |∇n| ≤ ~3 per unit of d0 and the gradient by |∇²n| ≤ ~40 (measured on the reference).
// Bound: 8 ulp(|p| max) for the offset, times those slopes, plus 4e-7 for the kernel arithmetic
// itself (values of size 1 through ~20 roundings). Measured here: 3.7e-6 (value), 2.3e-5 (gradient).
const OFFSET_ERROR = 8 * EPS32 * SPAN;
const VALUE_BOUND = 3 * OFFSET_ERROR + 4e-7;
const GRADIENT_BOUND = 40 * OFFSET_ERROR + 4e-6;

describe.each([
  ['corrected kernel (default)', simplex, CORRECTED_KERNEL],
  ['legacy kernel (SHOAL_SNOISE_LEGACY)', legacySimplex, LEGACY_KERNEL],
] as const)('shoal_snoiseGrad, %s', (_name, source, kernel) => {
  const inputs = randomInputs(N, [[-SPAN, SPAN], [-SPAN, SPAN], [-SPAN, SPAN]], 7);
  let actual: Float32Array;
  let expected: Float64Array;
  beforeAll(() => {
    actual = gpu.evaluate({ source, expression: 'shoal_snoiseGrad(x.xyz)', inputs });
    expected = reference(inputs, kernel);
  });

  it(`matches the float64 reference on ${N} inputs (value within ${VALUE_BOUND.toExponential(1)})`, () => {
    const value = deviation(actual, expected, () => VALUE_BOUND, (i) => i % 4 === 0);
    expect(value).toMatchObject({ failures: 0 });
  });

  it(`has the reference's analytic gradient (within ${GRADIENT_BOUND.toExponential(1)})`, () => {
    const gradient = deviation(actual, expected, () => GRADIENT_BOUND, (i) => i % 4 !== 0);
    expect(gradient).toMatchObject({ failures: 0 });
  });
});

describe('shoal_snoiseGrad properties', () => {
  it('its gradient equals central finite differences of its own value (GPU only)', () => {
    // h = 1e-3 at |p| < 4: the difference quotient's rounding error is ~ulp(n)/h ≈ 1e-4, its
    // truncation error h²/6·|∇³n| ≈ 2e-5 (|∇³n| ≲ 100), so 1e-3 absolute is a safe bound; a wrong
    // term in the gradient (e.g. a missing factor 8) errs by O(1).
    const h = 1e-3;
    const base = randomInputs(20_000, [[-4, 4], [-4, 4], [-4, 4]], 11);
    const grad = gpu.evaluate({ source: simplex, expression: 'shoal_snoiseGrad(x.xyz)', inputs: base });
    const fd = gpu.evaluate({
      source: simplex,
      expression: `vec3(
        shoal_snoiseGrad(x.xyz + vec3(${h}, 0.0, 0.0)).x - shoal_snoiseGrad(x.xyz - vec3(${h}, 0.0, 0.0)).x,
        shoal_snoiseGrad(x.xyz + vec3(0.0, ${h}, 0.0)).x - shoal_snoiseGrad(x.xyz - vec3(0.0, ${h}, 0.0)).x,
        shoal_snoiseGrad(x.xyz + vec3(0.0, 0.0, ${h})).x - shoal_snoiseGrad(x.xyz - vec3(0.0, 0.0, ${h})).x) / ${2 * h}`,
      inputs: base,
    });
    let worst = 0;
    for (let i = 0; i < 20_000; i++) {
      for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(grad[i * 4 + 1 + c]! - fd[i * 4 + c]!));
    }
    expect(worst).toBeLessThan(1e-3);
  });

  it('shoal_snoise is the value of shoal_snoiseGrad, on 20,000 inputs', () => {
    const inputs = randomInputs(20_000, [[-SPAN, SPAN], [-SPAN, SPAN], [-SPAN, SPAN]], 9);
    const out = gpu.evaluate({ source: resolveChunks(['noise/snoise.glsl']), expression: 'shoal_snoise(x.xyz)', inputs });
    const expected = reference(inputs, CORRECTED_KERNEL);
    expect(deviation(out, expected, () => VALUE_BOUND, (i) => i % 4 === 0)).toMatchObject({ failures: 0 });
  });

  it('stays within [-1, 1] and uses most of it', () => {
    const inputs = randomInputs(200_000, [[-50, 50], [-50, 50], [-50, 50]], 3);
    const out = gpu.evaluate({ source: simplex, expression: 'shoal_snoiseGrad(x.xyz)', inputs });
    let max = -Infinity;
    let min = Infinity;
    for (let i = 0; i < out.length; i += 4) {
      max = Math.max(max, out[i]!);
      min = Math.min(min, out[i]!);
    }
    expect(max).toBeLessThanOrEqual(1);
    expect(min).toBeGreaterThanOrEqual(-1);
    // The 105 scale is meant to normalise the peak to ~1: a wrong scale shows here.
    expect(max).toBeGreaterThan(0.8);
    expect(min).toBeLessThan(-0.8);
  });
});

describe('seams along simplex boundaries', () => {
  // Walk straight lines in steps of h and take the largest change of the analytic gradient
  // between neighbouring samples. A continuous gradient changes by at most |∇²n|·h (→ 0 with h);
  // a kernel cut off at a simplex boundary makes a jump that does not shrink with h.
  function largestGradientStep(source: string, h: number, lines = 40, samples = 25_000): number {
    const inputs = new Float32Array(lines * samples * 4);
    const random = randomInputs(lines, [[-6, 6], [-6, 6], [-6, 6], [0, 1]], 5);
    for (let l = 0; l < lines; l++) {
      // Directions spread over the sphere, so every kind of boundary is crossed.
      const u = (l + 0.5) / lines;
      const theta = Math.acos(1 - 2 * u);
      const phi = l * 2.399963; // golden angle
      const dir = [Math.sin(theta) * Math.cos(phi), Math.sin(theta) * Math.sin(phi), Math.cos(theta)];
      for (let s = 0; s < samples; s++) {
        for (let c = 0; c < 3; c++) inputs[(l * samples + s) * 4 + c] = random[l * 4 + c]! + dir[c]! * s * h;
      }
    }
    const out = gpu.evaluate({ source, expression: 'shoal_snoiseGrad(x.xyz)', inputs });
    let worst = 0;
    for (let l = 0; l < lines; l++) {
      for (let s = 1; s < samples; s++) {
        const a = (l * samples + s - 1) * 4;
        const b = a + 4;
        const jump = Math.hypot(out[b + 1]! - out[a + 1]!, out[b + 2]! - out[a + 2]!, out[b + 3]! - out[a + 3]!);
        worst = Math.max(worst, jump);
      }
    }
    return worst;
  }

  it('the legacy kernel jumps; the corrected one does not', () => {
    const corrected = [largestGradientStep(simplex, 1e-3), largestGradientStep(simplex, 1e-4)];
    const legacy = [largestGradientStep(legacySimplex, 1e-3), largestGradientStep(legacySimplex, 1e-4)];
    // Measured: corrected 0.042 → 0.0038 (linear in h), legacy 0.31 → 0.30 (a jump).
    expect(corrected[1]!).toBeLessThan(0.2 * corrected[0]!);
    expect(legacy[1]!).toBeGreaterThan(0.5 * legacy[0]!);
    expect(legacy[1]!).toBeGreaterThan(20 * corrected[1]!);
  });
});

describe('triple ties: d0.x = d0.y = d0.z exactly', () => {
  // Inputs on a cell's main diagonal, p = (t, t, t) + an integer cell (integer coordinates and
  // seeds land there): ranked with three non-strict comparisons the simplex is degenerate and the
  // value jumps at that one point (webgl-noise's). One strict comparison picks a proper simplex.
  const ties: Array<[number, number, number]> = [[0.2, 0.2, 0.2], [0.35, 0.35, 0.35], [3.125, 1.125, -0.875], [-1.75, 2.25, 5.25]];
  const EPS = 1e-6;
  const around = (p: [number, number, number]) => [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]].map((d) => p.map((v, c) => v + EPS * d[c]!) as [number, number, number]);

  it('the float64 reference is continuous there (within |∇n|·1e-6 of its neighbours)', () => {
    for (const p of ties) {
      const [value] = simplexNoiseGrad(...p);
      for (const q of around(p)) expect(Math.abs(simplexNoiseGrad(...q)[0] - value)).toBeLessThan(1e-4);
    }
  });

  it('and so is the shader, which matches it at the tie', () => {
    const out = gpu.evaluate({ source: simplex, expression: 'shoal_snoiseGrad(x.xyz)', inputs: ties });
    ties.forEach((p, i) => expect(Math.abs(out[i * 4]! - simplexNoiseGrad(...p)[0])).toBeLessThan(VALUE_BOUND));
  });
});

describe('through glslify', () => {
  const compile = (source: string): string => glslify.compile(source, { basedir: process.cwd() });

  it('SHOAL_SNOISE_LEGACY equals glsl-noise\'s snoise within 1e-6', () => {
    const source = compile(`
#define SHOAL_SNOISE_LEGACY
#pragma glslify: shoal_snoiseGrad = require('@shoal/shaders/noise/simplex3d.glsl')
#pragma glslify: snoise = require('glsl-noise/simplex/3d')
vec2 both(vec3 p) { return vec2(shoal_snoiseGrad(p).x, snoise(p)); }
`);
    const inputs = randomInputs(50_000, [[-40, 40], [-40, 40], [-40, 40]], 13);
    const out = gpu.evaluate({ source, expression: 'both(x.xyz)', inputs });
    // Same arithmetic in the same order on the same GPU: equal up to compiler reassociation.
    const result = deviation(
      Float32Array.from({ length: 50_000 }, (_, i) => out[i * 4]!),
      Float32Array.from({ length: 50_000 }, (_, i) => out[i * 4 + 1]!),
      () => 1e-6,
    );
    expect(result).toMatchObject({ failures: 0 });
  });

  it('the corrected default differs from glsl-noise (the kernel changed)', () => {
    const source = compile(`
#pragma glslify: shoal_snoiseGrad = require('@shoal/shaders/noise/simplex3d.glsl')
#pragma glslify: snoise = require('glsl-noise/simplex/3d')
vec2 both(vec3 p) { return vec2(shoal_snoiseGrad(p).x, snoise(p)); }
`);
    const out = gpu.evaluate({ source, expression: 'both(x.xyz)', inputs: randomInputs(1000, [[-4, 4], [-4, 4], [-4, 4]], 2) });
    let differing = 0;
    for (let i = 0; i < 1000; i++) if (Math.abs(out[i * 4]! - out[i * 4 + 1]!) > 1e-3) differing++;
    expect(differing).toBeGreaterThan(900);
  });

  it('resolves chunks that share a dependency (fbm and ripple both need simplex) under local names', () => {
    const source = compile(`
#define SHOAL_FBM_OCTAVES 2
#pragma glslify: fbm = require('@shoal/shaders/noise/fbm.glsl')
#pragma glslify: ripple = require('@shoal/shaders/water/ripple.glsl')
#pragma glslify: noise = require('@shoal/shaders/noise/snoise.glsl')
vec3 both(vec3 p) { return vec3(fbm(p, 2.0, 0.5).x, ripple(p.xy, p.z, 1.0, 1.0, 1.0).x, noise(p)); }
`);
    const out = gpu.evaluate({ source, expression: 'both(x.xyz)', inputs: [[0.3, 0.7, 1.1]] });
    // Single evaluations at |p| ~ 1: the simplex bound there is ~1e-6; 1e-5 leaves room for two octaves.
    expect(Math.abs(out[0]! - fbmGrad(0.3, 0.7, 1.1, 2, 2, 0.5)[0])).toBeLessThan(1e-5);
    expect(Math.abs(out[1]! - simplexNoiseGrad(0.3, 0.7, 1.1)[0])).toBeLessThan(1e-5); // eq 7 at speed 1, strength 1
    expect(Math.abs(out[2]! - simplexNoiseGrad(0.3, 0.7, 1.1)[0])).toBeLessThan(1e-5);
  });
});

describe('shoal_fbmGrad', () => {
  it.each([1, 2, 3, 4])('with %i octave(s) matches the float64 octave sum and its chain-rule gradient', (octaves) => {
    const source = `#define SHOAL_FBM_OCTAVES ${octaves}\n${resolveChunks(['noise/fbm.glsl'])}`;
    const inputs = randomInputs(20_000, [[-4, 4], [-4, 4], [-4, 4], [1.7, 2.3]], 17 + octaves);
    const out = gpu.evaluate({ source, expression: 'shoal_fbmGrad(x.xyz, x.w, 0.5)', inputs });
    const expected = new Float64Array(out.length);
    for (let i = 0; i < 20_000; i++) {
      // The reference takes the lacunarity as float32 sees it.
      expected.set(fbmGrad(inputs[i * 4]!, inputs[i * 4 + 1]!, inputs[i * 4 + 2]!, octaves, inputs[i * 4 + 3]!, 0.5), i * 4);
    }
    // Octave k sees |p|·lacunarity^k + shift (up to ~4·2.3³ + 3·32 ≈ 145), so the simplex bound
    // (scaled to that |p|) applies per octave, weighted by gain^k (value) and (gain·lacunarity)^k
    // (gradient); summed over octaves that stays below 4× the single-octave bound at |p| = 145.
    const pMax = 4 * 2.3 ** (octaves - 1) + (octaves - 1) * 32;
    const valueBound = 4 * (3 * 8 * EPS32 * pMax + 4e-7);
    const gradientBound = 4 * 2.3 ** (octaves - 1) * (40 * 8 * EPS32 * pMax + 4e-6);
    expect(deviation(out, expected, () => valueBound, (i) => i % 4 === 0)).toMatchObject({ failures: 0 });
    expect(deviation(out, expected, () => gradientBound, (i) => i % 4 !== 0)).toMatchObject({ failures: 0 });
  });
});

describe('shoal_fbmGradFiltered (noise/fbm-filtered.glsl)', () => {
  // the out parameter returned through a wrapper: (filtered ∂x, ∂y, sum, unresolved variance)
  const wrapper = 'vec4 shoal_testFiltered(vec4 x) { float u; vec4 s = shoal_fbmGradFiltered(x.xyz, 2.0, 0.5, x.w, u); return vec4(s.yz, s.x, u); }';
  const source = `${resolveChunks(['noise/fbm-filtered.glsl'])}\n${wrapper}`;

  it('matches its float64 definition: weighted octaves, skipped ones, and the variance they leave', () => {
    const inputs = randomInputs(20_000, [[-4, 4], [-4, 4], [-4, 4], [0, 3]], 41);
    const out = gpu.evaluate({ source, expression: 'shoal_testFiltered(x)', inputs });
    const expected = new Float64Array(out.length);
    for (let i = 0; i < 20_000; i++) {
      const { sum, unresolved } = fbmGradFiltered(inputs[i * 4]!, inputs[i * 4 + 1]!, inputs[i * 4 + 2]!, 3, 2, 0.5, inputs[i * 4 + 3]!);
      expected.set([sum[1], sum[2], sum[0], unresolved], i * 4);
    }
    // as shoal_fbmGrad's bounds at three octaves (the weights only shrink each term); the variance
    // sums (1 − w²) · 2.6 · 1 over three octaves, and 1 − w² cancels: a few ulp of its largest, 7.8
    const pMax = 4 * 2 ** 2 + 2 * 32;
    const gradientBound = 4 * 2 ** 2 * (40 * 8 * EPS32 * pMax + 4e-6);
    const valueBound = 4 * (3 * 8 * EPS32 * pMax + 4e-7);
    const bound = (i: number): number => (i % 4 === 3 ? 16 * EPS32 * 7.8 : i % 4 === 2 ? valueBound : gradientBound);
    expect(deviation(out, expected, bound)).toMatchObject({ failures: 0 });
    // at footprint 0 it is shoal_fbmGrad and leaves nothing; past ~4 cells every octave is skipped
    const edge = gpu.evaluate({ source, expression: 'shoal_testFiltered(vec4(0.3, 0.7, 1.1, x.x))', inputs: new Float32Array([0, 0, 0, 0, 5, 0, 0, 0]) });
    const plain = fbmGrad(0.3, 0.7, 1.1, 3, 2, 0.5);
    expect(Math.abs(edge[0]! - plain[1])).toBeLessThan(gradientBound);
    expect(edge[3]).toBe(0);
    expect([edge[4], edge[5], edge[6]]).toEqual([0, 0, 0]);
    expect(edge[7]! / (2.6 * 3)).toBeCloseTo(1, 5);
  });

  it('weighs an octave by 1 / (1 + 4 cells²), the weight the water\'s lookup distortion fades by too', () => {
    const cells = Float32Array.from([0, 0.1, 0.25, 0.5, 1, 2, 4, 8]);
    const inputs = new Float32Array(cells.length * 4);
    cells.forEach((c, i) => inputs.set([c, 0, 0, 0], i * 4));
    const out = gpu.evaluate({ source, expression: 'vec4(shoal_octaveWeight(x.x))', inputs });
    cells.forEach((c, i) => expect(Math.abs(out[i * 4]! - 1 / (1 + 4 * c * c))).toBeLessThan(4 * EPS32));
  });

  it.each([['corrected', CORRECTED_KERNEL], ['legacy', LEGACY_KERNEL]] as const)('uses the %s kernel\'s measured gradient variance (within 3%%)', (name, kernel) => {
    // the variance of ∂n/∂x and ∂n/∂y over a region of many lattice cells, in float64
    const random = seededRandom(5);
    let sum = 0;
    const samples = 200_000;
    for (let i = 0; i < samples; i++) {
      const g = simplexNoiseGrad(289 * random(), 289 * random(), 289 * random(), kernel);
      sum += (g[1] * g[1] + g[2] * g[2]) / 2;
    }
    expect(SNOISE_GRADIENT_VARIANCE[name] / (sum / samples)).toBeGreaterThan(0.97);
    expect(SNOISE_GRADIENT_VARIANCE[name] / (sum / samples)).toBeLessThan(1.03);
    // and the chunk's constant is that number, for each kernel
    const constant = gpu.evaluate({ source: `${name === 'legacy' ? '#define SHOAL_SNOISE_LEGACY\n' : ''}${source}`, expression: 'vec4(SHOAL_SNOISE_GRADIENT_VARIANCE)', inputs: new Float32Array(4) });
    expect(constant[0]).toBeCloseTo(SNOISE_GRADIENT_VARIANCE[name], 6);
  });
});
