// The sanity ladder (docs/bench): every deliberate degradation of Shoal's default scores worse
// than the default, and no water scores worst, on every metric the bench ranks by — against the
// converged reference, averaged over the bench's views. SSIM of the water region is run through
// the same ladder to show a metric that cannot rank failing it.
import { createHeadlessRenderer, type HeadlessRenderer } from '@shoal/testkit';
import { encodeSRGB, renderConverged } from '@shoal/reference';
import { DEFAULT_RUNG, ImageScorer, LADDER, referenceSceneFromLake, type ImageScore } from '@shoal/bench';
import { SRGBColorSpace, WebGLRenderTarget } from 'three';
import { createLakeScene, type LakeView } from '@shoal/three';

const SIZE = 48;
const VIEWS: LakeView[] = ['default', 'grazing'];
let kit: HeadlessRenderer;
/** Per rung, its scores in each view. */
const scores = new Map<string, ImageScore[]>();
/** The accurate end (issue 11), scored against the same references: per configuration, its scores in each view. */
const ACCURATE = {
  default: {},
  'traced + 6×6 samples': { lookups: 'traced', samples: 6 },
  // the same without the opaque pass's image: a separate refraction (at the view's full size, as
  // the copy is, so the refraction itself is no worse) has no depth of the camera's own
  'traced + 6×6 samples, separate refraction': { lookups: 'traced', samples: 6, refraction: 'separate', resolutionScale: 1 },
} as const;
const accurate = new Map<string, ImageScore[]>();
const tracedFrames = new Map<string, boolean[]>();

beforeAll(async () => {
  kit = createHeadlessRenderer({ width: SIZE, height: SIZE });
  for (const view of VIEWS) {
    const lake = createLakeScene({ time: 2, view });
    // a small budget (8 × 8 a set where the sets disagree): enough to rank, not the bench's full convergence
    const reference = await renderConverged(referenceSceneFromLake(lake), SIZE, SIZE, { maxSamples: 8, gridCells: 512, workers: 2 });
    lake.dispose();
    const scorer = new ImageScorer({ width: SIZE, height: SIZE, data: encodeSRGB(reference) }, reference.waterMask);
    // into a target, as the bench draws (headless-gl's canvas cannot hand over its depth)
    const target = new WebGLRenderTarget(SIZE, SIZE, { depthBuffer: true });
    target.texture.colorSpace = SRGBColorSpace;
    for (const [name, water] of Object.entries(ACCURATE)) {
      const built = createLakeScene({ time: 2, view, water });
      kit.renderer.setRenderTarget(target);
      kit.renderer.render(built.scene, built.camera);
      tracedFrames.set(name, [...(tracedFrames.get(name) ?? []), built.water.lastFrame.traced]);
      accurate.set(name, [...(accurate.get(name) ?? []), scorer.score(kit.readPixels(target))]);
      kit.renderer.setRenderTarget(null);
      built.dispose();
    }
    target.dispose();
    for (const rung of [DEFAULT_RUNG, ...LADDER]) {
      const built = rung.build(1, 2);
      built.setView(view);
      kit.renderer.render(built.scene, built.camera);
      scores.set(rung.name, [...(scores.get(rung.name) ?? []), scorer.score(kit.readPixels())]);
      built.dispose();
    }
  }
}, 240_000);
afterAll(() => kit?.dispose());

/** A metric's error for a rung, the mean over the views (bigger is worse). */
type Metric = (score: ImageScore) => number;
const meanOver = (rung: string, metric: Metric): number => scores.get(rung)!.reduce((sum, s) => sum + metric(s), 0) / VIEWS.length;

/** The rungs the metric puts at or better than the default plus the margin, and whether no water comes out worst. */
function ladderFailures(metric: Metric, margin: number): { notWorse: string[]; noWaterWorst: boolean } {
  const base = meanOver(DEFAULT_RUNG.name, metric);
  const notWorse = LADDER.filter((rung) => !(meanOver(rung.name, metric) >= base * (1 + margin))).map((rung) => rung.name);
  const noWater = meanOver('no water', metric);
  return { notWorse, noWaterWorst: LADDER.every((rung) => rung.name === 'no water' || meanOver(rung.name, metric) < noWater) };
}

// Measured at 48² (mean of the two views): the closest rung is 7% worse than the default
// (1/8-resolution targets, on whole-frame CIEDE2000); 5% leaves room for another GPU's rounding.
const MARGIN = 0.05;

it.each([
  ['whole-frame mean CIEDE2000', (s: ImageScore) => s.frame.deltaE],
  ['water mean CIEDE2000', (s: ImageScore) => s.water.deltaE],
  ['whole-frame MAE', (s: ImageScore) => s.frame.mae],
  ['water MAE', (s: ImageScore) => s.water.mae],
])('%s ranks: every degradation at least 5%% worse than the default, no water the worst', (_, metric) => {
  expect(ladderFailures(metric, MARGIN)).toEqual({ notWorse: [], noWaterWorst: true });
});

it('water-region SSIM cannot rank, and the ladder says so (the check can fail)', () => {
  const failures = ladderFailures((s) => 1 - s.waterSSIM, MARGIN);
  expect(failures.notWorse.length > 0 || !failures.noWaterWorst).toBe(true);
});

describe('the accurate end against the same references (issue 11)', () => {
  const water = (name: string, view: number) => accurate.get(name)![view]!.water;

  // measured at 48² (water ΔE00 / MAE): default 3.88 / 0.030 and 4.96 / 0.044 (default, grazing
  // view); traced + 6×6 samples 3.06 / 0.024 and 2.16 / 0.017; the same with a separate
  // refraction 3.33 / 0.026 and 2.54 / 0.021; without the march (the shader's fallback turned
  // off) 3.41 / 0.027 in the default view, which fails both tests there. The bench's 128²
  // figures are in docs/bench.
  it('the traced configurations had their depths in every view', () => {
    expect(tracedFrames.get('traced + 6×6 samples')).toEqual(VIEWS.map(() => true));
    expect(tracedFrames.get('traced + 6×6 samples, separate refraction')).toEqual(VIEWS.map(() => true));
  });

  it.each(VIEWS.map((view, i) => [view, i] as const))("traced lookups with 6×6 samples take 15%% or more off the default's water error (%s view)", (_, i) => {
    for (const metric of ['deltaE', 'mae'] as const) expect(water('traced + 6×6 samples', i)[metric]).toBeLessThan(0.85 * water('default', i)[metric]);
  });

  it.each(VIEWS.map((view, i) => [view, i] as const))("the march through the opaque pass's image is part of it: without that image (a separate refraction) the error is 5%% higher or more (%s view)", (_, i) => {
    for (const metric of ['deltaE', 'mae'] as const) expect(water('traced + 6×6 samples', i)[metric]).toBeLessThan(0.95 * water('traced + 6×6 samples, separate refraction', i)[metric]);
  });
});
