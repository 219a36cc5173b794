import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { compareImages, createHeadlessRenderer, readPNG, type HeadlessRenderer } from '@shoal/testkit';
import { createLakeScene, type LakeSceneOptions } from '@shoal/three';

// Golden images of the lake scene; regenerate with `npm run goldens` (scripts/update-goldens.mjs)
// after an intended change of the look. On a mismatch the diff is written to test-output/.
const dir = 'tests/three/goldens';
const { width, height, cases } = JSON.parse(readFileSync(`${dir}/cases.json`, 'utf8')) as {
  width: number;
  height: number;
  cases: Record<string, LakeSceneOptions>;
};

let kit: HeadlessRenderer;
beforeAll(() => {
  kit = createHeadlessRenderer({ width, height });
});
afterAll(() => kit.dispose());

it.each(Object.entries(cases))('%s matches its golden image', (name, options) => {
  const lake = createLakeScene({ aspect: width / height, ...options });
  kit.renderer.render(lake.scene, lake.camera);
  const image = kit.readPixels();
  lake.dispose();
  const comparison = compareImages(image, readPNG(`${dir}/${name}.png`), { threshold: 0.1 });
  if (comparison.mismatched > 0) {
    mkdirSync('test-output', { recursive: true });
    writeFileSync(`test-output/golden-${name}-diff.png`, comparison.diffPNG);
  }
  // llvmpipe is deterministic on one machine (0 here); another CPU's llvmpipe or a GPU rounds
  // the noise and the sparkling glints differently: allow 0.5% of pixels and SSIM ≥ 0.98.
  expect(comparison.ratio).toBeLessThan(0.005);
  expect(comparison.ssim).toBeGreaterThan(0.98);
});

it('the comparison fails on a different look (strong noise vs the default)', () => {
  const lake = createLakeScene({ aspect: width / height, ...cases['lake-default'], terrain: { noiseStrength: 1.2 } });
  kit.renderer.render(lake.scene, lake.camera);
  const comparison = compareImages(kit.readPixels(), readPNG(`${dir}/lake-default.png`), { threshold: 0.1 });
  lake.dispose();
  expect(comparison.ratio).toBeGreaterThan(0.05);
});
