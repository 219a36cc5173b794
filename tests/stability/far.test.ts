import { resolveChunks } from '@shoal/shaders';
import { compareImages, createHeadlessRenderer, type HeadlessRenderer } from '@shoal/testkit';
import { createLakeScene } from '@shoal/three';
import { useEvaluator } from '../helpers/gpu';
import { fmt, recordStability } from '../helpers/stability';
import { simplexNoiseGrad } from '@shoal/reference';

// Case 2: water and terrain far from the world origin.
const gpu = useEvaluator();
const source = resolveChunks(['water/ripple.glsl']);
let kit: HeadlessRenderer;
beforeAll(() => {
  kit = createHeadlessRenderer({ width: 160, height: 160 });
});
afterAll(() => kit.dispose());

const DISTANCES = [1e4, 1e5];

/** RMS error of eq 7 offsets at world x, z = X0 + local, against float64, as a share of the signal. */
function rippleError(X0: number, rebase: boolean): number {
  const n = 4096;
  const local = Array.from({ length: n }, (_, i) => [(i % 64) * 0.3, Math.floor(i / 64) * 0.3]);
  const period = 867 / 0.35;
  const origin = rebase ? X0 - Math.floor(X0 / period) * period : X0;
  // what the GPU is given: world coordinates in float32 (naive), or local + reduced origin (Shoal)
  const inputs = local.map(([x, z]) => [x! + origin, z! + origin]);
  const out = gpu.evaluate({ source, expression: 'shoal_rippleOffset(x.xy, 12.5, 0.35, 0.4, 0.02)', inputs });
  let e = 0;
  let r = 0;
  local.forEach(([x, z], i) => {
    const truth = 0.02 * simplexNoiseGrad((X0 + x!) * 0.35, (X0 + z!) * 0.35, 12.5 * 0.4)[0];
    e += (out[i * 4]! - truth) ** 2;
    r += truth * truth;
  });
  return Math.sqrt(e / r);
}

it('ripples at 1e4 and 1e5 units (and 1e6): the rebased origin keeps them; raw world coordinates degrade', () => {
  const distances = [...DISTANCES, 1e6];
  const naive = distances.map((d) => rippleError(d, false));
  const shoal = distances.map((d) => rippleError(d, true));
  for (const e of shoal) expect(e).toBeLessThan(0.002);
  // measured, not assumed: the naive error grows ~10× per decade of distance (ulp of the
  // coordinate); at 1e5 it is about 1% of the signal, at 1e6 about a tenth
  for (let i = 1; i < naive.length; i++) expect(naive[i]!).toBeGreaterThan(4 * naive[i - 1]!);
  expect(naive[2]!).toBeGreaterThan(0.05);
  recordStability({
    id: '02a',
    case: 'Water 1e4 and 1e5 units from the world origin',
    breaks: 'the noise is evaluated at world x, z: float32 keeps ulp(x·scale) ≈ 0.002–0.004 noise units there, and the skewing cancels it into every coordinate',
    naive: `ripple error ${fmt(100 * naive[0]!, 2)}% (1e4), ${fmt(100 * naive[1]!, 1)}% (1e5), ${fmt(100 * naive[2]!, 0)}% (1e6) of the signal`,
    shoal: 'local position + the surface origin reduced modulo the noise period (867 units, exact) on the CPU; view vectors relative to the camera',
    measured: `Shoal ripple error ${fmt(100 * shoal[0]!, 3)}% (1e4), ${fmt(100 * shoal[1]!, 3)}% (1e5), ${fmt(100 * shoal[2]!, 3)}% (1e6)`,
  });
});

it('the whole lake scene moved 1e4 and 1e5 units away renders as it does at the origin', () => {
  // The ripples are anchored to the world (water moved by a path shows other ripples), so the
  // scene moves by the whole number of ripple periods (867 noise units) nearest each distance:
  // there the same ripples are due, and any difference is float32's.
  const period = 867 / 0.35;
  const render = (offset: number) => {
    const lake = createLakeScene({ time: 2 });
    for (const object of [lake.terrain, lake.water]) object.position.x += offset, object.position.z += offset;
    lake.camera.position.x += offset;
    lake.camera.position.z += offset;
    lake.camera.updateMatrixWorld();
    lake.scene.updateMatrixWorld();
    kit.renderer.render(lake.scene, lake.camera);
    const image = kit.readPixels();
    lake.dispose();
    return image;
  };
  const origin = render(0);
  const results = DISTANCES.map((d) => compareImages(origin, render(Math.round(d / period) * period), { threshold: 0.1 }));
  // the view matrices are formed in double on the CPU; what remains is the depth buffer and the
  // projection's own float32 rounding of camera-space positions: a few pixels along edges
  for (const result of results) {
    expect(result.ssim).toBeGreaterThan(0.98);
    expect(result.ratio).toBeLessThan(0.01);
  }
  recordStability({
    id: '02b',
    case: 'The lake scene (terrain, water, camera) 1e4 and 1e5 units from the origin',
    breaks: 'shaders that work in world coordinates lose their detail and their view vectors far out',
    naive: 'see 02a (ripples); a terrain shaped in world coordinates would slide and quantise the same way',
    shoal: 'terrain shaped in its own frame and lit in view space; water as in 02a',
    measured: DISTANCES.map((d, i) => `${fmt(d, 0)}: SSIM ${fmt(results[i]!.ssim, 4)}, ${fmt(100 * results[i]!.ratio, 2)}% pixels differ from the render at the origin`).join('<br>'),
  });
});
