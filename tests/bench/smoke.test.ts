import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

// `npm run bench -- --quick` as a smoke check: the outputs are well-formed (speed is not asserted).
it('bench --quick writes well-formed results.json, chart (SVG and PNG) and table', () => {
  const out = mkdtempSync(join(tmpdir(), 'shoal-bench-'));
  const profiles = readFileSync('packages/three/src/qualityProfiles.generated.ts', 'utf8');
  const printed = execFileSync(process.execPath, ['packages/bench/dist/cli.js', '--quick', '--out', out, '--size', '64'], { encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
  const results = JSON.parse(readFileSync(join(out, 'results.json'), 'utf8'));
  expect(printed).toMatch(/bench: \d+ configurations/);
  // the reference states its own residual against the convergence bound
  expect(printed).toMatch(/bench: reference default (converged|NOT converged): the two sample sets differ on the water by [\d.]+\/255 mean \(bound 0\.5\)/);
  expect(results.references.default.residual).toMatchObject({ meanBound: 0.5 / 255, p99Bound: 1 / 255, converged: expect.any(Boolean) });
  expect(results.device).toMatchObject({ glRenderer: expect.any(String), glVersion: expect.any(String), cpu: expect.any(String) });
  expect(results.results.length).toBeGreaterThanOrEqual(5);
  for (const r of results.results) {
    expect(Number.isFinite(r.medianMs) && r.medianMs > 0).toBe(true);
    expect(Number.isFinite(r.ratioToFloor)).toBe(true);
    expect(r.score.frame.deltaE).toBeGreaterThanOrEqual(0);
    expect(r.score.water.mae).toBeLessThanOrEqual(1);
    expect(r.score.waterSSIM).toBeLessThanOrEqual(1);
    expect(Object.keys(r.views)).toEqual(results.views);
    expect(r.drawCalls).toBeGreaterThan(0);
  }
  expect(results.results[0]).toMatchObject({ name: 'floor (no water)', ratioToFloor: 1 });
  expect(results.results.map((r: { name: string }) => r.name)).toEqual(expect.arrayContaining(['three Water2', 'three Water', 'Shoal default']));
  // each configuration measures the reflection it asked for, in both backends (not a fallback)
  const lake = (list: Array<{ name: string; reflectionSource: string | null }>, name: string) => list.find((r) => r.name === name)?.reflectionSource;
  expect(lake(results.results, 'screen-space reflection')).toBe('screen space');
  expect(lake(results.results, 'Shoal default')).toBe('planar pass');
  expect(lake(results.results, 'three Water2')).toBeNull();
  if (results.chromium) expect(lake(results.chromium.results, 'screen-space reflection')).toBe('screen space');
  expect(results.pareto.length).toBeGreaterThan(0);
  // --quick scores the default view only: its water accuracy goal, the three speed/error goals,
  // and the two speed goals in Chromium (GPU time where it has timer queries)
  expect(Object.keys(results.goals).sort()).toEqual(['atLeast2_5xFasterThanWater2', 'chromiumAtLeast2_5xFasterThanWater2', 'chromiumDefaultCostAtMost1_35xFloor', 'defaultCostAtMost1_35xFloor', 'errorAtMostWater2s', 'waterAccuracyDefaultView']);
  expect(results.goals.chromiumDefaultCostAtMost1_35xFloor).toMatchObject({ value: expect.any(Number), time: 'GPU', met: expect.any(Boolean) });
  // the user-like scene (three's standard materials, a moving camera): its configurations, the breakdown and its goals
  expect(results.userScene.results.map((r: { name: string }) => r.name)).toEqual(expect.arrayContaining(['floor (no water)', 'Shoal default', 'three Water2', "Shoal 'onChange', still camera"]));
  for (const r of results.userScene.results) expect(Number.isFinite(r.medianMs) && r.medianMs > 0).toBe(true);
  expect(Object.keys(results.userScene.breakdown).sort()).toEqual(['reflection', 'shadingAndCopy', 'total', 'waterPlane']);
  expect(Object.keys(results.userScene.goals).sort()).toEqual(['screenSpaceToFloorMoving', 'shoalToFloorMoving', 'shoalToFloorStill', 'water2ToShoal']);
  // the screen-space configuration measures the screen-space path, not a fallback to the planar pass
  const source = (name: string) => results.userScene.results.find((r: { name: string }) => r.name === name)?.reflectionSource;
  expect(source('Shoal, screen-space reflection')).toBe('screen space');
  expect(source('Shoal default')).toBe('planar pass');
  expect(source('Shoal, sky reflection only')).toBe('sky');
  const d = results.userScene.differenceFromPlanar;
  expect(d.screenSpace.water).toBeGreaterThan(0);
  expect(d.screenSpace.water).toBeLessThan(d.skyOnly.water);
  // the user's grid thinned in the mirror (reflectionGrids 'auto') changes the frame less than any cheaper reflection
  expect(source('Shoal, whole grids in the reflection')).toBe('planar pass');
  expect(d.wholeGrids.water).toBeLessThan(d.screenSpace.water);
  expect(readFileSync(join(out, 'user-scene.md'), 'utf8')).toMatch(/\| Shoal default \| [\d.]+ \|/);
  expect(printed).toMatch(/user scene goal: ≤ 1\.35× the floor, moving camera: [\d.]+ (met|NOT met)/);
  // the WebGPU path on WebGPURenderer in Chromium, beside three's TSL waters, scored with the same metric
  expect(results.webgpu.renderer).toMatch(/^WebGPU: /);
  expect(results.webgpu.results.map((r: { name: string }) => r.name)).toEqual(['floor (no water)', 'Shoal (WebGPU)', "Shoal (WebGPU), three's reflector()", 'Shoal (WebGPU), screen-space reflection', 'Shoal (WebGPU), caustics', 'three WaterMesh', 'three Water2Mesh']);
  // the WebGPU screen-space configuration measures the screen-space path, not the mirror
  expect(results.webgpu.results.find((r: { name: string }) => r.name === 'Shoal (WebGPU), screen-space reflection').reflectionSource).toBe('screen space');
  expect(results.webgpu.results.find((r: { name: string }) => r.name === 'Shoal (WebGPU)').reflectionSource).toBe('planar pass');
  for (const r of results.webgpu.results) expect(Number.isFinite(r.cpuMedianMs) && r.cpuMedianMs > 0 && r.score.frame.deltaE >= 0).toBe(true);
  expect(readFileSync(join(out, 'speed-vs-accuracy-webgpu.svg'), 'utf8')).toContain('three Water2Mesh');
  // and the user-like scene on WebGPURenderer, beside WaterMesh and Water2Mesh, with the WebGL scene's goals
  const gpuUser = results.userScene.webgpu;
  expect(gpuUser.results.map((r: { name: string }) => r.name)).toEqual(['floor (no water)', 'Shoal (WebGPU)', 'Shoal (WebGPU), whole grids in the reflection', "Shoal (WebGPU), three's reflector()", 'Shoal (WebGPU), screen-space reflection', 'three WaterMesh', 'three Water2Mesh', 'floor, still camera', "Shoal (WebGPU) 'onChange', still camera"]);
  const gpuSource = (name: string) => gpuUser.results.find((r: { name: string }) => r.name === name).reflectionSource;
  expect([gpuSource('Shoal (WebGPU)'), gpuSource('Shoal (WebGPU), screen-space reflection'), gpuSource('three Water2Mesh')]).toEqual(['planar pass', 'screen space', null]);
  for (const r of gpuUser.results) expect(Number.isFinite(r.cpuMedianMs) && r.cpuMedianMs > 0).toBe(true);
  expect(Object.keys(gpuUser.goals).sort()).toEqual(['shoalToFloorMoving', 'shoalToFloorStill', 'water2MeshToShoal']);
  expect(readFileSync(join(out, 'user-scene.md'), 'utf8')).toMatch(/\| Shoal \(WebGPU\) \| [\d.]+ \| [\d.]+× \|/);
  expect(printed).toMatch(/user scene goal \(WebGPU\): ≤ 1\.35× the floor, moving camera: [\d.]+ (met|NOT met)/);
  expect(readFileSync(join(out, 'README.md'), 'utf8')).toMatch(/\| Shoal \(WebGPU\) \| [\d.]+ \|/);
  const svg = readFileSync(join(out, 'speed-vs-accuracy.svg'), 'utf8');
  expect(svg).toMatch(/^<svg [^>]*xmlns="http:\/\/www.w3.org\/2000\/svg"/);
  expect(svg).toContain('three Water2');
  expect(svg).toContain('</svg>');
  expect(readFileSync(join(out, 'README.md'), 'utf8')).toMatch(/\| Shoal default \| [\d.]+ \|/);
  expect(readFileSync(join(out, 'README.md'), 'utf8')).toContain('whole-frame mean CIEDE2000');
  // the bench writes only its own outputs: product source is promoted separately (--promote)
  expect(readFileSync('packages/three/src/qualityProfiles.generated.ts', 'utf8')).toBe(profiles);
  if (existsSync('/usr/bin/chromium')) expect(readFileSync(join(out, 'speed-vs-accuracy.png')).subarray(1, 4).toString()).toBe('PNG');
}, 180_000);

// `--underwater-view-only` (issue 17's underwater view, its rows alone), on the quick reference:
// under the absorbing water looking down the bank, the water with its underwater view is nearer
// the float64 reference (which absorbs each ray's path below the plane) than the same water with
// the view hidden, the bed as if in air
it('bench --underwater-view-only writes the underwater view\'s rows: the view drawn is nearer the reference than the bed as if in air', () => {
  const out = mkdtempSync(join(tmpdir(), 'shoal-bench-underwater-'));
  const printed = execFileSync(process.execPath, ['packages/bench/dist/cli.js', '--quick', '--underwater-view-only', '--out', out, '--size', '64'], { encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
  expect(printed).toMatch(/bench: reference absorption-bank-from-below (converged|NOT converged)/);
  const record = JSON.parse(readFileSync(join(out, 'underwater-view.json'), 'utf8'));
  expect(record.rows.map((r: { name: string }) => r.name)).toEqual(['floor (no water)', 'absorption, bed as if in air', 'absorption, underwater view']);
  expect(record.rows.map((r: { underwater: boolean }) => r.underwater)).toEqual([false, false, true]);
  const [, inAir, seen] = record.rows as Array<{ score: { frame: { deltaE: number } }; ratioToFloor: number }>;
  for (const r of record.rows) expect(Number.isFinite(r.ratioToFloor) && r.ratioToFloor > 0).toBe(true);
  // measured at 64², quick: 0.44 ΔE00 with the view (0.72 before the mirrored bed at the top of
  // the view was absorbed over its own path too), 20.1 as if in air (the images are
  // deterministic; only the costs vary between runs)
  expect(seen!.score.frame.deltaE).toBeLessThan(1.0);
  expect(inAir!.score.frame.deltaE).toBeGreaterThan(10 * 1.5);
  expect(record).toMatchObject({ quick: true, rounds: 5, warmup: 2, referenceName: 'absorption-bank-from-below' });
  expect(readFileSync(join(out, 'underwater-view.md'), 'utf8')).toMatch(/the bed as if in air.*--quick: a smoke check/s);
}, 300_000);

// `--caustics-close-only` (issue 17's caustics up close, its rows alone), on the quick references:
// over the clear lake's shallows the water is near the reference and the caustics' frame is not
// the evenly lit one's; the bed alone (the water not drawn) is nearer the bed the ripples light
// with the caustics than evenly lit, and the evenly lit bed is near its own evenly lit reference
it("bench --caustics-close-only writes the close caustics' rows against the references whose bed the ripples light, through the water and alone", () => {
  const out = mkdtempSync(join(tmpdir(), 'shoal-bench-caustics-'));
  const printed = execFileSync(process.execPath, ['packages/bench/dist/cli.js', '--quick', '--caustics-close-only', '--out', out, '--size', '64'], { encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
  for (const name of ['caustics-close', 'caustics-close-bed', 'caustics-close-bed-even']) expect(printed).toMatch(new RegExp(`bench: reference ${name} (converged|NOT converged)`));
  const record = JSON.parse(readFileSync(join(out, 'caustics-close.json'), 'utf8'));
  expect(record.rows.map((r: { name: string }) => r.name)).toEqual(['floor (no water): the bed alone, evenly lit', 'clear lake, bed evenly lit', 'clear lake, caustics', 'the bed alone, caustics', 'the bed alone, evenly lit, against even light']);
  const [bedEven, even, lit, bedLit, bedOwn] = record.rows as Array<{ score: { frame: { deltaE: number } }; ratioToFloor: number }>;
  for (const r of record.rows) expect(Number.isFinite(r.ratioToFloor) && r.ratioToFloor > 0).toBe(true);
  // measured at 64², quick: through the water the evenly lit bed 4.09, the caustics 4.04; the bed
  // alone evenly lit 5.10 and with the caustics 4.53 against the bed the ripples light, and the
  // evenly lit bed 0.24 against even light (so the rest is the pattern's)
  expect(even!.score.frame.deltaE).toBeLessThan(6);
  expect(lit!.score.frame.deltaE).toBeLessThan(6);
  expect(Math.abs(even!.score.frame.deltaE - lit!.score.frame.deltaE)).toBeGreaterThan(0.01);
  expect(bedOwn!.score.frame.deltaE).toBeLessThan(1);
  expect(bedEven!.score.frame.deltaE).toBeGreaterThan(bedOwn!.score.frame.deltaE + 3);
  expect(bedLit!.score.frame.deltaE).toBeLessThan(bedEven!.score.frame.deltaE - 0.2);
  expect(record).toMatchObject({ quick: true, rounds: 5, warmup: 2, referenceName: 'caustics-close', bedReferenceName: 'caustics-close-bed', bedEvenReferenceName: 'caustics-close-bed-even' });
  expect(readFileSync(join(out, 'caustics-close.md'), 'utf8')).toMatch(/evenly lit bed.*--quick: a smoke check.*the bed is also judged alone.*The bound: the caustics' bed within 1 ΔE00/s);
}, 300_000);
