#!/usr/bin/env node
// npm run bench [-- --quick] [--out docs/bench] [--size 256]
// Renders the float64 reference of the lake, sweeps Shoal's configurations against three's Water2
// and Water side by side, and writes results.json, the speed-vs-accuracy chart (SVG, and PNG
// through Chromium where it is installed) and a markdown table — its own outputs only.
// npm run bench -- --promote [--from docs/bench/results.json]: turns a full run's results into
// @shoal/three's quality profiles (see promote.ts), and measures nothing.
import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { parseArgs } from 'node:util';
import { createHeadlessRenderer, launchChromium, savePNG, type RGBA8Image } from '@shoal/testkit';
import { createLakeScene } from '@shoal/three';
import { markPareto, speedAccuracySVG, type ChartPoint } from './chart.js';
import { encodeSRGB, LakeReference } from '@shoal/reference';
import { referenceSceneFromLake } from './referenceScene.js';
import { deviceRecord, runSweep, type Measurement } from './sweep.js';
import { runBrowserSweep, type BrowserSweep } from './browserSweep.js';
import { promote } from './promote.js';

const { values } = parseArgs({ options: { quick: { type: 'boolean', default: false }, out: { type: 'string', default: 'docs/bench' }, size: { type: 'string' }, promote: { type: 'boolean', default: false }, from: { type: 'string', default: 'docs/bench/results.json' } } });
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

// 1. The reference, with a progress bar.
const lake = createLakeScene({ time });
const reference = new LakeReference(referenceSceneFromLake(lake), quick ? 512 : 1024);
let shown = -1;
const image = reference.render(size, size, (done, total) => {
  // a bar on a terminal; a line per 10% in a log
  const width = 30;
  const percent = Math.floor((done / total) * 100);
  if (process.stderr.isTTY) process.stderr.write(`\rreference ${'█'.repeat(Math.round((done / total) * width))}${'░'.repeat(width - Math.round((done / total) * width))} ${done}/${total} rows`);
  else if (Math.floor(percent / 10) !== shown) process.stderr.write(`reference ${percent}%\n`);
  shown = Math.floor(percent / 10);
});
if (process.stderr.isTTY) process.stderr.write('\n');
lake.dispose();
const referenceImage: RGBA8Image = { width: size, height: size, data: encodeSRGB(image) };
const referenceSeconds = (Date.now() - started) / 1000;
mkdirSync(out, { recursive: true });
savePNG(join(out, 'reference-default.png'), referenceImage);

// The other reference views (full runs): grazing and top-down, each timed.
const viewSeconds: Record<string, number> = { default: referenceSeconds };
if (!quick) {
  for (const view of ['grazing', 'topDown'] as const) {
    const viewStarted = Date.now();
    const viewLake = createLakeScene({ time, view });
    const rendered = new LakeReference(referenceSceneFromLake(viewLake), 1024).render(size, size, (done, total) => {
      if (done === total || done % Math.ceil(total / 10) === 0) process.stderr.write(`reference ${view} ${Math.round((done / total) * 100)}%\n`);
    });
    viewLake.dispose();
    savePNG(join(out, `reference-${view}.png`), { width: size, height: size, data: encodeSRGB(rendered) });
    viewSeconds[view] = (Date.now() - viewStarted) / 1000;
  }
}

// 2. The sweep.
const kit = createHeadlessRenderer({ width: size, height: size });
const results: Measurement[] = runSweep({ kit, reference: referenceImage, waterMask: image.waterMask, time, rounds: quick ? 5 : 15, warmup: quick ? 2 : 4, quick, log: (line) => process.stderr.write(process.stderr.isTTY ? `\r${line}   ` : `${line}\n`) });
if (process.stderr.isTTY) process.stderr.write('\n');
const device = deviceRecord(kit);
kit.dispose();

// 2b. The same in Chromium, with GPU timer queries where they exist (skipped, and said, without Chromium).
let browserSweep: BrowserSweep | null = null;
try {
  browserSweep = await runBrowserSweep({ size, quick, rounds: quick ? 3 : 8, warmup: 2, time, reference: referenceImage, waterMask: image.waterMask });
} catch (error) {
  console.error(`bench: no Chromium sweep (${(error as Error).message.split('\n')[0]})`);
}

// 3. Outputs.
const points = markPareto(results.filter((r) => r.kind !== 'floor').map((r): ChartPoint => ({ name: r.name, ratio: r.ratioToFloor, error: 1 - r.ssim, kind: r.kind === 'peer' ? 'peer' : 'shoal', pareto: false })));
const find = (name: string): Measurement | undefined => results.find((r) => r.name === name);
const shoal = find('Shoal default')!;
const water2 = find('three Water2')!;
const goals = {
  defaultCostAtMost1_35xFloor: { value: shoal.ratioToFloor, met: shoal.ratioToFloor <= 1.35 },
  atLeast2_5xFasterThanWater2: { value: water2.medianMs / shoal.medianMs, met: water2.medianMs / shoal.medianMs >= 2.5 },
  ssimAtLeastWater2s: { value: shoal.ssim - water2.ssim, met: shoal.ssim >= water2.ssim },
};
const summary = { generated: new Date().toISOString(), quick, size, time, referenceSeconds, referenceViews: viewSeconds, device, goals, results, pareto: points.filter((p) => p.pareto).map((p) => p.name), chromium: browserSweep };
writeFileSync(join(out, 'results.json'), `${JSON.stringify(summary, null, 2)}\n`);
const svg = speedAccuracySVG(points, `Shoal: speed against accuracy (${size}², ${String(device.glRenderer)} / ${String(device.cpu)})`);
writeFileSync(join(out, 'speed-vs-accuracy.svg'), svg);
const row = (r: Measurement): string => `| ${r.name} | ${r.medianMs.toFixed(2)} | ${r.ratioToFloor.toFixed(2)}× | ${r.drawCalls} | ${r.kind === 'floor' ? '—' : r.ssim.toFixed(4)} | ${r.kind === 'floor' ? '—' : r.meanAbsoluteError.toFixed(4)} | ${r.kind === 'floor' ? '—' : `${(100 * r.visibleShare).toFixed(1)}%`} | ${points.find((p) => p.name === r.name)?.pareto ? '✓' : ''} |`;
const table = [
  '# Speed against accuracy',
  '',
  `Generated by \`npm run bench${quick ? ' -- --quick' : ''}\` at ${size}×${size} on ${String(device.backend)}, ${String(device.glRenderer)}, ${String(device.cpu)} (${String(device.cores)} cores). Frame times are medians of interleaved rounds in one process; ratios are to the same scene without water, measured alongside. Errors are against the float64 ray-traced reference (${referenceSeconds.toFixed(0)} s to render), on its water pixels: SSIM of the water region, mean absolute error, and the share of pixels off by more than 8/255.`,
  '',
  '![speed against accuracy](speed-vs-accuracy.svg)',
  '',
  `Reference views (float64 ray tracing, ${Object.entries(viewSeconds).map(([v, t]) => `${v} ${t.toFixed(0)} s`).join(', ')}): ${Object.keys(viewSeconds).map((v) => `![${v}](reference-${v}.png)`).join(' ')}`,
  '',
  '| configuration | median ms | × floor | draw calls | SSIM | MAE | > 8/255 | Pareto |',
  '|---|---|---|---|---|---|---|---|',
  ...results.map(row),
  '',
  ...(browserSweep
    ? [
        `## In Chromium: ${browserSweep.renderer}`,
        '',
        `The same scenes in ${browserSweep.userAgent.match(/Chrome\/[\d.]+/)?.[0] ?? 'Chromium'}; CPU time per frame (the page waits for each frame)${browserSweep.timerQueries ? ' and GPU time from EXT_disjoint_timer_query_webgl2' : ' (no timer queries here)'}. Ratios are never mixed with the headless-gl ones above.`,
        '',
        '| configuration | CPU ms | × floor | GPU ms | GPU × floor | SSIM | MAE |',
        '|---|---|---|---|---|---|---|',
        ...browserSweep.results.map((r, i) => `| ${r.name} | ${r.cpuMedianMs.toFixed(2)} | ${r.ratioToFloor.toFixed(2)}× | ${r.gpuMedianMs === null ? '—' : r.gpuMedianMs.toFixed(2)} | ${r.gpuRatioToFloor === null ? '—' : `${r.gpuRatioToFloor.toFixed(2)}×`} | ${i === 0 ? '—' : r.ssim.toFixed(4)} | ${i === 0 ? '—' : r.meanAbsoluteError.toFixed(4)} |`),
        '',
      ]
    : []),
  '## Goals (reported, not asserted)',
  '',
  `- Shoal's default costs ${shoal.ratioToFloor.toFixed(2)}× the floor (goal ≤ 1.35×): ${goals.defaultCostAtMost1_35xFloor.met ? 'met' : 'not met'}.`,
  `- Water2 takes ${(water2.medianMs / shoal.medianMs).toFixed(2)}× Shoal's default frame time (goal ≥ 2.5×): ${goals.atLeast2_5xFasterThanWater2.met ? 'met' : 'not met'}.`,
  `- SSIM: Shoal ${shoal.ssim.toFixed(4)}, Water2 ${water2.ssim.toFixed(4)} (goal: equal or better): ${goals.ssimAtLeastWater2s.met ? 'met' : 'not met'}.`,
  '',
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
for (const r of results) console.log(`  ${r.name.padEnd(22)} ${r.medianMs.toFixed(2).padStart(8)} ms  ${r.ratioToFloor.toFixed(2)}×  SSIM ${r.kind === 'floor' ? '   —  ' : r.ssim.toFixed(4)}`);
