// The water composite (shaders/water/shade.glsl) and the ripple normal (water/ripple-normal.glsl)
// against their float64 mirrors in @shoal/reference, and the broken-composite case that shows the
// comparison can fail.
import { plainChunkSource, resolveChunks } from '@shoal/shaders';
import { fbmGrad, normalize, perturbNormal, waterShade, type Vec3 } from '@shoal/reference';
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

/** Per evaluation: x = (facing, transmittance), x1 = (toEye, below), x2 = (reflected, exact), x3 = behind. */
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
    x3!.set([random() * 2, random() * 2, random() * 2, 0], i * 4);
  }
  return { x: x!, x1: x1!, x2: x2!, x3: x3! };
}

const glslVec3 = (v: Vec3): string => `vec3(${v.map((c) => c.toFixed(9)).join(', ')})`;
const EXPRESSION = `shoal_waterShade(x.xyz, x1.xyz, x1.w > 0.5, ${IOR}, x2.w > 0.5, x2.xyz, x3.xyz, x.w, ${glslVec3(WATER)}, ${glslVec3(SUN)}, ${glslVec3(SUN_COLOR)}, ${SPECULAR}, ${SHININESS}.0)`;

function expected(inputs: ReturnType<typeof composite>): Float64Array {
  const { x, x1, x2, x3 } = inputs;
  const out = new Float64Array(N * 4);
  const v = (a: Float32Array, i: number): Vec3 => [a[i * 4]!, a[i * 4 + 1]!, a[i * 4 + 2]!];
  for (let i = 0; i < N; i++) {
    out.set(
      waterShade({ facing: v(x, i), toEye: v(x1, i), below: x1[i * 4 + 3]! > 0.5, ior: Math.fround(IOR), exactFresnel: x2[i * 4 + 3]! > 0.5, reflected: v(x2, i), behind: v(x3, i), transmittance: x[i * 4 + 3]!, waterColor: WATER, sunDirection: SUN, sunColor: SUN_COLOR, specular: SPECULAR, shininess: SHININESS }),
      i * 4,
    );
  }
  return out;
}

/** Near the critical angle from below, eqs 2–4 have an infinite slope in cos θ: a float32 input is only good to that slope × ulp there. */
function nearCritical(inputs: ReturnType<typeof composite>, i: number): boolean {
  const { x, x1 } = inputs;
  if (x1[i * 4 + 3]! < 0.5) return false;
  const c = Math.abs(x[i * 4]! * x1[i * 4]! + x[i * 4 + 1]! * x1[i * 4 + 1]! + x[i * 4 + 2]! * x1[i * 4 + 2]!);
  const sinT = IOR * Math.sqrt(Math.max(0, 1 - c * c));
  return Math.abs(1 - sinT) < 1e-3;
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

describe('shoal_rippleNormal (eqs 10–13 on the fBm gradient, footprint fade)', () => {
  it('is perturbNormal(up, −fade · slope · ∇fbm) on 20,000 inputs', () => {
    const random = seededRandom(73);
    const x = new Float32Array(N * 4);
    for (let i = 0; i < N; i++) x.set([-8 + 16 * random(), -8 + 16 * random(), 8 * random(), random() < 0.2 ? 0 : 0.5 * random()], i * 4);
    const slope = 0.05;
    const out = gpu.evaluate({ source: resolveChunks(['water/ripple-normal.glsl']), expression: `shoal_rippleNormal(x.xy, x.z, ${slope}, x.w)`, inputs: x });
    const want = new Float64Array(N * 4);
    for (let i = 0; i < N; i++) {
      const [qx, qy, t, footprint] = [x[i * 4]!, x[i * 4 + 1]!, x[i * 4 + 2]!, x[i * 4 + 3]!];
      const fbm = fbmGrad(qx, qy, t, 3, 2, 0.5);
      const finest = footprint * 4; // 2^(3 − 1): the default three octaves
      const fade = 1 / (1 + 16 * finest * finest);
      want.set(perturbNormal([0, 1, 0], [-fade * Math.fround(slope) * fbm[1], 0, -fade * Math.fround(slope) * fbm[2]]), i * 4);
    }
    // The fBm gradient's bound from the noise suite (three octaves, |p| ≤ 8·4 + 2·32), times the
    // slope; normalising a vector within 0.1 of up does not amplify it. A missing fade or a
    // flipped sign moves the normal by up to ~0.1.
    const pMax = 8 * 4 + 2 * 32;
    const gradientBound = 4 * 2 ** 2 * (40 * 8 * EPS32 * pMax + 4e-6);
    expect(deviation(out, want, () => slope * gradientBound, (i) => i % 4 < 3)).toMatchObject({ failures: 0 });
  });
});
