#!/usr/bin/env node
// npm run bench [-- --quick] [--out docs/bench] [--size 256] [--cache-dir node_modules/.cache/shoal-bench]
// Traces the converged float64 reference of the lake in each view (cached by scene), sweeps Shoal's configurations against three's Water2
// and Water side by side, and writes results.json, the speed-vs-accuracy chart (SVG, and PNG
// through Chromium where it is installed) and a markdown table — its own outputs only.
// npm run bench -- --promote [--from docs/bench/results.json]: turns a full run's results into
// @shoal/three's quality profiles (see promote.ts), and measures nothing.
// npm run bench -- --user-scene-only | --underwater-view-only | --caustics-close-only: that part
// alone (user-scene.md; underwater-view.md: the underwater view's cost and error under the
// absorbing water, issue 17; caustics-close.md: the caustics up close against the light's own
// focusing, issue 17).
import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { parseArgs } from 'node:util';
import { createHeadlessRenderer, launchChromium, savePNG, type RGBA8Image } from '@shoal/testkit';
import { createLakeScene, type WaterSystemOptions } from '@shoal/three';
import { markPareto, speedAccuracySVG, type ChartPoint } from './chart.js';
import { encodeSRGB, renderConverged, type ConvergedImage } from '@shoal/reference';
import { ImageScorer, type ImageScore } from './metrics/ImageScorer.js';
import { BANK_FROM_BELOW, BENCH_VIEWS, CAUSTICS_CLOSE, enterView, type BenchView } from './views.js';
import { measureUnderwaterView } from './underwaterView.js';
import { underwaterViewMarkdown, writeUnderwaterView } from './underwaterViewReport.js';
import { measureCloseCaustics } from './closeCaustics.js';
import { closeCausticsMarkdown, writeCloseCaustics } from './closeCausticsReport.js';
import { ABSORPTION_CONFIG, CAUSTICS_CONFIG, CLEAR_CAUSTICS_CONFIG, build, configurations } from './scenes.js';
import { createViewTarget } from './viewTarget.js';
import { referenceSceneFromLake } from './referenceScene.js';
import { deviceRecord, runSweep, type Measurement } from './sweep.js';
import { runBrowserSweep, runBrowserUserSweep, type BrowserSweep, type BrowserUserSweep } from './browserSweep.js';
import { promote } from './promote.js';
import { runUserSweep, type UserSweep } from './userSweep.js';
import { runWebGPUSweep, runWebGPUUserSweep, type WebGPUUserSweep } from './webgpuSweep.js';
import { userSceneMarkdown } from './userSceneReport.js';

const { values } = parseArgs({ options: { quick: { type: 'boolean', default: false }, out: { type: 'string', default: 'docs/bench' }, size: { type: 'string' }, promote: { type: 'boolean', default: false }, from: { type: 'string', default: 'docs/bench/results.json' }, 'cache-dir': { type: 'string', default: 'node_modules/.cache/shoal-bench' }, 'user-scene-only': { type: 'boolean', default: false }, 'underwater-view-only': { type: 'boolean', default: false }, 'caustics-close-only': { type: 'boolean', default: false } } });
if (values.promote) {
  const written = promote(values.from!, 'packages/three/src/qualityProfiles.generated.ts');
  console.log(`bench: promoted the profiles of ${values.from} to ${written}`);
  process.exit(0);
}
const quick = values.quick === true;
const size = Number(values.size ?? (quick ? 128 : 256));
if (!Number.isInteger(size) || size < 16 || size > 2048) {
  console.error(`bench: --size must be an integer in [16, 2048], got '${values.size}'`);
  process.exit(2);
}
const out = values.out!;
const time = 2;
const started = Date.now();
const log = (line: string): boolean => process.stderr.write(process.stderr.isTTY ? `\r${line}   ` : `${line}\n`);

/** The user-like scene's sweep (needs no reference), in headless-gl and Chromium: user-scene.json and user-scene.md in `out`. */
async function userScene(kit: ReturnType<typeof createHeadlessRenderer>): Promise<{ sweep: UserSweep; chromium: BrowserUserSweep | null; webgpu: WebGPUUserSweep | null; markdown: string }> {
  const sweep = runUserSweep({ kit, size, time, rounds: quick ? 6 : 48, warmup: quick ? 2 : 4, log });
  if (process.stderr.isTTY) process.stderr.write('\n');
  const device = deviceRecord(kit);
  let chromium: BrowserUserSweep | null = null;
  try {
    chromium = await runBrowserUserSweep({ size, rounds: quick ? 4 : 12, warmup: 2, time });
  } catch (error) {
    console.error(`bench: no Chromium run of the user scene (${(error as Error).message.split('\n')[0]})`);
  }
  let webgpu: WebGPUUserSweep | null = null;
  try {
    webgpu = await runWebGPUUserSweep({ size, rounds: quick ? 3 : 8, warmup: 2, time });
  } catch (error) {
    console.error(`bench: no WebGPU run of the user scene (${(error as Error).message.split('\n')[0]})`);
  }
  const markdown = userSceneMarkdown(sweep, device, chromium, webgpu);
  mkdirSync(out, { recursive: true });
  writeFileSync(join(out, 'user-scene.json'), `${JSON.stringify({ generated: new Date().toISOString(), quick, device, ...sweep, chromium, webgpu }, null, 2)}\n`);
  writeFileSync(join(out, 'user-scene.md'), markdown);
  for (const r of sweep.results) console.log(`  user scene: ${r.name.padEnd(34)} ${r.medianMs.toFixed(2).padStart(8)} ms  ${r.ratioToFloor.toFixed(2)}×`);
  for (const r of chromium?.results ?? []) console.log(`  user scene (Chromium): ${r.name.padEnd(34)} CPU ${r.ratioToFloor.toFixed(2)}×  GPU ${r.gpuRatioToFloor === null ? '—' : `${r.gpuRatioToFloor.toFixed(2)}×`}`);
  for (const g of Object.values(sweep.goals)) console.log(`  user scene goal: ${g.goal}: ${g.value.toFixed(2)} ${g.met ? 'met' : 'NOT met'}`);
  for (const r of webgpu?.results ?? []) console.log(`  user scene (WebGPU): ${r.name.padEnd(40)} CPU ${r.ratioToFloor.toFixed(2)}×`);
  for (const g of Object.values(webgpu?.goals ?? {})) console.log(`  user scene goal (WebGPU): ${g.goal}: ${g.value.toFixed(2)} ${g.met ? 'met' : 'NOT met'}`);
  return { sweep, chromium, webgpu, markdown };
}
if (values['user-scene-only']) {
  const kit = createHeadlessRenderer({ width: size, height: size });
  await userScene(kit);
  kit.dispose();
  process.exit(0);
}

// 1. The converged references, one per view, with a progress bar; cached by scene.
const views: BenchView[] = quick ? BENCH_VIEWS.slice(0, 1) : [...BENCH_VIEWS];
const cacheDir = values['cache-dir']!;
const references: Array<{ view: BenchView; image: ConvergedImage; scorer: ImageScorer }> = [];
/** The converged reference of a lake in a view (its bed lit by caustics of that strength, when given; its water not drawn, when hidden), with a progress bar and its residual reported; saved as reference-<name>.png. */
async function traceReference(name: string, view: BenchView, water: WaterSystemOptions, caustics?: number, hidden = false): Promise<{ image: ConvergedImage; scorer: ImageScorer }> {
  const lake = createLakeScene({ time, view: view.view, water: { ...water, ...(view.water ?? {}) } });
  // (its camera too, where the view has its own)
  enterView(lake, view);
  if (caustics !== undefined) lake.terrain.setCaustics(lake.water, caustics);
  if (hidden) lake.scene.remove(lake.water);
  const scene = referenceSceneFromLake(lake);
  lake.dispose();
  let shown = '';
  const image = await renderConverged(scene, size, size, {
    // --quick: a small budget, reported as not converged where it is not
    maxSamples: quick ? 4 : 64,
    gridCells: quick ? 512 : 1024,
    cacheDir,
    progress: ({ pass, samples, done, total }) => {
      const line = `reference ${name}: pass ${pass + 1} (${samples} samples a set) ${Math.floor((100 * done) / total)}%`;
      if (process.stderr.isTTY) process.stderr.write(`\r${line}   `);
      else if (line.replace(/\d+%$/, '') + Math.floor((10 * done) / total) !== shown) process.stderr.write(`${line}\n`);
      shown = line.replace(/\d+%$/, '') + Math.floor((10 * done) / total);
    },
  });
  if (process.stderr.isTTY) process.stderr.write('\n');
  const encoded: RGBA8Image = { width: size, height: size, data: encodeSRGB(image) };
  mkdirSync(out, { recursive: true });
  savePNG(join(out, `reference-${name}.png`), encoded);
  const r = image.residual;
  console.log(`bench: reference ${name} ${r.converged ? 'converged' : 'NOT converged'}: the two sample sets differ on the water by ${(255 * r.waterMean).toFixed(2)}/255 mean (bound ${(255 * r.meanBound).toFixed(1)}), ${(255 * r.waterP99).toFixed(2)}/255 at the 99th percentile (bound ${(255 * r.p99Bound).toFixed(1)}); whole frame ${(255 * r.frameMean).toFixed(2)}/255; ${r.samplesMin}–${r.samplesMax} samples a pixel; ${image.cached ? 'from the cache' : `${image.seconds.toFixed(0)} s`}`);
  return { image, scorer: new ImageScorer(encoded, image.waterMask) };
}
// --underwater-view-only: the underwater view's reference and rows alone (the full run has them too)
const UNDERWATER_REFERENCE = 'absorption-bank-from-below';
const UNDERWATER_ROUNDS = quick ? { rounds: 5, warmup: 2 } : { rounds: 45, warmup: 5 };
async function underwaterViewOnly(): Promise<void> {
  const absorbingConfig = configurations(false).find((c) => c.name === ABSORPTION_CONFIG)!;
  const reference = await traceReference(UNDERWATER_REFERENCE, BANK_FROM_BELOW, absorbingConfig.water ?? {});
  const kit = createHeadlessRenderer({ width: size, height: size });
  const rows = measureUnderwaterView({ kit, absorbing: absorbingConfig, scorer: reference.scorer, time, ...UNDERWATER_ROUNDS });
  const device = deviceRecord(kit);
  kit.dispose();
  writeUnderwaterView(out, { generated: new Date().toISOString(), quick, size, ...UNDERWATER_ROUNDS, device, view: BANK_FROM_BELOW, referenceName: UNDERWATER_REFERENCE, reference: reference.image.residual, rows });
  for (const r of rows) console.log(`  underwater view: ${r.name.padEnd(32)} ΔE00 ${r.score.frame.deltaE.toFixed(2)}  ${r.ratioToFloor.toFixed(2)}×`);
}
// --caustics-close-only: the close caustics' reference and rows alone (the full run has them too)
const CLOSE_CAUSTICS_REFERENCE = 'caustics-close';
const CLOSE_BED_REFERENCE = 'caustics-close-bed';
const CLOSE_BED_EVEN_REFERENCE = 'caustics-close-bed-even';
const CLOSE_CAUSTICS_ROUNDS = UNDERWATER_ROUNDS;
const clearLakeConfigs = () => ({ evenlyLit: configurations(false).find((c) => c.name === ABSORPTION_CONFIG)!, withCaustics: configurations(false).find((c) => c.name === CLEAR_CAUSTICS_CONFIG)! });
type TracedReference = Awaited<ReturnType<typeof traceReference>>;
/** The close caustics' three references: seen through the clear lake; its bed alone with the water hidden; and that bed lit evenly. */
async function closeCausticReferences(): Promise<{ through: TracedReference; bed: TracedReference; bedEven: TracedReference }> {
  const { evenlyLit, withCaustics } = clearLakeConfigs();
  const through = await traceReference(CLOSE_CAUSTICS_REFERENCE, CAUSTICS_CLOSE, withCaustics.water ?? {}, withCaustics.caustics);
  const bed = await traceReference(CLOSE_BED_REFERENCE, CAUSTICS_CLOSE, withCaustics.water ?? {}, withCaustics.caustics, true);
  const bedEven = await traceReference(CLOSE_BED_EVEN_REFERENCE, CAUSTICS_CLOSE, evenlyLit.water ?? {}, undefined, true);
  return { through, bed, bedEven };
}
/** What the close caustics' record says of its references. */
const closeReferencesRecord = (r: { through: TracedReference; bed: TracedReference; bedEven: TracedReference }) => ({ referenceName: CLOSE_CAUSTICS_REFERENCE, reference: r.through.image.residual, bedReferenceName: CLOSE_BED_REFERENCE, bedReference: r.bed.image.residual, bedEvenReferenceName: CLOSE_BED_EVEN_REFERENCE, bedEvenReference: r.bedEven.image.residual });
async function closeCausticsOnly(): Promise<void> {
  const { evenlyLit, withCaustics } = clearLakeConfigs();
  const references = await closeCausticReferences();
  const kit = createHeadlessRenderer({ width: size, height: size });
  const rows = measureCloseCaustics({ kit, evenlyLit, withCaustics, scorer: references.through.scorer, bedScorer: references.bed.scorer, bedEvenScorer: references.bedEven.scorer, time, ...CLOSE_CAUSTICS_ROUNDS });
  const device = deviceRecord(kit);
  kit.dispose();
  writeCloseCaustics(out, { generated: new Date().toISOString(), quick, size, ...CLOSE_CAUSTICS_ROUNDS, device, view: CAUSTICS_CLOSE, ...closeReferencesRecord(references), rows });
  for (const r of rows) console.log(`  caustics close: ${r.name.padEnd(32)} ΔE00 ${r.score.frame.deltaE.toFixed(2)}  ${r.ratioToFloor.toFixed(2)}×`);
}
if (values['caustics-close-only']) {
  await closeCausticsOnly();
  process.exit(0);
}
if (values['underwater-view-only']) {
  await underwaterViewOnly();
  process.exit(0);
}
for (const view of views) references.push({ view, ...(await traceReference(view.name, view, {})) });
// 1b. The absorbing water's own reference (issue 17), in the default view: the float64 model
// absorbs over each ray's own path in water, so the metric judges the GPU's path lengths.
const absorbing = configurations(false).find((c) => c.name === ABSORPTION_CONFIG)!;
const absorbedReference = quick ? null : await traceReference('absorption', BENCH_VIEWS[0]!, absorbing.water ?? {});
// and under the water looking down the bank, where the eye sees the bed directly through it
const absorbedBelowReference = quick ? null : await traceReference(UNDERWATER_REFERENCE, BANK_FROM_BELOW, absorbing.water ?? {});
// 1c. The bed lit by caustics, traced forward through the ripples (issue 17), in the default view:
// the metric judges the terrain's caustics against the light's own focusing.
const causticConfig = configurations(false).find((c) => c.name === CAUSTICS_CONFIG)!;
const causticReference = quick ? null : await traceReference('caustics', BENCH_VIEWS[0]!, causticConfig.water ?? {}, causticConfig.caustics);
// and under the clear lake's absorbing water, where the bed shows
const clearCausticConfig = configurations(false).find((c) => c.name === CLEAR_CAUSTICS_CONFIG)!;
const clearCausticReference = quick ? null : await traceReference('caustics-clear-lake', BENCH_VIEWS[0]!, clearCausticConfig.water ?? {}, clearCausticConfig.caustics);
// and up close over the shallows, where a pixel is far finer than the pattern: seen through the water, and the bed alone
const closeCausticRefs = quick ? null : await closeCausticReferences();

// 2. The sweep, scored in every view.
const kit = createHeadlessRenderer({ width: size, height: size });
const results: Measurement[] = runSweep({ kit, views: references.map(({ view, scorer }) => ({ view, scorer })), time, rounds: quick ? 5 : 45, warmup: quick ? 2 : 5, quick, log: (line) => process.stderr.write(process.stderr.isTTY ? `\r${line}   ` : `${line}\n`) });
if (process.stderr.isTTY) process.stderr.write('\n');
const device = deviceRecord(kit);
/** Configurations in the default view, against a reference of their own (absorbing water, a bed with caustics). */
function scoreAgainst(reference: { scorer: ImageScorer } | null, names: string[]): Record<string, ImageScore> | null {
  if (!reference) return null;
  const target = createViewTarget(kit);
  const scores = Object.fromEntries(names.map((name) => {
    const built = build(configurations(false).find((c) => c.name === name)!, 1, time);
    const undo = enterView(built.lake, BENCH_VIEWS[0]!);
    kit.renderer.setRenderTarget(target);
    kit.renderer.render(built.lake.scene, built.lake.camera);
    const score = reference.scorer.score(kit.readPixels(target));
    undo();
    built.lake.dispose();
    return [name, score];
  }));
  kit.renderer.setRenderTarget(null);
  target.dispose();
  return scores;
}
const againstAbsorbed = scoreAgainst(absorbedReference, ['Shoal default', ABSORPTION_CONFIG]);
const againstCaustics = scoreAgainst(causticReference, ['Shoal default', CAUSTICS_CONFIG]);
const againstClearCaustics = scoreAgainst(clearCausticReference, [ABSORPTION_CONFIG, CLEAR_CAUSTICS_CONFIG]);
const underwaterView = absorbedBelowReference ? measureUnderwaterView({ kit, absorbing, scorer: absorbedBelowReference.scorer, time, ...UNDERWATER_ROUNDS }) : null;
const closeCaustics = closeCausticRefs ? measureCloseCaustics({ kit, ...clearLakeConfigs(), scorer: closeCausticRefs.through.scorer, bedScorer: closeCausticRefs.bed.scorer, bedEvenScorer: closeCausticRefs.bedEven.scorer, time, ...CLOSE_CAUSTICS_ROUNDS }) : null;
const user = await userScene(kit);
kit.dispose();

// 2b. The same in Chromium, with GPU timer queries where they exist (skipped, and said, without Chromium).
let browserSweep: BrowserSweep | null = null;
try {
  browserSweep = await runBrowserSweep({ size, quick, rounds: quick ? 3 : 8, warmup: 2, time, scorer: references[0]!.scorer });
} catch (error) {
  console.error(`bench: no Chromium sweep (${(error as Error).message.split('\n')[0]})`);
}

// 2c. The WebGPU path in Chromium, beside three's TSL waters (skipped, and said, without WebGPU there).
let webgpuSweep: BrowserSweep | null = null;
try {
  webgpuSweep = await runWebGPUSweep({ size, rounds: quick ? 3 : 8, warmup: 2, time, scorer: references[0]!.scorer });
} catch (error) {
  console.error(`bench: no WebGPU sweep (${(error as Error).message.split('\n')[0]})`);
}

// 3. Outputs.
// the absorbing water and the caustics are judged against references of their own (absorptionSection,
// causticsSection), not charted against the others'
const points = markPareto(results.filter((r) => ![ABSORPTION_CONFIG, CAUSTICS_CONFIG, CLEAR_CAUSTICS_CONFIG].includes(r.name)).map((r): ChartPoint => ({ name: r.name, ratio: r.ratioToFloor, error: r.score.frame.deltaE, kind: r.kind, pareto: false })));
const find = (name: string): Measurement | undefined => results.find((r) => r.name === name);
const shoal = find('Shoal default')!;
const water2 = find('three Water2')!;
const waterIn = (view: string) => shoal.views[view]?.water;
const accuracyIn = (view: string) => {
  const w = waterIn(view);
  return { mae: w?.mae ?? NaN, deltaE: w?.deltaE ?? NaN, met: w !== undefined && w.mae <= 0.02 && w.deltaE <= 2.5 };
};
const goals = {
  // the accuracy goals of the views this run scored (--quick scores the default view only)
  ...(waterIn('default') ? { waterAccuracyDefaultView: accuracyIn('default') } : {}),
  ...(waterIn('grazing') ? { waterAccuracyGrazingView: accuracyIn('grazing') } : {}),
  // from below, the same bound: see UNDERWATER_BOUND
  ...(waterIn('underwater') ? { waterAccuracyUnderwaterView: accuracyIn('underwater') } : {}),
  defaultCostAtMost1_35xFloor: { value: shoal.ratioToFloor, met: shoal.ratioToFloor <= 1.35 },
  atLeast2_5xFasterThanWater2: { value: water2.medianMs / shoal.medianMs, met: water2.medianMs / shoal.medianMs >= 2.5 },
  errorAtMostWater2s: { value: shoal.score.frame.deltaE - water2.score.frame.deltaE, met: shoal.score.frame.deltaE <= water2.score.frame.deltaE },
  ...chromiumLakeGoals(browserSweep),
};

type ChromiumGoal = { value: number; time: string; met: boolean } | undefined;
function chromiumGoalLines(cost: ChromiumGoal, faster: ChromiumGoal): string[] {
  if (!cost || !faster) return [];
  return [
    `- In Chromium, Shoal's default costs ${cost.value.toFixed(2)}× the floor's ${cost.time} time (goal ≤ 1.35×): ${cost.met ? 'met' : 'not met'}.`,
    `- In Chromium, Water2 takes ${faster.value.toFixed(2)}× Shoal's default ${faster.time} time (goal ≥ 2.5×): ${faster.met ? 'met' : 'not met'}.`,
  ];
}

/** The lake's speed goals in Chromium, on GPU time where there are timer queries (CPU time where not). */
function chromiumLakeGoals(sweep: BrowserSweep | null) {
  const shoalThere = sweep?.results.find((r) => r.name === 'Shoal default');
  const water2There = sweep?.results.find((r) => r.name === 'three Water2');
  if (!shoalThere || !water2There) return {};
  const gpu = shoalThere.gpuMedianMs !== null && water2There.gpuMedianMs !== null && shoalThere.gpuRatioToFloor !== null;
  const ratio = gpu ? shoalThere.gpuRatioToFloor! : shoalThere.ratioToFloor;
  const faster = gpu ? water2There.gpuMedianMs! / shoalThere.gpuMedianMs! : water2There.cpuMedianMs / shoalThere.cpuMedianMs;
  return {
    chromiumDefaultCostAtMost1_35xFloor: { value: ratio, time: gpu ? 'GPU' : 'CPU', met: ratio <= 1.35 },
    chromiumAtLeast2_5xFasterThanWater2: { value: faster, time: gpu ? 'GPU' : 'CPU', met: faster >= 2.5 },
  };
}
/** Why the underwater view is held to the bound of the views from above (the README's goals say it). */
const UNDERWATER_BOUND =
  "The underwater view is held to the same bound as the views from above, since the water draws every part of the model it shows: every ray meets the surface first (the water is the whole frame), and what it shows there is Snell's window (the refraction looked up along the bent ray, exact for the sky, off by parallax for near objects) and, past the critical angle of 48.6°, the lake bed's total reflection. The reference's residual there (0.17/255) is the smallest of the five views, so a looser bound would excuse error, not the reference's noise.";
const referenceSummary = Object.fromEntries(references.map(({ view, image }) => [view.name, { residual: image.residual, seconds: image.seconds, cached: image.cached }]));
const summary = { generated: new Date().toISOString(), quick, size, time, metric: 'whole-frame mean CIEDE2000, mean over the views', views: views.map((v) => v.name), references: referenceSummary, device, goals, results, pareto: points.filter((p) => p.pareto).map((p) => p.name), chromium: browserSweep, webgpu: webgpuSweep, userScene: { ...user.sweep, chromium: user.chromium, webgpu: user.webgpu }, absorption: absorbedReference && againstAbsorbed ? { reference: absorbedReference.image.residual, againstAbsorbingReference: againstAbsorbed } : null, underwaterView: absorbedBelowReference && underwaterView ? { view: BANK_FROM_BELOW, reference: absorbedBelowReference.image.residual, rows: underwaterView } : null, closeCaustics: closeCausticRefs && closeCaustics ? { view: CAUSTICS_CLOSE, ...closeReferencesRecord(closeCausticRefs), rows: closeCaustics } : null, caustics: causticReference && againstCaustics ? { reference: causticReference.image.residual, againstCausticReference: againstCaustics, clearLake: clearCausticReference && againstClearCaustics ? { reference: clearCausticReference.image.residual, againstCausticReference: againstClearCaustics } : null } : null };
writeFileSync(join(out, 'results.json'), `${JSON.stringify(summary, null, 2)}\n`);
const closeCausticsRecord = closeCaustics && closeCausticRefs ? { generated: summary.generated, quick, size, ...CLOSE_CAUSTICS_ROUNDS, device, view: CAUSTICS_CLOSE, ...closeReferencesRecord(closeCausticRefs), rows: closeCaustics } : null;
if (closeCausticsRecord) writeCloseCaustics(out, closeCausticsRecord);
if (underwaterView && absorbedBelowReference) writeUnderwaterView(out, { generated: summary.generated, quick, size, ...UNDERWATER_ROUNDS, device, view: BANK_FROM_BELOW, referenceName: UNDERWATER_REFERENCE, reference: absorbedBelowReference.image.residual, rows: underwaterView });
const svg = speedAccuracySVG(points, `Shoal: speed against accuracy (${size}², ${String(device.glRenderer)} / ${String(device.cpu)})`);
writeFileSync(join(out, 'speed-vs-accuracy.svg'), svg);
// the WebGPU page's chart: CPU time per frame (each waited for: the whole frame; the timestamp
// queries give the frame's last render pass only), against the same metric
const webgpuPoints = webgpuSweep ? markPareto(webgpuSweep.results.map((r): ChartPoint => ({ name: r.name, ratio: r.ratioToFloor, error: r.score.frame.deltaE, kind: r.name.startsWith('floor') ? 'floor' : r.name.startsWith('Shoal') ? 'shoal' : 'peer', pareto: false }))) : [];
if (webgpuSweep) writeFileSync(join(out, 'speed-vs-accuracy-webgpu.svg'), speedAccuracySVG(webgpuPoints, `WebGPURenderer: speed against accuracy (${size}², ${webgpuSweep.renderer}; default view)`));
/** Where the screen-space reflection is accurate enough: its error beside the planar pass's, per view. */
function screenSpaceSection(): string[] {
  const screen = find('screen-space reflection');
  if (!screen) return [];
  const chromiumOf = (name: string) => browserSweep?.results.find((r) => r.name === name);
  const [cs, cd] = [chromiumOf('screen-space reflection'), chromiumOf('Shoal default')];
  return [
    '## The reflection without a second drawing of the scene',
    '',
    `\`reflectionMethod: 'screenSpace'\` marches the plane's mirror ray against the opaque pass's depth instead of drawing the scene again from the mirrored camera; where the reflected point is off screen or hidden from the camera it reflects the sky. Frames it cannot serve use the planar pass (the underwater view is one: the camera is below the surface). Here: ${screen.ratioToFloor.toFixed(2)}× the floor against the planar pass's ${shoal.ratioToFloor.toFixed(2)}× in headless-gl${cs && cd && cs.gpuRatioToFloor !== null && cd.gpuRatioToFloor !== null ? `, ${cs.gpuRatioToFloor.toFixed(2)}× against ${cd.gpuRatioToFloor.toFixed(2)}× of GPU time in Chromium` : ''}. ${screen.ratioToFloor > shoal.ratioToFloor ? 'In headless-gl the march costs more than the pass it replaces: the lake\'s mirror is cheap to draw (its terrain heights are baked, the mirror culls most of it and draws a quarter of its grid); where drawing the scene again is dear (a user\'s scene below, in SwiftShader) it is the cheaper.' : 'It is the cheaper here: drawing the scene again costs more than the march.'}`,
    '',
    '| view | reflection from | ΔE00 water, screen space | ΔE00 water, planar | ΔE00 frame, screen space | ΔE00 frame, planar |',
    '|---|---|---|---|---|---|',
    ...Object.entries(screen.views).map(([view, v]) => `| ${view} | ${screen.viewSources[view] ?? '—'} | ${v.water.deltaE.toFixed(2)} | ${shoal.views[view]!.water.deltaE.toFixed(2)} | ${v.frame.deltaE.toFixed(2)} | ${shoal.views[view]!.frame.deltaE.toFixed(2)} |`),
    '',
    'Accurate enough where the error is no worse than the planar pass\'s by more than about one just-noticeable difference (1 ΔE00); the planar pass remains the reference method where objects the camera cannot see would show in the water.',
    '',
  ];
}

/** A look the reference does not model: what it costs against the default, and how far it moves the picture from the reference (its frame and water ΔE00). */
function lookAgainstDefault(look: Measurement): string {
  return `${look.ratioToFloor.toFixed(2)}× the floor against the default's ${shoal.ratioToFloor.toFixed(2)}× (measured in one run: differences of a few hundredths are its noise), whole-frame ΔE00 ${look.score.frame.deltaE.toFixed(2)} against ${shoal.score.frame.deltaE.toFixed(2)} (water ${look.score.water.deltaE.toFixed(2)} against ${shoal.score.water.deltaE.toFixed(2)})`;
}

/** The soft shoreline's cost and how far it moves the picture from the reference's hard line. */
function shorelineSection(): string[] {
  const soft = find('soft shoreline 0.25');
  const foam = find('shore foam 0.6');
  if (!soft) return [];
  return [
    '## The soft shoreline',
    '',
    `\`shorelineWidth: 0.25\` fades the water into the bed it covers where that bed lies less than 0.25 below the surface (issue 17). The reference's model meets the land in a hard line, so what the bench shows is how far the fade moves the picture from it, and what the depth it reads costs: ${lookAgainstDefault(soft)}. It is a look, not accuracy: off by default.`,
    ...(foam ? ['', `With \`shoreFoam: 0.6\` (the demo's clear lake's foam along that band, from the ripples' own noise: water/shore-foam.glsl): ${lookAgainstDefault(foam)}. The reference has no foam: a look too, off by default.`] : []),
    '',
  ];
}

/** Absorption's cost, and its error against the reference that absorbs over the same water, beside the constant opacity's. */
function absorptionSection(): string[] {
  const absorbed = find(ABSORPTION_CONFIG);
  if (!absorbed || !againstAbsorbed) return [];
  const [opaque, law] = [againstAbsorbed['Shoal default']!, againstAbsorbed[ABSORPTION_CONFIG]!];
  return [
    '## Absorption',
    '',
    `\`absorption: [0.45, 0.12, 0.07], waterOpacity: 0\` (the absorption of the demo's clear lake, with the default water colour) dims what the water shows by Beer–Lambert's law over the light's path in it, the rest becoming the water's colour (issue 17). The float64 reference absorbs over each traced ray's own path in water; in this view, from above, that is the refracted ray's path to the bed, so here the metric judges the GPU's path length (the opaque pass's depth behind the surface): against a reference of the default view traced with that absorption, the absorbing water's ΔE00 is ${law.water.deltaE.toFixed(2)} on the water (MAE ${law.water.mae.toFixed(4)}; whole frame ${law.frame.deltaE.toFixed(2)}), and the default's constant opacity of 0.35 ${opaque.water.deltaE.toFixed(2)} (MAE ${opaque.water.mae.toFixed(4)}; whole frame ${opaque.frame.deltaE.toFixed(2)}). Its cost: ${absorbed.ratioToFloor.toFixed(2)}× the floor against the default's ${shoal.ratioToFloor.toFixed(2)}× (one run). It is left out of the chart and the tables' Pareto front, whose references do not absorb. The reference: ![absorption](reference-absorption.png)`,
    '',
  ];
}

/** The underwater view's cost and its error against the absorbing reference under the water, beside the same water with the view hidden. */
function underwaterViewSection(): string[] {
  if (!underwaterView || !absorbedBelowReference) return [];
  return underwaterViewMarkdown({ generated: '', quick, size, ...UNDERWATER_ROUNDS, device, view: BANK_FROM_BELOW, referenceName: UNDERWATER_REFERENCE, reference: absorbedBelowReference.image.residual, rows: underwaterView });
}

/** The caustics' cost, and their error against the references whose bed the ripples light, beside the evenly lit bed's: under the default water and the clear lake's. */
function causticsSection(): string[] {
  const lit = find(CAUSTICS_CONFIG);
  if (!lit) return [];
  const clear = find(CLEAR_CAUSTICS_CONFIG);
  const clearEven = find(ABSORPTION_CONFIG);
  const figures = (s: ImageScore): string => `${s.water.deltaE.toFixed(2)} on the water (MAE ${s.water.mae.toFixed(4)}; whole frame ${s.frame.deltaE.toFixed(2)})`;
  const judged = againstCaustics
    ? `Against a reference of the default view whose bed the sun lights through the ripples (the sun's rays traced forward in float64, refracted at the unfiltered normals with Fresnel's transmittance and each facet's catch of the sun, landing on the terrain itself: @shoal/reference's CausticMap), the caustics' ΔE00 is ${figures(againstCaustics[CAUSTICS_CONFIG]!)}, and the evenly lit bed's ${figures(againstCaustics['Shoal default']!)}: the default water's opacity hides most of the pattern. `
    : '';
  const judgedClear = againstClearCaustics
    ? `Under the clear lake's absorbing water (\`${ABSORPTION_CONFIG}\`'s), where the bed shows, against a reference traced with it: the caustics ${figures(againstClearCaustics[CLEAR_CAUSTICS_CONFIG]!)}, the evenly lit bed ${figures(againstClearCaustics[ABSORPTION_CONFIG]!)}. `
    : '';
  const costs = `Their cost: ${lit.ratioToFloor.toFixed(2)}× the floor against the default's ${shoal.ratioToFloor.toFixed(2)}×${clear && clearEven ? `, and ${clear.ratioToFloor.toFixed(2)}× against ${clearEven.ratioToFloor.toFixed(2)}× under the clear lake` : ''} (one run).`;
  // what they give: how much nearer the truth the water comes, where the bed shows best
  const gain = againstClearCaustics ? againstClearCaustics[ABSORPTION_CONFIG]!.water.deltaE - againstClearCaustics[CLEAR_CAUSTICS_CONFIG]!.water.deltaE : againstCaustics ? againstCaustics['Shoal default']!.water.deltaE - againstCaustics[CAUSTICS_CONFIG]!.water.deltaE : null;
  const cost = (clear ?? lit).ratioToFloor;
  const verdict = gain === null ? ''
    : gain <= -0.1 ? ` They take the water ${(-gain).toFixed(2)} ΔE00 further from the truth, for that cost: off by default.`
    : gain < 0.1 ? ` They move the water's error by ${Math.abs(gain) < 0.005 ? '0.00' : Math.abs(gain).toFixed(2)} ΔE00, under a tenth of a just-noticeable difference, for that cost: off by default. (From this view, at this size, a pixel of the bed spans most of the pattern: the terrain filters the ripples to its pixel and the reference integrates over it, so both come near even light; up close, where a pixel is far finer than the pattern, the bench judges it in caustics-close.md.) The reference's map, under the lake's ripples over a flat bed 3.4 to 4.6 units deep (its deepest), is within 1.7% on average of one at half its cell over pixel-sized squares, 18% at worst where bright lines cross a square (tests/bench/caustic-map.test.ts).`
    : ` They bring the water ${gain.toFixed(2)} ΔE00 nearer the truth, at ${cost.toFixed(2)}× the floor${cost > 1.35 ? ", beyond the default's budget of 1.35×: off by default, a look to choose" : ': within the default\'s budget of 1.35×'}.`;
  return [
    '## Caustics',
    '',
    `\`terrain.setCaustics(water)\` lights the lake bed with the sun as the ripples focus it (issue 17; caustics/caustics.glsl, tested against the sun's rays traced forward in float64). ${judged}${judgedClear}${costs}${verdict} They are left out of the chart and the tables' Pareto front, whose references light the bed evenly.${causticReference ? ' The references: ![caustics](reference-caustics.png)' : ''}${clearCausticReference ? ' ![caustics under the clear lake](reference-caustics-clear-lake.png)' : ''}`,
    '',
  ];
}

/** The accurate end: the traced lookups and the sampled pixel, per view, against the water's accuracy goal. */
function accurateEndSection(): string[] {
  const names = ['Shoal default', 'traced lookups', '4×4 samples', 'traced + 4×4 samples', 'traced + 6×6 samples'];
  const rows = names.map(find).filter((r): r is Measurement => r !== undefined);
  if (rows.length < 2) return [];
  const viewNames = Object.keys(shoal.views);
  return [
    '## The accurate end: traced lookups and sampled pixels',
    '',
    "`lookups: 'traced'` follows each facet's own reflected ray (the onward one, where it crosses the mean plane) and refracted ray (Snell) to the depth the reflection and the refraction hold, instead of the paper's noise offsets (eqs 7–8); with refraction 'reuse' a reflected ray that meets only sky in the mirror is also marched through the opaque pass's image. That march matters: a tilted facet's low ray meets the bank's face, which the mirrored eye below the water sees from behind (so the planar mirror holds sky there), while the camera sees it (measured in float64: the GPU's far water matched the model with the sky along those rays, 10–15 levels too bright, until the march). `samples: k` shades the pixel at k × k points of its footprint, each filtered to its share, so glints finer than the pixel are integrated rather than only widened. Neither alone closes much of the gap; together they do, at a cost that grows as k². WebGLRenderer only so far; they are not made quality profiles until WebGPURenderer has them.",
    '',
    `| configuration | × floor | ${viewNames.map((v) => `ΔE00 / MAE water, ${v}`).join(' | ')} |`,
    `|---|---|${viewNames.map(() => '---').join('|')}|`,
    ...rows.map((r) => `| ${r.name} | ${r.ratioToFloor.toFixed(2)}× | ${viewNames.map((v) => `${r.views[v]!.water.deltaE.toFixed(2)} / ${r.views[v]!.water.mae.toFixed(4)}`).join(' | ')} |`),
    '',
    ...(['default', 'grazing', 'underwater'] as const).filter((view) => viewNames.includes(view)).map((view) => {
      const meets = rows.filter((r) => r.views[view]!.water.mae <= 0.02 && r.views[view]!.water.deltaE <= 2.5).map((r) => r.name);
      return `- ${view} view, water MAE ≤ 0.02 and ΔE00 ≤ 2.5: ${meets.length ? `met by ${meets.join(', ')}` : 'met by none of them'}.`;
    }),
    '',
  ];
}

const row = (r: Measurement): string => `| ${r.name} | ${r.medianMs.toFixed(2)} | ${r.ratioToFloor.toFixed(2)}× | ${r.drawCalls} | ${r.score.frame.deltaE.toFixed(2)} | ${r.score.frame.deltaE95.toFixed(2)} | ${r.score.water.deltaE.toFixed(2)} | ${r.score.water.mae.toFixed(4)} | ${r.score.waterSSIM.toFixed(3)} | ${r.reflectionSource ?? '—'} | ${points.find((p) => p.name === r.name)?.pareto ? '✓' : ''} |`;
const pct = (v: number): string => `${(255 * v).toFixed(2)}/255`;
const front = points.filter((p) => p.pareto).sort((p, q) => p.ratio - q.ratio);
const table = [
  '# Speed against accuracy',
  '',
  `Generated by \`npm run bench${quick ? ' -- --quick' : ''}\` at ${size}×${size} on ${String(device.backend)}, ${String(device.glRenderer)}, ${String(device.cpu)} (${String(device.cores)} cores). Frame times are medians of interleaved rounds in one process, in the default view; ratios are to the same scene without water, measured alongside.`,
  '',
  '## The metric',
  '',
  `Accuracy is the **whole-frame mean CIEDE2000** (Sharma et al. 2005, through culori; about 1–2.5 is one just-noticeable difference) against the converged reference, averaged over the views ${views.map((v) => v.name).join(', ')} (rough: the default view with bumps four times as tall): a configuration is judged on every view, not the one it was tuned on, and over the whole frame, so terrain detail and the water's edges count. The water region's mean CIEDE2000 and MAE are reported beside it, and SSIM of the water region only as a secondary figure: it cannot tell water from no water (the sanity ladder in tests/bench/ladder.test.ts shows it failing), so it ranks nothing. The ladder — no water, no reflection, no refraction, a wrong index of refraction, 1/8-resolution targets — must score worse than the default by 5% on every ranking metric, no water worst, or the test fails.`,
  '',
  '## The reference and its convergence',
  '',
  'Each reference pixel is the float64 model integrated over its footprint: two independent stratified sample sets per pixel, resampled four times as densely where they disagree; the image is their mean, and the tool reports how far the sets still differ (the bound: 0.5/255 mean and 1/255 at the 99th percentile on the water).',
  '',
  '| view | converged | water mean | water p99 | whole frame | samples a pixel | time |',
  '|---|---|---|---|---|---|---|',
  ...references.map(({ view, image }) => `| ${view.name} | ${image.residual.converged ? 'yes' : '**no**'} | ${pct(image.residual.waterMean)} | ${pct(image.residual.waterP99)} | ${pct(image.residual.frameMean)} | ${image.residual.samplesMin}–${image.residual.samplesMax} | ${image.cached ? 'cached' : `${image.seconds.toFixed(0)} s`} |`),
  '',
  `Where a view is not converged, its glints (a Phong lobe of exponent 200 on noise normals) are what is left: the residual bounds how much of a configuration's error the reference itself may carry. Views: ${references.map(({ view }) => `![${view.name}](reference-${view.name}.png)`).join(' ')}`,
  '',
  '![speed against accuracy](speed-vs-accuracy.svg)',
  '',
  '| configuration | median ms | × floor | draw calls | ΔE00 frame | ΔE00 frame p95 | ΔE00 water | MAE water | SSIM water (secondary) | reflection from | Pareto |',
  '|---|---|---|---|---|---|---|---|---|---|---|',
  ...results.map(row),
  '',
  `On the Pareto front (no configuration both faster and more accurate): ${front.map((p) => `${p.name} (${p.ratio.toFixed(2)}×, ΔE00 ${p.error.toFixed(2)})`).join(', ')}. \`npm run bench -- --promote\` turns the Shoal water configurations among them into \`quality: 'auto'\` profiles.`,
  '',
  ...screenSpaceSection(),
  ...(browserSweep
    ? [
        `## In Chromium: ${browserSweep.renderer}`,
        '',
        `The same scenes in ${browserSweep.userAgent.match(/Chrome\/[\d.]+/)?.[0] ?? 'Chromium'}; CPU time per frame (the page waits for each frame)${browserSweep.timerQueries ? ' and GPU time from EXT_disjoint_timer_query_webgl2' : ' (no timer queries here)'}, errors against the default view's reference. Ratios are never mixed with the headless-gl ones above.`,
        '',
        '| configuration | CPU ms | × floor | GPU ms | GPU × floor | ΔE00 frame | ΔE00 water | reflection from |',
        '|---|---|---|---|---|---|---|---|',
        ...browserSweep.results.map((r) => `| ${r.name} | ${r.cpuMedianMs.toFixed(2)} | ${r.ratioToFloor.toFixed(2)}× | ${r.gpuMedianMs === null ? '—' : r.gpuMedianMs.toFixed(2)} | ${r.gpuRatioToFloor === null ? '—' : `${r.gpuRatioToFloor.toFixed(2)}×`} | ${r.score.frame.deltaE.toFixed(2)} | ${r.score.water.deltaE.toFixed(2)} | ${r.reflectionSource ?? '—'} |`),
        '',
      ]
    : []),
  ...(webgpuSweep
    ? [
        `## On WebGPURenderer: ${webgpuSweep.renderer}`,
        '',
        `@shoal/three/webgpu's water (the TSL generated from the same GLSL chunks; Shoal's own mirrored camera for the reflection — and, measured beside it, three's reflector() node — the opaque pass's image for the refraction) on the same lake and camera, beside three's own TSL waters WaterMesh and Water2Mesh, in ${webgpuSweep.userAgent.match(/Chrome\/[\d.]+/)?.[0] ?? 'Chromium'} with --enable-unsafe-webgpu; CPU time per frame (each frame waited for: the whole frame, charted)${webgpuSweep.timerQueries ? " and GPU time from timestamp queries, of the frame's last render pass only (three r187 reports that one): a copy of the opaque pass (Shoal's 'reuse' refraction, Water2Mesh's refraction) ends a pass, so their figure is what is drawn after the copy, not the frame" : ' (no timestamp queries here)'}, errors against the default view's reference. Ratios are to this page's own floor and never mixed with the tables above.`,
        '',
        '![speed against accuracy on WebGPU](speed-vs-accuracy-webgpu.svg)',
        '',
        '| configuration | CPU ms | × floor | GPU ms, last pass | × floor | ΔE00 frame | ΔE00 water | MAE water |',
        '|---|---|---|---|---|---|---|---|',
        ...webgpuSweep.results.map((r) => `| ${r.name} | ${r.cpuMedianMs.toFixed(2)} | ${r.ratioToFloor.toFixed(2)}× | ${r.gpuMedianMs === null ? '—' : r.gpuMedianMs.toFixed(2)} | ${r.gpuRatioToFloor === null ? '—' : `${r.gpuRatioToFloor.toFixed(2)}×`} | ${r.score.frame.deltaE.toFixed(2)} | ${r.score.water.deltaE.toFixed(2)} | ${r.score.water.mae.toFixed(4)} |`),
        '',
      ]
    : []),
  '## The water, filtered to its pixel',
  '',
  "Ripples finer than a pixel cannot be drawn one by one; what a pixel should show is their average. Shoal's water (shaders/noise/fbm-filtered.glsl, water/ripple-normal.glsl, water/shade.glsl) weighs each octave of the ripple noise by how well the pixel resolves it, skips the ones it cannot resolve at all, and moves the slope variance they carried into the glint's lobe (Toksvig 2005; LEAN mapping, Olano & Baker 2010), so the sun's glitter keeps its energy instead of vanishing with the bumps; a facet tilted so far that its reflected ray crosses the mean plane is closed by a second reflection there, as the reference does. The reference keeps the unfiltered model and integrates it over each pixel: it is what the filter has to converge to.",
  '',
  'Per view, on the water (the default configuration):',
  '',
  '| view | ΔE00 water | ΔE00 water p95 | MAE water | ΔE00 frame |',
  '|---|---|---|---|---|',
  ...Object.entries(shoal.views).map(([view, v]) => `| ${view} | ${v.water.deltaE.toFixed(2)} | ${v.water.deltaE95.toFixed(2)} | ${v.water.mae.toFixed(4)} | ${v.frame.deltaE.toFixed(2)} |`),
  '',
  ...accurateEndSection(),
  ...absorptionSection(),
  ...underwaterViewSection(),
  ...(closeCausticsRecord ? closeCausticsMarkdown(closeCausticsRecord) : []),
  ...shorelineSection(),
  ...causticsSection(),
  '## Goals (reported, not asserted)',
  '',
  ...(['default', 'grazing', 'underwater'] as const).filter((view) => waterIn(view) !== undefined).map((view) => {
    const g = accuracyIn(view);
    return `- The water in the ${view} view: MAE ${g.mae.toFixed(4)} (goal ≤ 0.02), mean ΔE00 ${g.deltaE.toFixed(2)} (goal ≤ 2.5): ${g.met ? 'met' : 'not met'}.${view === 'underwater' ? ` ${UNDERWATER_BOUND}` : ''}`;
  }),
  `- Shoal's default costs ${shoal.ratioToFloor.toFixed(2)}× the floor (goal ≤ 1.35×): ${goals.defaultCostAtMost1_35xFloor.met ? 'met' : 'not met'}.`,
  `- Water2 takes ${(water2.medianMs / shoal.medianMs).toFixed(2)}× Shoal's default frame time (goal ≥ 2.5×): ${goals.atLeast2_5xFasterThanWater2.met ? 'met' : 'not met'}.`,
  `- Whole-frame ΔE00: Shoal ${shoal.score.frame.deltaE.toFixed(2)}, Water2 ${water2.score.frame.deltaE.toFixed(2)} (goal: equal or better): ${goals.errorAtMostWater2s.met ? 'met' : 'not met'}.`,
  ...chromiumGoalLines(goals.chromiumDefaultCostAtMost1_35xFloor, goals.chromiumAtLeast2_5xFasterThanWater2),
  '',
  user.markdown,
].join('\n');
writeFileSync(join(out, 'README.md'), table);

// The PNG: Chromium draws the SVG (no image library needed). Skipped, and said, without Chromium.
try {
  const browser = await launchChromium();
  const page = await browser.newPage({ viewport: { width: 760, height: 480 } });
  await page.setContent(`<html><body style="margin:0">${svg}</body></html>`);
  await page.screenshot({ path: join(out, 'speed-vs-accuracy.png') });
  await browser.close();
} catch (error) {
  console.error(`bench: no PNG of the chart (${(error as Error).message.split('\n')[0]})`);
}
console.log(`bench: ${results.length} configurations in ${((Date.now() - started) / 1000).toFixed(0)} s; wrote ${join(out, 'results.json')}, speed-vs-accuracy.svg/.png, README.md${quick ? '' : ' (npm run bench -- --promote turns them into quality profiles)'}`);
for (const r of results) console.log(`  ${r.name.padEnd(22)} ${r.medianMs.toFixed(2).padStart(8)} ms  ${r.ratioToFloor.toFixed(2)}×  ΔE00 ${r.score.frame.deltaE.toFixed(2)}`);
for (const r of webgpuSweep?.results ?? []) console.log(`  WebGPU: ${r.name.padEnd(22)} CPU ${r.ratioToFloor.toFixed(2)}×  GPU ${r.gpuRatioToFloor === null ? '—' : `${r.gpuRatioToFloor.toFixed(2)}×`}  ΔE00 ${r.score.frame.deltaE.toFixed(2)}`);
