// The checks in this folder must be able to fail: each case breaks one chunk the way a typo would
// and shows that comparing with the float64 reference (same bounds as the chunk's own suite) flags it.
import { plainChunkSource, resolveChunks, type ChunkPath } from '@shoal/shaders';
import { ShaderCompileError } from '@shoal/testkit';
import { useEvaluator } from '../helpers/gpu';
import { randomInputs } from '../helpers/random';
import { deviation, EPS32 } from '../helpers/tolerance';
import { fresnelExact, simplexNoiseGrad, perturbNormal, type Vec3 } from '@shoal/reference';

const gpu = useEvaluator();

/** The resolved source of `path` with one substring of that chunk replaced (it must occur). */
function broken(path: ChunkPath, from: string, to: string): string {
  const chunk = plainChunkSource(path);
  expect(chunk).toContain(from);
  return resolveChunks([path]).replace(chunk, chunk.replace(from, to));
}

it('a wrong noise scale fails the simplex value check', () => {
  const x = randomInputs(10_000, [[-8, 8], [-8, 8], [-8, 8]], 7);
  const source = broken('noise/simplex3d.glsl', 'const float scale = 105.0;', 'const float scale = 104.0;');
  const out = gpu.evaluate({ source, expression: 'shoal_snoiseGrad(x.xyz)', inputs: x });
  const expected = Float64Array.from({ length: x.length }, (_, k) => (k % 4 === 0 ? simplexNoiseGrad(x[k]!, x[k + 1]!, x[k + 2]!)[0] : 0));
  expect(deviation(out, expected, () => 3 * 8 * EPS32 * 8 + 4e-7, (i) => i % 4 === 0).failures).toBeGreaterThan(1000);
});

it('a missing factor in the noise gradient fails the gradient check', () => {
  const x = randomInputs(10_000, [[-8, 8], [-8, 8], [-8, 8]], 7);
  const source = broken('noise/simplex3d.glsl', '- 8.0 * (t.x * d0', '- 4.0 * (t.x * d0');
  const out = gpu.evaluate({ source, expression: 'shoal_snoiseGrad(x.xyz)', inputs: x });
  const expected = new Float64Array(x.length);
  for (let i = 0; i < 10_000; i++) expected.set(simplexNoiseGrad(x[i * 4]!, x[i * 4 + 1]!, x[i * 4 + 2]!), i * 4);
  expect(deviation(out, expected, () => 40 * 8 * EPS32 * 8 + 4e-6, (i) => i % 4 !== 0).failures).toBeGreaterThan(1000);
});

it('swapped indices in eq 3 fail the Fresnel check', () => {
  const x = randomInputs(10_000, [[0, 1], [1, 2.5], [1, 2.5]], 23);
  const source = broken('optics/fresnel-exact.glsl', '(n1 * cosT - n2 * cosI)', '(n2 * cosT - n1 * cosI)');
  const out = gpu.evaluate({ source, expression: 'shoal_fresnelExact(x.x, x.y, x.z)', inputs: x });
  const expected = Float64Array.from({ length: x.length }, (_, k) => (k % 4 === 0 ? fresnelExact(x[k]!, x[k + 1]!, x[k + 2]!) : 0));
  expect(deviation(out, expected, () => 1e-4, (i) => i % 4 === 0).failures).toBeGreaterThan(1000);
});

it('adding instead of removing the parallel part (eq 11) fails the perturbed-normal check', () => {
  const n0: Vec3[] = Array.from({ length: 5000 }, (_, i) => [Math.sin(i), 1 + Math.cos(i * 0.7), Math.sin(i * 1.3)]);
  const g: Vec3[] = Array.from({ length: 5000 }, (_, i) => [Math.cos(i * 0.3), Math.sin(i * 0.9), Math.cos(i * 2.1)]);
  const source = broken('surface/perturb-normal.glsl', 'g - gParallel', 'g + gParallel');
  const out = gpu.evaluate({
    source,
    expression: 'shoal_perturbNormal(x.xyz, x1.xyz)',
    inputs: Float32Array.from(n0.flatMap((v) => [...v, 0])),
    moreInputs: [Float32Array.from(g.flatMap((v) => [...v, 0]))],
  });
  const expected = Float64Array.from(n0.flatMap((v, i) => [...perturbNormal(v, g[i]!), 0]));
  expect(deviation(out, expected, () => 5e-6).failures).toBeGreaterThan(1000);
});

it('a syntax error in a chunk is a ShaderCompileError naming the line', () => {
  const source = broken('lighting/reflect.glsl', 'return 2.0 * dot(L, N) * N - L;', 'return 2.0 * dot(L, N) * N - L');
  expect(() => gpu.get().compile(source)).toThrow(ShaderCompileError);
  expect(() => gpu.get().compile(source)).toThrow(/> +\d+ \| vec3 shoal_reflect/);
});
