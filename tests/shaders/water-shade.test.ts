// The water composite (shaders/water/shade.glsl) and the filtered ripple normal
// (water/ripple-normal.glsl) against their float64 mirrors in @shoal/reference, the broken cases
// that show the comparisons can fail, and the glint filter against an independent model: the
// unfiltered lobe averaged over the slopes it stands for.
import { plainChunkSource, resolveChunks } from '@shoal/shaders';
import { fbmGradFiltered, normalize, perturbNormal, phong, waterShade, type Vec3 } from '@shoal/reference';
import { useEvaluator } from '../helpers/gpu';
import { seededRandom } from '../helpers/random';
import { deviation, EPS32 } from '../helpers/tolerance';
import { unitVectors } from '../helpers/vectors';

const gpu = useEvaluator();
const N = 20_000;
const IOR = 1.333;
const WATER: Vec3 = [0.02, 0.08, 0.1];
const SUN = normalize([0.3, 0.8, -0.4]);
const SUN_COLOR: Vec3 = [1, 0.95, 0.85];
const SHININESS = 24;
const SPECULAR = 0.8;
// not the y axis, so the crossing test sees a general plane
const PLANE = normalize([0.2, 0.9, -0.3]);

/** Per evaluation: x = (facing, transmittance), x1 = (toEye, below), x2 = (reflected, exact), x3 = (behind, slope variance). */
function composite(seed: number) {
  const random = seededRandom(seed);
  const normals = unitVectors(N, seed);
  const eyes = unitVectors(N, seed + 1);
  const [x, x1, x2, x3] = [0, 1, 2, 3].map(() => new Float32Array(N * 4));
  for (let i = 0; i < N; i++) {
    const n = normals[i]!;
    let e = eyes[i]!;
    // the caller's contract: the normal is on the viewer's side (surface/face-viewer.glsl)
    if (n[0] * e[0] + n[1] * e[1] + n[2] * e[2] < 0) e = [-e[0], -e[1], -e[2]];
    x!.set([...n, random()], i * 4);
    x1!.set([...e, random() < 0.3 ? 1 : 0], i * 4);
    x2!.set([random(), random(), random(), random() < 0.5 ? 1 : 0], i * 4);
    // a third without unresolved slopes; the rest up to 0.02 per axis (rough water's scale)
    x3!.set([random() * 2, random() * 2, random() * 2, random() < 0.3 ? 0 : 0.02 * random()], i * 4);
  }
  return { x: x!, x1: x1!, x2: x2!, x3: x3! };
}

const glslVec3 = (v: Vec3): string => `vec3(${v.map((c) => c.toFixed(9)).join(', ')})`;
const EXPRESSION = `shoal_waterShade(x.xyz, x1.xyz, ${glslVec3(PLANE)}, x1.w > 0.5, ${IOR}, x2.w > 0.5, x2.xyz, x3.xyz, x.w, ${glslVec3(WATER)}, ${glslVec3(SUN)}, ${glslVec3(SUN_COLOR)}, ${SPECULAR}, ${SHININESS}.0, x3.w)`;

function expected(inputs: ReturnType<typeof composite>): Float64Array {
  const { x, x1, x2, x3 } = inputs;
  const out = new Float64Array(N * 4);
  const v = (a: Float32Array, i: number): Vec3 => [a[i * 4]!, a[i * 4 + 1]!, a[i * 4 + 2]!];
  for (let i = 0; i < N; i++) {
    out.set(
      waterShade({ facing: v(x, i), toEye: v(x1, i), planeNormal: PLANE, below: x1[i * 4 + 3]! > 0.5, ior: Math.fround(IOR), exactFresnel: x2[i * 4 + 3]! > 0.5, reflected: v(x2, i), behind: v(x3, i), transmittance: x[i * 4 + 3]!, waterColor: WATER, sunDirection: SUN, sunColor: SUN_COLOR, specular: SPECULAR, shininess: SHININESS, slopeVariance: x3[i * 4 + 3]! }),
      i * 4,
    );
  }
  return out;
}

/** Near the critical angle from below, eqs 2–4 have an infinite slope in cos θ: a float32 input is only good to that slope × ulp there. */
function nearCritical(inputs: ReturnType<typeof composite>, i: number): boolean {
  const { x, x1 } = inputs;
  if (x1[i * 4 + 3]! < 0.5) return false;
  const n: Vec3 = [x[i * 4]!, x[i * 4 + 1]!, x[i * 4 + 2]!];
  const e: Vec3 = [x1[i * 4]!, x1[i * 4 + 1]!, x1[i * 4 + 2]!];
  const dot = (a: Vec3, b: Vec3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const critical = (c: number): boolean => Math.abs(1 - IOR * Math.sqrt(Math.max(0, 1 - c * c))) < 1e-3;
  // the second reflection of a ray that crosses the plane is taken at cos = |r · plane|
  const r: Vec3 = [0, 1, 2].map((k) => 2 * dot(n, e) * n[k]! - e[k]!) as Vec3;
  return critical(Math.abs(dot(n, e))) || critical(Math.abs(dot(r, PLANE)));
}

describe('shoal_waterShade, the one water composite', () => {
  const source = resolveChunks(['water/shade.glsl']);
  const inputs = composite(71);
  const reference = expected(inputs);
  // Values are O(1) (colours ≤ 2 plus a glint ≤ 0.8); the Fresnel forms' own bounds (optics
  // tests: a few 1e-6 away from the critical angle) and the glint's power (α · a few ulp, relative)
  // dominate: 2e-5 absolute + 64 α ulp relative.
  const bound = (_: number, e: number): number => 2e-5 + 64 * SHININESS * EPS32 * Math.abs(e);
  const pick = (i: number): boolean => i % 4 < 3 && !nearCritical(inputs, Math.floor(i / 4));

  it('matches its float64 mirror on 20,000 inputs (both Fresnel forms, above and below)', () => {
    const out = gpu.evaluate({ source, expression: EXPRESSION, inputs: inputs.x, moreInputs: [inputs.x1, inputs.x2, inputs.x3] });
    const result = deviation(out, reference, bound, pick);
    expect(result.count).toBeGreaterThan(0.95 * 3 * N);
    expect(result).toMatchObject({ failures: 0 });
  });

  it('fails the same check when the composite mixes the wrong way (the check can fail)', () => {
    const chunk = plainChunkSource('water/shade.glsl');
    const wrong = 'mix(behind, waterColor, transmittance)';
    const broken = source.replace(chunk, chunk.replace('mix(waterColor, behind, transmittance)', wrong));
    expect(broken).toContain(wrong);
    const out = gpu.evaluate({ source: broken, expression: EXPRESSION, inputs: inputs.x, moreInputs: [inputs.x1, inputs.x2, inputs.x3] });
    expect(deviation(out, reference, bound, pick).failures).toBeGreaterThan(N);
  });
});

describe('shoal_waterShade: a reflected ray that crosses the mean plane', () => {
  it('is weighed by its second reflection: dropping that weight fails the float64 check', () => {
    const source = resolveChunks(['water/shade.glsl']);
    const inputs = composite(72);
    const reference = expected(inputs);
    const chunk = plainChunkSource('water/shade.glsl');
    const broken = source.replace(chunk, chunk.replace('reflected = mix(waterColor, reflected, again);', ''));
    expect(broken).not.toBe(source);
    const bound = (_: number, e: number): number => 2e-5 + 64 * SHININESS * EPS32 * Math.abs(e);
    const pick = (i: number): boolean => i % 4 < 3 && !nearCritical(inputs, Math.floor(i / 4));
    const out = gpu.evaluate({ source: broken, expression: EXPRESSION, inputs: inputs.x, moreInputs: [inputs.x1, inputs.x2, inputs.x3] });
    // a quarter of random facing/eye pairs send the reflected ray across a plane
    expect(deviation(out, reference, bound, pick).failures).toBeGreaterThan(0.1 * 3 * N);
  });
});

describe('the glint filter (Toksvig): the unfiltered lobe averaged over the slopes it stands for', () => {
  // Independent of the closed form: Monte Carlo over Gaussian slopes of variance σ² per axis, the
  // plain Phong glint at each tilted normal, averaged; against the composite's filtered glint at
  // the mean normal. The closed form is a small-angle Gaussian fit of the lobe, each of its two
  // axes widened by its own factor: at the peak it is exact to ~0.5% (measured), over a patch of
  // view directions it keeps the energy within 1.4%, and over a patch twice as wide its shape is
  // off by 2–9% (relative L1). A low sun tells the anisotropic widening (4σ²(N·L)² across the plane
  // of incidence) from an isotropic one, which is 10–55% off at the peak here; one exponent for
  // both axes (their geometric mean) keeps the peak but not the streak: 15–34% too much energy at
  // suns 0.3 and 0.15 high, a shape off by 9–48%.
  const glint = (sun: Vec3, toEye: Vec3, variance: number): number =>
    waterShade({ facing: [0, 1, 0], toEye, planeNormal: [0, 1, 0], below: false, ior: 1.333, exactFresnel: true, reflected: [0, 0, 0], behind: [0, 0, 0], transmittance: 0, waterColor: [0, 0, 0], sunDirection: sun, sunColor: [1, 1, 1], specular: 1, shininess: 200, slopeVariance: variance })[0];
  const averaged = (sun: Vec3, toEye: Vec3, variance: number, samples: number, random: () => number): number => {
    let sum = 0;
    const sigma = Math.sqrt(variance);
    for (let s = 0; s < samples; s++) {
      // Box–Muller: two independent normal slopes
      const u = Math.max(random(), 1e-12);
      const a = 2 * Math.PI * random();
      const r = sigma * Math.sqrt(-2 * Math.log(u));
      const n = perturbNormal([0, 1, 0], [r * Math.cos(a), 0, r * Math.sin(a)]);
      sum += phong(n, sun, toEye, [0, 0, 0], [0, 0, 0], [1, 1, 1], 200, [0, 0, 0], [0, 0, 0], [1, 1, 1])[0];
    }
    return sum / samples;
  };

  it.each([
    [0.002, 0.8],
    [0.01, 0.8],
    [0.002, 0.3],
    [0.01, 0.3],
    [0.01, 0.15],
  ])('keeps the energy and shape of slopes of variance %f per axis, sun height %f (peak within 3%%, patch within 5%%, shape within 12%%)', (variance, sunHeight) => {
    const random = seededRandom(91);
    const sun = normalize([0.5, sunHeight, -0.3]);
    // the eye where the flat water's mirror shows the sun, and directions around it
    const mirrorEye = normalize([-sun[0], sun[1], -sun[2]]);
    const peakTruth = averaged(sun, mirrorEye, variance, 100_000, random);
    expect(glint(sun, mirrorEye, variance) / peakTruth).toBeGreaterThan(0.97);
    expect(glint(sun, mirrorEye, variance) / peakTruth).toBeLessThan(1.03);
    const spread = Math.sqrt(variance);
    const patch: Vec3[] = [];
    for (let a = -2; a <= 2; a++) for (let b = -2; b <= 2; b++) patch.push(normalize([mirrorEye[0] + spread * a, mirrorEye[1], mirrorEye[2] + spread * b]));
    const truth = patch.reduce((sum, v) => sum + averaged(sun, v, variance, 8_000, random), 0);
    const filtered = patch.reduce((sum, v) => sum + glint(sun, v, variance), 0);
    expect(filtered / truth).toBeGreaterThan(0.95);
    expect(filtered / truth).toBeLessThan(1.05);
    // the shape: over a patch twice as wide, the summed |filtered − averaged| against the averaged
    let error = 0;
    let total = 0;
    for (let a = -4; a <= 4; a++) {
      for (let b = -4; b <= 4; b++) {
        const v = normalize([mirrorEye[0] + 2 * spread * a, mirrorEye[1], mirrorEye[2] + 2 * spread * b]);
        const t = averaged(sun, v, variance, 4_000, random);
        error += Math.abs(glint(sun, v, variance) - t);
        total += t;
      }
    }
    expect(error / total).toBeLessThan(0.12);
    // without the filter the peak is √((1 + a)(1 + a (N·L)²)) times too bright (a = 4σ²α): 2–8× here
    expect(glint(sun, mirrorEye, 0) / peakTruth).toBeGreaterThan(1.8);
  });
});

describe('shoal_rippleNormal (eqs 10–13 on the fBm gradient, filtered to the footprint)', () => {
  it('is perturbNormal(up, −slope · ∇fbm_filtered), with slope² · the unresolved variance, on 20,000 inputs', () => {
    const random = seededRandom(73);
    const x = new Float32Array(N * 4);
    for (let i = 0; i < N; i++) x.set([-8 + 16 * random(), -8 + 16 * random(), 8 * random(), random() < 0.2 ? 0 : 2 * random() ** 2], i * 4);
    const slope = 0.05;
    const out = gpu.evaluate({ source: resolveChunks(['water/ripple-normal.glsl']), expression: `shoal_rippleNormal(x.xy, x.z, ${slope}, x.w)`, inputs: x });
    const want = new Float64Array(N * 4);
    const s = Math.fround(slope);
    for (let i = 0; i < N; i++) {
      const [qx, qy, t, footprint] = [x[i * 4]!, x[i * 4 + 1]!, x[i * 4 + 2]!, x[i * 4 + 3]!];
      const { sum, unresolved } = fbmGradFiltered(qx, qy, t, 3, 2, 0.5, footprint);
      want.set([...perturbNormal([0, 1, 0], [-s * sum[1], 0, -s * sum[2]]), s * s * unresolved], i * 4);
    }
    // The fBm gradient's bound from the noise suite (three octaves, |p| ≤ 8·4 + 2·32), times the
    // slope; normalising a vector within 0.1 of up does not amplify it. The variance is slope² times
    // a sum over three octaves of (1 − w²) · 2.6, where 1 − w² cancels: a few ulp of its largest
    // (slope² · 7.8). An unfiltered or sign-flipped gradient moves the normal by up to ~0.1.
    const pMax = 8 * 4 + 2 * 32;
    const gradientBound = 4 * 2 ** 2 * (40 * 8 * EPS32 * pMax + 4e-6);
    expect(deviation(out, want, (i) => (i % 4 === 3 ? 16 * EPS32 * s * s * 7.8 : slope * gradientBound))).toMatchObject({ failures: 0 });
    // the filter is at work: some normals are flattened, some variance is carried
    expect(want.filter((_, i) => i % 4 === 3 && want[i]! > 0.5 * s * s * 2.6 * 3).length).toBeGreaterThan(N / 10);
  });
});

describe('shoal_waterReflectedRay (water/reflected-ray.glsl)', () => {
  it('is the mirror direction, or across the plane its second reflection: unit, on the eye\'s side, on 20,000 inputs', () => {
    const { x, x1 } = composite(74);
    const source = resolveChunks(['water/reflected-ray.glsl']);
    const out = gpu.evaluate({ source, expression: `vec4(shoal_waterReflectedRay(x.xyz, x1.xyz, ${glslVec3(PLANE)}, x1.w > 0.5), 0.0)`, inputs: x, moreInputs: [x1] });
    const dot = (a: Vec3, b: Vec3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let crossed = 0;
    for (let i = 0; i < N; i++) {
      const n: Vec3 = [x[i * 4]!, x[i * 4 + 1]!, x[i * 4 + 2]!];
      const e: Vec3 = [x1[i * 4]!, x1[i * 4 + 1]!, x1[i * 4 + 2]!];
      const side = x1[i * 4 + 3]! > 0.5 ? -1 : 1;
      // the mirror law: r = 2(n·e)n − e; a ray that crosses the plane is mirrored in it
      let r: Vec3 = [0, 1, 2].map((k) => 2 * dot(n, e) * n[k]! - e[k]!) as Vec3;
      if (side * dot(r, PLANE) < 0) {
        crossed++;
        r = [0, 1, 2].map((k) => r[k]! - 2 * dot(r, PLANE) * PLANE[k]!) as Vec3;
      }
      const got: Vec3 = [out[i * 4]!, out[i * 4 + 1]!, out[i * 4 + 2]!];
      for (let k = 0; k < 3; k++) expect(Math.abs(got[k]! - r[k]!)).toBeLessThan(1e-5);
      expect(side * dot(got, PLANE)).toBeGreaterThan(-1e-5);
    }
    expect(crossed).toBeGreaterThan(N / 10);
  });
});
