// The underwater view's accuracy goal (issue 11), asserted: Shoal's default seen from below the
// surface (Snell's window, and the bed's total reflection past the critical angle) is held to the
// bound of the views from above, mean CIEDE2000 ≤ 2.5 and MAE ≤ 0.02 over the water, against the
// float64 reference — the bench reports it at 128² on the converged reference (docs/bench,
// "Goals"); this checks it here on a smaller one. A water that bends nothing (ior 1: no window,
// no total reflection) fails the same bound, so it can.
import { createHeadlessRenderer, type HeadlessRenderer, type RGBA8Image } from '@shoal/testkit';
import { encodeSRGB, renderConverged } from '@shoal/reference';
import { ImageScorer, referenceSceneFromLake } from '@shoal/bench';
import { SRGBColorSpace, WebGLRenderTarget } from 'three';
import { createLakeScene, type WaterSystemOptions } from '@shoal/three';

const SIZE = 64;
let kit: HeadlessRenderer;
let scorer: ImageScorer;

beforeAll(async () => {
  kit = createHeadlessRenderer({ width: SIZE, height: SIZE });
  const lake = createLakeScene({ time: 2, view: 'underwater' });
  // a small budget: 8 × 8 samples a set where the two sets disagree
  const reference = await renderConverged(referenceSceneFromLake(lake), SIZE, SIZE, { maxSamples: 8, gridCells: 512, workers: 2 });
  lake.dispose();
  scorer = new ImageScorer({ width: SIZE, height: SIZE, data: encodeSRGB(reference) }, reference.waterMask);
}, 240_000);
afterAll(() => kit?.dispose());

/** The lake from below with `water`'s options, drawn into a target as the bench draws it. */
function drawn(water: WaterSystemOptions): RGBA8Image {
  const lake = createLakeScene({ time: 2, view: 'underwater', water });
  const target = new WebGLRenderTarget(SIZE, SIZE, { depthBuffer: true });
  target.texture.colorSpace = SRGBColorSpace;
  kit.renderer.setRenderTarget(target);
  kit.renderer.render(lake.scene, lake.camera);
  const image = kit.readPixels(target);
  kit.renderer.setRenderTarget(null);
  target.dispose();
  lake.dispose();
  return image;
}

it("Shoal's default seen from below is within the views' bound over the water, and a water that bends nothing is not", () => {
  const shoal = scorer.score(drawn({}));
  const unbent = scorer.score(drawn({ ior: 1 }));
  // measured at 64²: ΔE00 1.73, MAE 0.0150 (the bench's converged 128²: 1.71, 0.0151); ior 1: 27.9
  expect(shoal.water.pixels).toBeGreaterThan(0.9 * SIZE * SIZE);
  expect(shoal.water.deltaE).toBeLessThanOrEqual(2.5);
  expect(shoal.water.mae).toBeLessThanOrEqual(0.02);
  expect(unbent.water.deltaE).toBeGreaterThan(2.5);
});
