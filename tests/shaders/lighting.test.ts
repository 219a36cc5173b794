import { resolveChunks } from '@shoal/shaders';
import { useEvaluator } from '../helpers/gpu';
import { seededRandom } from '../helpers/random';
import { deviation } from '../helpers/tolerance';
import { pack, packExpected, unitVectors } from '../helpers/vectors';
import { perturbNormal, phong, reflectLight, skyColor, type Vec3 } from '@shoal/reference';

const gpu = useEvaluator();
const N = 20_000;

describe('shoal_perturbNormal (eqs 10–13)', () => {
  const source = resolveChunks(['surface/perturb-normal.glsl']);
  // n0 of lengths 0.5–2.3 (the chunk normalises it), gradients of length 0–3.2
  const normals = unitVectors(N, 1).map((n, i) => n.map((c) => c * (0.5 + (i % 7) * 0.3)) as Vec3);
  const gradients = unitVectors(N, 2).map((g, i) => g.map((c) => c * (i % 5) * 0.8) as Vec3);
  const x = pack(normals);
  const x1 = pack(gradients);

  it('matches the float64 equations on 20,000 normal/gradient pairs', () => {
    const out = gpu.evaluate({ source, expression: 'shoal_perturbNormal(x.xyz, x1.xyz)', inputs: x, moreInputs: [x1] });
    // Two normalisations and a projection of values of size ≤ 4: ~10 roundings of 4 → 5e-6.
    const expected = packExpected(normals.map((n, i) => perturbNormal(n, gradients[i]!)));
    expect(deviation(out, expected, () => 5e-6)).toMatchObject({ failures: 0 });
  });

  it('returns unit normals, unchanged for a zero gradient or one parallel to n0', () => {
    const out = gpu.evaluate({
      source,
      expression: 'vec3(length(shoal_perturbNormal(x.xyz, x1.xyz)), distance(shoal_perturbNormal(x.xyz, vec3(0.0)), normalize(x.xyz)), distance(shoal_perturbNormal(x.xyz, 3.7 * x.xyz), normalize(x.xyz)))',
      inputs: x,
      moreInputs: [x1],
    });
    for (let i = 0; i < N; i++) {
      expect(Math.abs(out[i * 4]! - 1)).toBeLessThan(1e-6); // normalize() in float32: ~2 ulp
      expect(out[i * 4 + 1]!).toBeLessThan(1e-6);
      // g ∥ n0: g⊥ is the difference of two values of size ≤ 8, so it is ~8·ulp(8) ≈ 4e-6, not 0
      expect(out[i * 4 + 2]!).toBeLessThan(1e-5);
    }
  });
});

describe('shoal_reflect (eq 15) and shoal_phong (eq 14)', () => {
  const source = resolveChunks(['lighting/phong.glsl']);
  const normals = unitVectors(N, 3);
  const lights = unitVectors(N, 4);
  const views = unitVectors(N, 5);

  it('reflects L about N as 2(L·N)N − L', () => {
    const out = gpu.evaluate({ source, expression: 'shoal_reflect(x.xyz, x1.xyz)', inputs: pack(lights), moreInputs: [pack(normals)] });
    const expected = packExpected(lights.map((l, i) => reflectLight(l, normals[i]!)));
    expect(deviation(out, expected, () => 2e-6)).toMatchObject({ failures: 0 });
  });

  it('matches the float64 Phong model with ambient, diffuse and specular terms', () => {
    const random = seededRandom(6);
    const alphas = Array.from({ length: N }, () => [1 + random() * 200]);
    const ka: Vec3 = [0.1, 0.12, 0.15];
    const kd: Vec3 = [0.5, 0.6, 0.4];
    const ks: Vec3 = [0.9, 0.9, 0.8];
    const ia: Vec3 = [0.4, 0.45, 0.5];
    const id: Vec3 = [1.0, 0.95, 0.9];
    const is: Vec3 = [1.0, 1.0, 0.95];
    const glsl = (v: Vec3): string => `vec3(${v.join(', ')})`;
    const out = gpu.evaluate({
      source,
      expression: `shoal_phong(x.xyz, x1.xyz, x2.xyz, ${glsl(ka)}, ${glsl(kd)}, ${glsl(ks)}, x3.x, ${glsl(ia)}, ${glsl(id)}, ${glsl(is)})`,
      inputs: pack(normals),
      moreInputs: [pack(lights), pack(views), pack(alphas)],
    });
    const expected = packExpected(normals.map((n, i) => phong(n, lights[i]!, views[i]!, ka, kd, ks, alphas[i]![0]!, ia, id, is)));
    // pow(r, α) has relative error ~α·ulp(r)/r + pow's own few ulp: bound 2e-6 + 4e-5·α·value.
    expect(deviation(out, expected, (i, e) => 2e-6 + 4e-5 * alphas[Math.floor(i / 4)]![0]! * Math.abs(e))).toMatchObject({ failures: 0 });
  });

  it('gives only the ambient term when the light is behind the surface', () => {
    const out = gpu.evaluate({
      source,
      expression: 'shoal_phong(vec3(0.0, 1.0, 0.0), normalize(vec3(0.3, -0.5, 0.1)), vec3(0.0, 1.0, 0.0), vec3(0.1), vec3(1.0), vec3(1.0), 8.0, vec3(1.0), vec3(1.0), vec3(1.0))',
      inputs: [[0]],
    });
    expect(Array.from(out.slice(0, 3))).toEqual([expect.closeTo(0.1, 7), expect.closeTo(0.1, 7), expect.closeTo(0.1, 7)]);
  });
});

describe('shoal_skyColor', () => {
  const source = resolveChunks(['lighting/sky.glsl']);
  it('matches its float64 definition on 20,000 directions', () => {
    const dirs = unitVectors(N, 9);
    const sun = [0.45, 0.55, -0.7].map((v, _, a) => v / Math.hypot(...a)) as Vec3;
    const out = gpu.evaluate({ source, expression: `shoal_skyColor(x.xyz, vec3(${sun.join(', ')}), vec3(0.7, 0.8, 0.9), vec3(0.2, 0.4, 0.8), vec3(20.0))`, inputs: pack(dirs) });
    const expected = packExpected(dirs.map((d) => skyColor(d, sun, [0.7, 0.8, 0.9], [0.2, 0.4, 0.8], [20, 20, 20])));
    // pow(t, 2000) near t = 1 has relative error ~2000·ulp(t) ≈ 2.4e-4 (times the sun's 20): so the
    // bound is relative, 3e-4·value, plus 2e-6 for the gradient's few roundings
    expect(deviation(out, expected, (_, e) => 2e-6 + 3e-4 * Math.abs(e), (i) => i % 4 < 3)).toMatchObject({ failures: 0 });
  });
});
