// @shoal/three/webgpu's WaterSystem on WebGPURenderer, on its WebGPU backend and its WebGL2
// fallback (pages/webgpu-water): the reflection obeys the mirror law, the image matches the WebGL
// WaterSystem's on the same scene and camera, dispose() frees what the water made, and bad options
// get the WebGL path's errors.
import { spawnSync } from 'node:child_process';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import * as THREE from 'three';
import type { Browser } from 'playwright-core';
import { launchChromium, serveFolder } from '../helpers/browser';
import { ABSORPTION_TINT, ABSORPTION_VIEW, BELOW_FOV, BELOW_SLANT } from './pages/webgpu-water/views';
import { shoreCamera, shoreRamp, shoreSteps } from '../helpers/shoreRamp';
import { absorptionShoreMiss } from '../helpers/absorptionShore';
import { channelDifference } from '../helpers/images';

interface Frame { backend: string; refraction: string; reflectionPass?: string; pixels: number[]; mirrored: [number, number]; lastFrame?: Record<string, unknown>; memoryBefore?: Record<string, number>; memoryWith?: Record<string, number>; memoryLater?: Record<string, number>; memoryAfter?: Record<string, number> }
interface Result { size: number; evenBed: number[]; frames: Frame[]; errors: Errors; unsupported: string[]; webgpuOnly: Errors; setterErrors: string[]; lakeSize: number; lakes: Record<string, { webgl: number[]; webgpu: number[]; fallback: number[]; inAir?: number[] }>; onChange: Record<string, Array<[string, boolean]>>; onChangeCopies: Record<'reuse' | 'absorbing', { kept: Array<[string, boolean, number]>; keptAgainstFirst: number; keptAgainstCopied: number }>; policy: Policy; mirror: Mirror[]; rippledFrames: Frame[]; screenSpaceFrames: Frame[]; screenSpaceBelow: Record<string, unknown>; terrain: TerrainHeights[]; terrainProxy: Record<string, number[]>; terrainOrthographic: number[][]; terrainShadows: { hills: Record<string, number[]>; boxShadow: number[]; boxNotReceived: number[] }; severalWaters: Record<string, WatersFrame> & { size: number }; sameFrame: SameFrame; setters: Record<string, string | number>; reuseFallbacks: Record<string, { lastFrame: Record<string, unknown>; pixel: number[]; greenPixels: number }>; underwaterDraws: Record<'above' | 'below' | 'overridden' | 'clear', { draws: number; underwater: boolean }> & { hits: number; unsortedOff: number; bounds: boolean; belowPixels: number }; underwaterCanvases: Record<'aces' | 'none', { canvas: number[]; expected: number[]; inAir: number[]; underwater: boolean[] }>; splitScreens: SplitScreen[]; wrongRenderer: Record<string, string>; absorption: AbsorptionFrames[]; shorelines: Array<{ backend: string; frames: Record<string, { pixels: number[]; lastFrame: Record<string, unknown> | null }> }>; gridFrames: Array<{ backend: string; counts: Record<string, { triangles: number; standInDraws: number; viewDraws: number; restored: boolean }> }>; lakeLives: Array<{ backend: string; before: Record<string, number>; drawing: Record<string, number>; after: Record<string, number> }>; cameras: Array<{ backend: string; refraction: string; steady: number; crowded: number; after: number; lastFrame: Record<string, unknown> }>; timings: Array<[string, number]>; error?: string }
interface AbsorptionFrames { backend: string; ramps: Record<string, Drawn>; below: Record<string, Drawn>; memoryBefore: Record<string, number>; memoryAfter: Record<string, number> }
interface SplitScreen { backend: string; options: string; alone: number[][]; split: number[]; lastFrame: Record<string, unknown> }
interface SameFrame { moved: number[]; movedFrame: Record<string, unknown>; fresh: number[]; calls: number[] }
interface WatersFrame { renders: number; pixels: number[]; lastFrames: Array<Record<string, unknown>> }
interface TerrainHeights { backend: string; baked: number[]; perVertex: number[]; changed: number[]; perVertexChanged: number[]; runsSteady: number; runsAfterChange: number; memoryBefore: Record<string, number>; memoryAfter: Record<string, number> }
type Errors = Array<{ options: string; webgl: string; webgpu: string }>;
interface Mirror { backend: string; counts: Record<string, Record<string, number | boolean>>; images: Record<string, Drawn> }
interface Policy { skipped: Drawn; drawn: Drawn; flat: Drawn; texturesBefore: number; texturesAfter: number }
interface Drawn { pixels: number[]; lastFrame: Record<string, boolean> }
let result: Result;
let browser: Browser;
let server: Awaited<ReturnType<typeof serveFolder>>;

beforeAll(async () => {
  const out = mkdtempSync(join(tmpdir(), 'shoal-webgpu-water-'));
  const built = spawnSync(process.execPath, ['node_modules/vite/bin/vite.js', 'build', '--config', 'tests/chromium/pages/webgpu-water/vite.config.ts', '--outDir', out, '--logLevel', 'warn'], { encoding: 'utf8' });
  if (built.status !== 0) throw new Error(`vite build failed:\n${built.stdout}\n${built.stderr}`);
  server = await serveFolder(out);
  browser = await launchChromium(undefined, { webgpu: true });
  const page = await browser.newPage();
  const errors: string[] = [];
  page.on('pageerror', (error) => errors.push(error.message));
  page.on('console', (message) => {
    if (message.type() === 'error') errors.push(message.text());
  });
  await page.goto(server.url);
  // the page draws some sixty scenes on SwiftShader, each WebGL one with a renderer (and programs)
  // of its own: about 190 s alone on a 2-core machine (SHOAL_PAGE_TIMINGS=1 prints each group's),
  // where a 240 s wait left under a minute
  await page.waitForFunction(() => (window as unknown as { shoalWebGPUWater?: unknown }).shoalWebGPUWater !== undefined, undefined, { timeout: 400_000 });
  result = await page.evaluate(() => (window as unknown as { shoalWebGPUWater: Result }).shoalWebGPUWater);
  if (result.error) throw new Error(result.error);
  if (process.env.SHOAL_PAGE_TIMINGS === '1') process.stderr.write(`webgpu-water page, seconds per group: ${result.timings.map(([name, seconds]) => `${name} ${seconds}`).join(', ')}\n`);
  expect(errors).toEqual([]);
}, 460_000);

afterAll(async () => {
  await browser?.close();
  await server?.close();
});

const frame = (backend: string, refraction = 'reuse', pass = 'mirror'): Frame => result.frames.find((f) => f.backend === backend && f.refraction === refraction && (f.reflectionPass ?? 'mirror') === pass)!;
const BACKENDS = ['WebGPU', 'WebGL2 fallback'];
const PASSES = ['mirror', 'reflector'];
/** Each backend with each refraction mode and each reflection pass (Shoal's mirror, three's reflector()). */
const CASES = BACKENDS.flatMap((backend) => ['reuse', 'separate'].flatMap((refraction) => PASSES.map((pass) => [backend, refraction, pass] as const)));

/** The centroid of the red ball's pixels in rows [fromRow, size), top-down. */
function redCentroid(f: Frame, fromRow: number): [number, number, number] {
  let x = 0;
  let y = 0;
  let n = 0;
  for (let row = fromRow; row < result.size; row++) {
    for (let column = 0; column < result.size; column++) {
      const k = (row * result.size + column) * 4;
      const [r, g, b] = [f.pixels[k]!, f.pixels[k + 1]!, f.pixels[k + 2]!];
      if (r > g + 40 && r > b + 40) {
        x += column + 0.5;
        y += row + 0.5;
        n++;
      }
    }
  }
  return [x / n, y / n, n];
}

it('draws on both of WebGPURenderer\'s backends, with either reflection pass and either refraction', () => {
  const label = (f: Frame) => `${f.backend} ${f.refraction}${f.reflectionPass ? ` ${f.reflectionPass}` : ''}`;
  expect(result.frames.map(label)).toEqual([
    ...['reuse', 'separate'].flatMap((r) => [`WebGLRenderer ${r}`, ...BACKENDS.map((b) => `${b} ${r} mirror`)]),
    ...['reuse', 'separate'].flatMap((r) => BACKENDS.map((b) => `${b} ${r} reflector`)),
  ]);
  for (const backend of BACKENDS) {
    for (const pass of PASSES) {
      // (lastFrame is of the last of ten renders in one animation frame: three's reflector draws in
      // the first only, Shoal's mirror in each)
      const drawn = pass === 'mirror' ? { reflectionDrawn: true } : {};
      expect(frame(backend, 'reuse', pass).lastFrame).toMatchObject({ reflection: true, refraction: false, reusedOpaque: true, ...drawn });
      expect(frame(backend, 'separate', pass).lastFrame).toMatchObject({ reflection: true, refraction: true, reusedOpaque: false, ...drawn });
    }
    // Shoal's mirror reports its pass (the reflector's is three's own)
    expect(frame(backend, 'reuse', 'mirror').lastFrame!.reflectionDrawCalls).toBeGreaterThan(0);
    expect(frame(backend, 'reuse', 'reflector').lastFrame!.reflectionDrawCalls).toBe(0);
  }
});

it.each(CASES)('on %s (%s refraction, %s), the reflected ball lands where the mirror law puts it', (backend, refraction, pass) => {
  // below the horizon (row 45 and down) only the reflection shows; its centre is where the ball's mirror image projects
  const [x, y, n] = redCentroid(frame(backend, refraction, pass), 45);
  const [mx, my] = frame(backend, refraction, pass).mirrored;
  expect(n).toBeGreaterThan(20);
  expect(Math.hypot(x - mx, y - my)).toBeLessThan(1.5);
});

it.each(CASES)('on %s (%s refraction, %s), the image matches the WebGL WaterSystem\'s on the same scene and camera', (backend, refraction, pass) => {
  const { mean, worst, off } = channelDifference(frame('WebGLRenderer', refraction).pixels, frame(backend, refraction, pass).pixels, 3);
  // measured: 'reuse' 0.06 levels mean on both backends, 0.19% of the channels more than 3 levels
  // off (the edges of the ball and box, rasterised apart; at most 27); 'separate' 0.24 (WebGPU) and
  // 0.03 (fallback), at most 0.33% off; with the refraction off and the mirror 0.5 below the plane,
  // 11 levels mean, and 'separate' with OpenGL's oblique formula on WebGPU fails too (tried)
  expect(mean).toBeLessThan(0.5);
  expect(off).toBeLessThan(0.01);
  expect(worst).toBeGreaterThan(0);
});

// The ripples move both lookups (eqs 7–8) by an offset in the image's own coordinates. WebGPU's
// screen and render-target coordinates run down where OpenGL's run up, so the path turns the
// offset's y to match; without that turn (tried) the rippled ball's reflection and the refracted box
// shift the other way and the frames are further apart than the rippled frame is from the flat one.
it.each([['WebGPU', 'reuse'], ['WebGL2 fallback', 'separate']])('on %s (%s refraction), the ripples offset the lookups as the WebGL water\'s do', (backend, refraction) => {
  const [a, b] = [result.rippledFrames.find((f) => f.backend === 'WebGLRenderer' && f.refraction === refraction)!.pixels, result.rippledFrames.find((f) => f.backend === backend)!.pixels];
  let sum = 0;
  for (let k = 0; k < a.length; k++) if (k % 4 !== 3) sum += Math.abs(a[k]! - b[k]!);
  // and the offset is strong enough to move the image: the rippled WebGL frame against the flat one
  const flat = frame('WebGLRenderer', refraction).pixels;
  let moved = 0;
  for (let k = 0; k < a.length; k++) if (k % 4 !== 3) moved += Math.abs(a[k]! - flat[k]!);
  const channels = a.length * 0.75;
  // measured: moved 1.25 (WebGPU) and 0.97 (fallback) levels mean; apart 0.05 and 0.04 (1.72 and 1.09 without the turn)
  expect(moved / channels).toBeGreaterThan(0.5);
  expect(sum / channels).toBeLessThan(0.3);
});

it.each(BACKENDS)("on %s, reflectionMethod 'screenSpace' finds the ball in the opaque pass's image, where the mirror law puts it, with no mirror pass", (backend) => {
  const f = result.screenSpaceFrames.find((g) => g.backend === backend)!;
  expect(f.lastFrame).toMatchObject({ reflection: true, screenSpaceReflection: true, reflectionDrawn: false, reflectionDrawCalls: 0 });
  const [x, y, n] = redCentroid(f, 45);
  expect(n).toBeGreaterThan(20);
  expect(Math.hypot(x - f.mirrored[0], y - f.mirrored[1])).toBeLessThan(1.5);
  // and the frame is the WebGL water's screen-space frame
  const webgl = result.screenSpaceFrames.find((g) => g.backend === 'WebGLRenderer')!;
  expect(webgl.lastFrame).toMatchObject({ screenSpaceReflection: true });
  let sum = 0;
  for (let k = 0; k < f.pixels.length; k++) if (k % 4 !== 3) sum += Math.abs(f.pixels[k]! - webgl.pixels[k]!);
  // measured: 0.05 levels mean on either backend, the same 165–166 red pixels; with the depth looked
  // up in OpenGL's image coordinates (not turned down the image: tried) 0.42, and 225 red pixels
  expect(sum / (f.pixels.length * 0.75)).toBeLessThan(0.2);
  expect(Math.abs(n - redCentroid(webgl, 45)[2])).toBeLessThanOrEqual(10);
});

it("with 'screenSpace', a frame it cannot serve (the camera under the water) draws the mirror", () => {
  expect(result.screenSpaceBelow).toMatchObject({ reflection: true, screenSpaceReflection: false, reflectionDrawn: true });
});

it.each(BACKENDS)('on %s, the terrain\'s heights computed once (bakeHeights) draw what the per-vertex heights draw, and again after a shape change', (backend) => {
  const t = result.terrain.find((r) => r.backend === backend)!;
  // once for three frames, once more after the amplitude changed
  expect([t.runsSteady, t.runsAfterChange]).toEqual([1, 2]);
  expect(maxDifference(t.baked, t.perVertex)).toBeLessThanOrEqual(1);
  expect(maxDifference(t.changed, t.perVertexChanged)).toBeLessThanOrEqual(1);
  // the change shows (the frames are not all one colour)
  expect(maxDifference(t.changed, t.baked)).toBeGreaterThan(20);
  // its dispose() returns every count, the compute pass's storage buffer and its binding included
  expect(t.memoryAfter).toEqual(t.memoryBefore);
  expect(t.memoryBefore.storageAttributes).toBeDefined();
});

it.each(BACKENDS)('on %s, the lake\'s dispose() (water, terrain, sky) returns every memory count', (backend) => {
  const { before, drawing, after } = result.lakeLives.find((l) => l.backend === backend)!;
  expect(drawing.renderTargets).toBeGreaterThan(before.renderTargets!);
  expect(drawing.storageAttributes).toBeGreaterThan(before.storageAttributes!);
  expect(after).toEqual(before);
});

it('the terrain\'s reflectionSegments stand-in is drawn by the mirror from above only', () => {
  const f = result.terrainProxy;
  // the lake without its water is the same frame: the stand-in is never drawn in the view
  expect(maxDifference(f['none no water']!, f['2 no water']!)).toBe(0);
  // the water's reflection shows the two-segment terrain instead
  expect(maxDifference(f['none water']!, f['2 water']!)).toBeGreaterThan(20);
  // from below the mirror shows the bed, and draws the terrain itself: the same frame
  expect(maxDifference(f['none underwater']!, f['2 underwater']!)).toBe(0);
});

it.each(BACKENDS)("on %s, reflectionGrids 'auto' thins a user's 128-segment PlaneGeometry in the mirror to 32 (the frame draws 30,720 triangles fewer), and null draws it whole", (backend) => {
  const { counts } = result.gridFrames.find((g) => g.backend === backend)!;
  const [thinned, whole] = [counts.auto!, counts.null!];
  // the mirror's draw with the stand-in; the view's (and a separate refraction's) with the grid itself
  expect([thinned.standInDraws, thinned.viewDraws, thinned.restored]).toEqual([1, 1, true]);
  expect([whole.standInDraws, whole.viewDraws, whole.restored]).toEqual([0, 1, true]);
  expect(whole.triangles - thinned.triangles).toBe((128 * 128 - 32 * 32) * 2);
});

it('lights the terrain along an orthographic camera\'s one view direction: its image does not change as the camera backs away along it', () => {
  const [near, far] = result.terrainOrthographic;
  expect(maxDifference(near!, far!)).toBeLessThanOrEqual(1);
  expect(new Set(near!.filter((_, k) => k % 4 === 0)).size).toBeGreaterThan(10);
});

it.each([true, false])('on WebGPU, the terrain casts its displaced shape\'s shadow and receives it (baked heights: %s)', (baked) => {
  const [lee, sunny] = result.terrainShadows.hills[`baked ${baked}`]!;
  expect(sunny! - lee!).toBeGreaterThan(25);
  const [leeUnshaded] = result.terrainShadows.hills[`baked ${baked}, not casting`]!;
  expect(Math.abs(leeUnshaded! - sunny!)).toBeLessThan(4);
});

it('on WebGPU, the terrain receives the shadow of an object over it, only where receiveShadow is on', () => {
  const [shade, open] = result.terrainShadows.boxShadow;
  expect(open! - shade!).toBeGreaterThan(25);
  const [shade2, open2] = result.terrainShadows.boxNotReceived;
  expect(Math.abs(open2! - shade2!)).toBeLessThan(3);
});

/**
 * On each water's own pixels (where it alone differs from the dry frame, and `other` alone does
 * not), the largest difference of the shared frame from the lone one.
 */
function worstFromAlone(dry: WatersFrame, both: WatersFrame, alone: WatersFrame, other?: WatersFrame): { worst: number; pixels: number } {
  let worst = 0;
  let pixels = 0;
  const differs = (frame: WatersFrame, k: number) => [0, 1, 2].some((c) => frame.pixels[k + c] !== dry.pixels[k + c]);
  for (let k = 0; k < alone.pixels.length; k += 4) {
    if (!differs(alone, k) || (other && differs(other, k))) continue;
    pixels++;
    for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(both.pixels[k + c]! - alone.pixels[k + c]!));
  }
  return { worst, pixels };
}

it('on WebGPU, coplanar waters share one mirror per render, and each looks as it does alone', () => {
  const { dry, both, leftAlone, rightAlone } = result.severalWaters as unknown as Record<string, WatersFrame>;
  // the frame and one mirror pass ('reuse' refraction copies the frame: no pass of its own)
  expect(both!.renders).toBe(2);
  expect(both!.lastFrames[0]).toMatchObject({ reflection: true, reflectionDrawn: true, reflectionShared: false });
  expect(both!.lastFrames[1]).toMatchObject({ reflection: true, reflectionDrawn: false, reflectionShared: true });
  expect(leftAlone!.renders).toBe(2);
  expect(rightAlone!.renders).toBe(2);
  for (const alone of [leftAlone!, rightAlone!]) {
    const { worst, pixels } = worstFromAlone(dry!, both!, alone);
    expect(pixels).toBeGreaterThan(500);
    expect(worst).toBeLessThanOrEqual(1);
  }
});

// From below, past the critical angle, each absorbing pool mirrors the bed absorbed over the
// mirror's depth (issue 17): the pool sampling the other's mirror takes that depth with its image.
// Before, the shared image came without it, and that pool's mirrored bed was absorbed over the
// eye's path only (shown: the right pool's pixels 85 levels off their lone frame's).
it('on WebGPU, absorbing coplanar waters seen from below share the mirror with its depth: each looks as it does alone', () => {
  const { dry, both, leftAlone, rightAlone } = (result.severalWaters as unknown as { below: Record<string, WatersFrame> }).below;
  expect(both!.lastFrames.map((f) => [f.reflectionDrawn, f.reflectionShared, f.absorbed, f.underwater])).toEqual([[true, false, true, true], [false, true, true, false]]);
  // (the eye is under the left pool, whose underwater view absorbs all it sees directly: the
  // whole frame differs from the dry one there, so the right pool's own pixels are left out)
  for (const [alone, other] of [[leftAlone!, rightAlone!], [rightAlone!, undefined]] as const) {
    const { worst, pixels } = worstFromAlone(dry!, both!, alone, other);
    expect(pixels).toBeGreaterThan(2000);
    expect(worst).toBeLessThanOrEqual(1);
  }
});

it('on WebGPU, water at another height gets its own mirror', () => {
  const { heights } = result.severalWaters as unknown as Record<string, WatersFrame>;
  expect(heights!.renders).toBe(3);
  expect(heights!.lastFrames.map((f) => f.reflectionShared)).toEqual([false, false]);
});

it('a camera moved under the water between two renders of one animation frame gets the view from below (decided per render)', () => {
  const { moved, movedFrame, fresh } = result.sameFrame;
  let sum = 0;
  for (let k = 0; k < moved.length; k++) if (k % 4 !== 3) sum += Math.abs(moved[k]! - fresh[k]!);
  expect(movedFrame).toMatchObject({ reflection: true, reflectionDrawn: true });
  expect(sum / (moved.length * 0.75)).toBeLessThan(0.5);
});

it('waters one above another run their passes once each a frame, not inside each other\'s', () => {
  // the frame and one mirror per water (a water drawn inside another's pass draws with what it has)
  expect(result.sameFrame.calls).toEqual([4, 4]);
});

it("the setters and accessors check as the WebGL water's do, and three's reflector refuses what it cannot do", () => {
  const s = result.setters;
  expect(s.skipEmptyPasses).toBe('TypeError: WaterSystem: skipEmptyPasses belongs to the default pass policy; this one was replaced');
  expect(s.clipMode).toMatch(/^RangeError: WaterSystem: clipMode 'clipPlane' is not available on WebGPURenderer/);
  expect(s.level).toBe(6);
  expect(s.reflectorClipBias).toMatch(/^RangeError: WaterSystem: clipBias needs reflectionPass 'mirror'/);
  expect(s.reflectorLayers).toMatch(/^RangeError: WaterSystem: reflectionLayers needs reflectionPass 'mirror'/);
});

it("'reuse' draws the separate refraction in the frames the copy cannot serve: a transparent object beyond the surface, a target on the WebGL2 fallback", () => {
  const glass = result.reuseFallbacks['transparent beyond']!;
  expect(glass.lastFrame).toMatchObject({ refraction: true, reusedOpaque: false });
  // the magenta box seen through the water (the copy, taken before three draws it, had only the bed)
  const [r, g, b] = glass.pixel;
  expect(r! - g!).toBeGreaterThan(60);
  expect(b! - g!).toBeGreaterThan(60);
  const target = result.reuseFallbacks['fallback into a target']!;
  expect(target.lastFrame).toMatchObject({ refraction: true, reusedOpaque: false });
  // the green box under the water refracted (the empty copy refracted nothing)
  expect(target.greenPixels).toBeGreaterThan(20);
});

/** Mean and largest channel difference between one view drawn alone and its half of the split frame. */
function halfDifference(split: SplitScreen, half: number): { mean: number; max: number } {
  const size = result.size;
  let [sum, max] = [0, 0];
  for (let row = 0; row < size; row++) {
    for (let column = 0; column < size; column++) {
      for (let c = 0; c < 3; c++) {
        const d = Math.abs(split.alone[half]![(row * size + column) * 4 + c]! - split.split[(row * 2 * size + half * size + column) * 4 + c]!);
        sum += d;
        max = Math.max(max, d);
      }
    }
  }
  return { mean: sum / (size * size * 3), max };
}

it.each(BACKENDS)('on %s, each view of a split screen is drawn as it is alone (passes sized to the view, lookups in its coordinates)', (backend) => {
  // rippled water by 'reuse' and by 'separate', and the reflection found on screen; on the WebGPU
  // backend in a target twice the canvas's width, on the fallback in the canvas's viewports
  const splits = result.splitScreens.filter((s) => s.backend === backend);
  expect(splits.map((s) => [s.lastFrame.reflection, s.lastFrame.reusedOpaque, s.lastFrame.screenSpaceReflection])).toEqual([[true, true, false], [true, false, false], [true, true, true], [true, true, false]]);
  // measured: identical, both halves, every case (the mirror looked up in screen coordinates was 64–83 levels off);
  // but three's reflector() sizes its target to the drawing buffer, twice the view's width on the
  // fallback's canvas, so there its image is resampled: within 0.08 levels mean (max 33, at edges)
  const apart = splits.flatMap((split) => [0, 1].map((half) => ({ view: `${split.options}, half ${half}`, ...halfDifference(split, half) })));
  const resampled = (view: string) => backend === 'WebGL2 fallback' && view.includes('"reflector"');
  expect(apart.filter((a) => (resampled(a.view) ? a.mean > 0.25 : a.max > 1))).toEqual([]);
});

it.each(BACKENDS)('on %s, cameras an app drops give up their pass targets once 60 frames undrawn', (backend) => {
  for (const c of result.cameras.filter((k) => k.backend === backend)) {
    // a mirror target per camera in use ('separate': and a refraction target); none kept for the dropped ones
    expect([c.refraction, c.crowded - c.steady]).toEqual([c.refraction, c.refraction === 'separate' ? 40 : 20]);
    expect([c.refraction, c.after]).toEqual([c.refraction, c.steady]);
    expect(c.lastFrame.reflectionDrawn).toBe(true);
  }
});

it.each(CASES)('on %s (%s refraction, %s), dispose() frees what the water made, and nothing grows per frame', (backend, refraction, pass) => {
  const { memoryBefore: before, memoryWith: drawing, memoryLater: later, memoryAfter: after } = frame(backend, refraction, pass);
  // the water's geometry, programs, its reflection's target and the copies of the opaque pass
  expect(drawing!.textures).toBeGreaterThan(before!.textures!);
  expect(drawing!.renderTargets).toBeGreaterThan(before!.renderTargets!);
  expect(later).toEqual(drawing);
  for (const key of ['geometries', 'attributes', 'indexAttributes', 'programs', 'renderTargets', 'textures', 'texturesSize']) expect([key, after![key]]).toEqual([key, before![key]]);
  // three keeps the bindings it made to draw the scene's own objects from the mirrored camera
  // (its RenderObject cache, one uniform buffer per object drawn there) until those objects are disposed
  expect(after!.uniformBuffers! - before!.uniformBuffers!).toBeLessThanOrEqual(4);
});

it('bad options get the WebGL WaterSystem\'s errors, and the options the WebGPU path lacks say so', () => {
  expect(result.errors.length).toBeGreaterThan(15);
  for (const { options, webgl, webgpu } of result.errors) expect([options, webgpu]).toEqual([options, webgl]);
  expect(result.errors.every((e) => e.webgl !== 'no error')).toBe(true);
  expect(result.unsupported).toEqual([
    "RangeError: WaterSystem: clipMode 'clipPlane' is not available on WebGPURenderer: its reflection clips with an oblique near plane ('oblique', the default)",
  ]);
});

it('a water drawn by the other kind of renderer says which import that renderer needs', () => {
  expect(result.wrongRenderer).toEqual({
    webglWaterOnWebGPU: 'TypeError: WaterSystem from @shoal/three is drawn by WebGLRenderer: for WebGPURenderer, import WaterSystem from @shoal/three/webgpu',
    webgpuWaterOnWebGL: 'TypeError: WaterSystem from @shoal/three/webgpu is drawn by WebGPURenderer: for WebGLRenderer, import WaterSystem from @shoal/three',
  });
});

it('the WebGPU path\'s own option, and its setters, name what they accept', () => {
  // the WebGL path has no such option; the WebGPU path names the choices
  for (const { webgl } of result.webgpuOnly) expect(webgl).toMatch(/^TypeError: WaterSystem: unknown option 'reflectionPass'/);
  expect(result.webgpuOnly.map((e) => e.webgpu)).toEqual([
    "RangeError: WaterSystem: reflectionPass must be one of 'mirror', 'reflector', got \"cubemap\"",
    "TypeError: WaterSystem: reflectionPass must be one of 'mirror', 'reflector', got 1",
  ]);
  expect(result.setterErrors).toEqual(['RangeError: WaterSystem: clipBias must be a finite number in [0, 1000], got -1']);
});

const mirror = (backend: string): Mirror => result.mirror.find((m) => m.backend === backend)!;

it.each(BACKENDS)('on %s, Shoal\'s mirror leaves out what lies wholly below the plane (draw counts)', (backend) => {
  const { counts } = mirror(backend);
  const calls = (label: string) => counts[label]!.reflectionDrawCalls as number;
  expect(counts.scene!.reflectionDrawn).toBe(true);
  // five boxes below the water add no draw call to the reflection; one above adds one
  expect(calls('five boxes below')).toBe(calls('scene'));
  expect(calls('one box above')).toBe(calls('scene') + 1);
  // with the eye on the plane the oblique near plane has no room: the mirror leaves them out itself
  // (the box and the bed below the water, and the five boxes)
  expect(counts['eye on the plane']!.reflectionCulled).toBe(7);
  expect(calls('eye on the plane')).toBeGreaterThan(0);
});

const maxDifference = (a: number[], b: number[]): number => {
  let worst = 0;
  for (let k = 0; k < a.length; k++) if (k % 4 !== 3) worst = Math.max(worst, Math.abs(a[k]! - b[k]!));
  return worst;
};

it('the mirror\'s narrowed frustum draws fewer texels and leaves the visible reflection unchanged', () => {
  const { tight, whole } = mirror('WebGPU').images;
  expect(whole!.lastFrame.reflectionTexels).toBe((result.size / 2) ** 2);
  expect(tight!.lastFrame.reflectionTexels as unknown as number).toBeLessThan(0.8 * (result.size / 2) ** 2);
  expect(maxDifference(tight!.pixels, whole!.pixels)).toBeLessThanOrEqual(1);
  expect(redCentroid({ pixels: tight!.pixels } as Frame, 45)[2]).toBeGreaterThan(20);
});

it('reflectionLayers leaves a layer out of the mirror, and only there', () => {
  const { ballOnLayer1: shown, layer1LeftOut: hidden } = mirror('WebGPU').images;
  const reflected = (d: Drawn) => redCentroid({ pixels: d.pixels } as Frame, 45)[2];
  const seen = (d: Drawn) => {
    let n = 0;
    for (let k = 0; k < 45 * result.size * 4; k += 4) if (d.pixels[k]! > d.pixels[k + 1]! + 40 && d.pixels[k]! > d.pixels[k + 2]! + 40) n++;
    return n;
  };
  expect(reflected(shown!)).toBeGreaterThan(20);
  expect(reflected(hidden!)).toBe(0);
  expect(seen(hidden!)).toBe(seen(shown!));
  expect(seen(shown!)).toBeGreaterThan(20);
});

// Bounds per view, from what was measured at 128² (mean levels, share of channels more than 8 off),
// WebGPU / fallback: default 0.04 / 0.03, 0.07% / 0.002%; stretched 0.01 / 0.03; topDown 0.06 /
// 0.11, 0.02%; underwater 0.12 / 0.13, none; caustics (below) 0.0014 / 0.006, none; grazing 0.77 /
// 0.15, 0.84% / none: its near glints (a Phong lobe of exponent 200, on normals filtered by the
// pixel footprint) are the steepest function drawn. Before the ripples' offset had its y turned to WebGPU's image coordinates, topDown was
// 0.33 and underwater 0.77 (the distortion ran the other way); before the second, downward
// reflector, the underwater view was 80 levels off (it reflected the sky). 'stretched': the default
// view with the terrain scaled (1.6, 1, 0.7); its normals through the model matrix instead of the
// normal matrix put it at 1.02 levels mean (tried).
const LAKE_BOUNDS: Record<string, [number, number]> = { default: [0.25, 0.003], absorbingBelow: [0.25, 0.003], caustics: [0.05, 0.0005], causticsMoved: [0.05, 0.0005], stretched: [0.25, 0.003], absorbing: [0.25, 0.003], topDown: [0.3, 0.003], underwater: [0.4, 0.003], grazing: [1.2, 0.02] };
const LAKE_CASES = Object.keys(LAKE_BOUNDS).flatMap((view) => [['WebGPU', 'webgpu', view], ['WebGL2 fallback', 'fallback', view]] as const);
it.each(LAKE_CASES)('on %s, the lake (water, terrain and sky) matches the WebGL lake on the same camera (%s, %s view)', (_backend, key, view) => {
  const { webgl } = result.lakes[view]!;
  const { mean, off } = channelDifference(result.lakes[view]![key], webgl, 8);
  const [meanBound, offBound] = LAKE_BOUNDS[view]!;
  expect(mean).toBeLessThan(meanBound);
  expect(off).toBeLessThan(offBound);
});

// The underwater view (issue 17): under the water looking down the bank, absorbing, the bed is
// seen directly through the water. WebGPU and its fallback are 0.023 and 0.12 levels from the
// WebGL water's (checked with the rest, against LAKE_BOUNDS.absorbingBelow), whose underwater pass
// is tested against the law over each pixel's path (tests/three/underwater.test.ts). The same lake
// with no absorption at all (the bed and the surface as if in air) is 16.8 levels from all three.
it('under the water, the bed seen directly is absorbed on WebGPU as on WebGL: as in air it would be far off', () => {
  const { webgl, webgpu, fallback, inAir } = result.lakes.absorbingBelow!;
  const meanDifference = (a: number[], b: number[]) => channelDifference(a, b).mean;
  for (const drawn of [webgl, webgpu, fallback]) expect(meanDifference(drawn, inAir!)).toBeGreaterThan(40 * LAKE_BOUNDS.absorbingBelow![0]);
});

// The underwater view is drawn only for an eye in the water: from above the triangle is never
// drawn (three would build its pipeline for each absorbing water: on SwiftShader that slowed this
// page past its wait), nor in a render with an override material, nor without absorption; a ray
// through its own plane never meets it, and it adds nothing to the water's bounds. With
// sortObjects off, three draws in the scene's order: the view is added before the surface, or it
// would cover it.
it('on WebGPU, the underwater view is drawn only for an eye under the absorbing water, and never in an override pass', () => {
  const { above, below, overridden, clear, hits, unsortedOff, bounds, belowPixels } = result.underwaterDraws;
  expect(below).toEqual({ draws: 2, underwater: true });
  expect(above).toEqual({ draws: 0, underwater: false });
  expect(overridden).toEqual({ draws: 0, underwater: false });
  expect(clear).toEqual({ draws: 0, underwater: false });
  expect(hits).toBe(0);
  // the water's bounds are its surface's; unsorted, the surface still draws after the view
  expect(bounds).toBe(true);
  expect(belowPixels).toBe(32 * 32 * 4);
  expect(unsortedOff).toBeLessThanOrEqual(1);
});

// The WebGL water's underwater view on a tone-mapped sRGB canvas, as most apps draw: the pass
// undoes the canvas copy's encoding and curve, absorbs, and three applies them again. Expected:
// the same lake drawn linear into a half-float target, carried to the canvas by three's own tone
// mapping and encoding. Measured: 0.096 levels mean with ACES and with no curve, at most 1 level
// off anywhere (the canvas copy is 8-bit); the same canvas with the view hidden (the bed as if in
// air) is 16.0 (ACES) and 13.4 levels off.
it.each(['aces', 'none'] as const)('on WebGL, under the water, the underwater view on a tone-mapped sRGB canvas (%s) is the linear frame tone-mapped and encoded', (curve) => {
  const { canvas, expected, inAir, underwater } = result.underwaterCanvases[curve];
  expect(underwater).toEqual([true, true]);
  const compare = (a: number[], b: number[]) => channelDifference(a, b, 4);
  const found = compare(canvas, expected);
  expect(found.mean).toBeLessThan(0.3);
  expect(found.worst).toBeLessThanOrEqual(3);
  expect(compare(inAir, expected).mean).toBeGreaterThan(10 * 0.3);
});

// Caustics on the WebGPU terrain (issue 17): the lake from above with rough ripples (normal
// strength 0.48, the bench's rough water) and the water hidden, so the bed is seen directly. They
// move the bed by 0.75 levels mean (0.7% of channels by more than 4) from the even light of strength
// 0, on every path; WebGPU and its fallback are 0.0014 and 0.006 levels from the WebGL terrain's,
// whose caustics are tested against the sun's rays traced forward (tests/shaders/caustics.test.ts)
// and for the light they conserve (tests/three/caustics.test.ts). The lake's view of them is
// checked with the rest, against LAKE_BOUNDS.caustics; and again with the water moved by (3, −2)
// and turned 30°, a light in the scene (the terrain shaded through its lighting model): 0.0014 and
// 0.006 levels from WebGL's, where the unmoved pattern is 0.93 off (the plane's frame transposed
// in the port fails it, shown).
it('caustics on the WebGPU terrain move its bed from even light as much as the WebGL terrain\'s do', () => {
  const { webgl, webgpu, fallback } = result.lakes.caustics!;
  const meanDifference = (a: number[], b: number[]) => channelDifference(a, b).mean;
  const moved = meanDifference(webgl, result.evenBed);
  expect(moved).toBeGreaterThan(0.5);
  for (const drawn of [webgpu, fallback]) {
    expect(Math.abs(meanDifference(drawn, result.evenBed) - moved)).toBeLessThan(0.05 * moved);
    expect(meanDifference(drawn, webgl)).toBeLessThan(0.05 * moved);
  }
});

it.each(PASSES)("with reflectionUpdate 'onChange' (%s), the reflection is drawn again after a moved object, a moved camera and invalidate(), never on the clock alone", (pass) => {
  expect(result.onChange[pass]).toEqual([
    ['first frame', true],
    ['nothing changed', false],
    ['the ripple clock advanced', false],
    ['the ball moved', true],
    ['nothing changed again', false],
    ['invalidate()', true],
    ['the camera moved', true],
  ]);
});

it.each(['reuse', 'absorbing'] as const)("with reflectionUpdate 'onChange' (%s), the copies of the opaque pass are kept, none taken, while nothing they show changed, and a kept copy's frame is the copied one's", (kind) => {
  const { kept, keptAgainstFirst, keptAgainstCopied } = result.onChangeCopies[kind];
  // [step, lastFrame.opaqueCopyKept, copies taken in that render]: 'reuse' copies the colour;
  // absorbing, its depth too (and a render that copies takes each copy once or more)
  expect(kept.map(([label, k, n]) => [label, k, n > 0])).toEqual([
    ['first frame', false, true],
    ['nothing changed', true, false],
    ['the ripple clock advanced', true, false],
    ['the ball moved', false, true],
    ['nothing changed again', true, false],
    ['invalidate()', false, true],
    ['the camera moved', false, true],
  ]);
  // measured: 0 and 0 (8-bit levels): a kept copy is the same image
  expect(keptAgainstFirst).toBeLessThanOrEqual(1);
  expect(keptAgainstCopied).toBeLessThanOrEqual(1);
});

it('with only the sky above the water, no reflection is drawn and the analytic sky looks as the drawn one', () => {
  const { skipped, drawn } = result.policy;
  expect(skipped.lastFrame).toMatchObject({ reflection: false, reflectionDrawn: false });
  expect(drawn.lastFrame).toMatchObject({ reflection: true, reflectionDrawn: true });
  let sum = 0;
  for (let k = 0; k < skipped.pixels.length; k++) if (k % 4 !== 3) sum += Math.abs(skipped.pixels[k]! - drawn.pixels[k]!);
  // measured: the shaded sky and the drawn sky's reflection agree within 0.01 levels mean (at most 1)
  expect(sum / (skipped.pixels.length * 0.75)).toBeLessThan(0.25);
});

it('under a plain background colour with nothing above, the water reflects that colour', () => {
  const { flat } = result.policy;
  expect(flat.lastFrame).toMatchObject({ reflection: false, reflectionDrawn: false });
  // the lowest row (nearly straight down: the reflectance is about 2%) and the horizon's (nearly 100%): red from the background
  const row = (y: number) => flat.pixels.slice(y * result.size * 4, y * result.size * 4 + 4);
  const [r, g, b] = row(Math.round(result.size * 0.5));
  expect(r).toBeGreaterThan(g! + 40);
  expect(r).toBeGreaterThan(b! + 40);
});

it('rebuilding the shading (the octaves, twenty times) keeps one copy of the opaque pass', () => {
  expect(result.policy.texturesAfter).toBe(result.policy.texturesBefore);
});

describe('Beer–Lambert absorption on WebGPURenderer (issue 17), against the law computed here', () => {
  // as tests/three/absorption.test.ts for WebGL: a white ramp bed 0.2 + 0.25 (x + 20) below flat,
  // still water, seen straight down; each pixel is (1 − F) exp(−σ d) of the bed's light
  const W = 96;
  const HALF = 16;
  const SIGMA = [0.1, 0.3, 0.6];
  const encode = (v: number) => (v <= 0.0031308 ? 12.92 * v : 1.055 * v ** (1 / 2.4) - 0.055);
  const decode = (v: number) => { const s = v / 255; return s <= 0.04045 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4; };
  // the exact Fresnel reflectance at normal incidence, 1 → 1.333
  const F = ((1.333 - 1) / (1.333 + 1)) ** 2;
  // each refraction, and the separate pass at half the view's size (its depth filtered as the colour is)
  const cases = BACKENDS.flatMap((backend) => ['reuse', 'separate', 'separate half'].map((refraction) => [backend, refraction] as const));

  it.each(cases)('%s, %s refraction: each pixel over the ramp is exp(−σ·d) of the bed\'s light, through 1 − F', (backend, refraction) => {
    const frames = result.absorption.find((a) => a.backend === backend)!;
    const { pixels, lastFrame } = frames.ramps[refraction]!;
    // (with the mirror drawing too: a box above the water, away from the row compared)
    expect(lastFrame).toMatchObject({ absorbed: true, refraction: refraction !== 'reuse', reusedOpaque: refraction === 'reuse', reflectionDrawn: true });
    const row = W >> 1;
    let worst = 0;
    for (let column = 4; column < W - 4; column++) {
      const x = -HALF + (2 * HALF * (column + 0.5)) / W;
      const depth = 0.2 + 0.25 * (x + 20);
      for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(pixels[(row * W + column) * 4 + c]! - 255 * encode((1 - F) * Math.exp(-SIGMA[c]! * depth))));
    }
    // two 8-bit roundings (the copy's or the half-float target's, and the output's) and the depth's precision
    expect(worst).toBeLessThanOrEqual(1.5);
  });

  // At half size with the bed rising out of the water at x = −8: the pass's texels at the shore
  // hold nothing, whose far plane and clear colour made a ring of deep water there; read over
  // the texels that hold a bed (their centres within a texel of the pixel's), each pixel lies
  // between its own depth's colour and that of the water a texel further out (as
  // tests/three/absorption.test.ts for WebGL)
  it.each(BACKENDS)('%s, separate refraction at half size: no ring of deep water where the bed leaves the water', (backend) => {
    const { pixels, lastFrame } = result.absorption.find((a) => a.backend === backend)!.ramps['separate half shore']!;
    expect(lastFrame).toMatchObject({ absorbed: true, refraction: true });
    const { worst, compared } = absorptionShoreMiss(pixels, W, HALF, SIGMA, 1 - F);
    expect(compared).toBe(204);
    expect(worst).toBeLessThanOrEqual(0);
  });

  // Slanted, in perspective (ABSORPTION_VIEW): the path is the straight ray's from the surface to
  // the ramp (flat water: the lookup is the pixel behind), the reflectance the exact Fresnel at the
  // ray's angle; where the reflected ray could meet the box above, the pixel is left out
  const slantedCases = BACKENDS.flatMap((backend) => ['reuse', 'separate'].map((refraction) => [backend, refraction] as const));
  const tintedCases = slantedCases.flatMap(([backend, refraction]) => [[backend, refraction, 'black'], [backend, refraction, 'tinted']] as const);
  it.each(tintedCases)('%s, %s refraction, slanted in perspective, %s water: each pixel is (1 − F(θ)) mix(water colour, bed, (1 − opacity) exp(−σ·L)) over the straight path L to the ramp', (backend, refraction, water) => {
    const { pixels, lastFrame } = result.absorption.find((a) => a.backend === backend)!.ramps[`${refraction}${water === 'tinted' ? ' tinted' : ''} perspective`]!;
    // the water's colour in linear light (three decodes the sRGB hex), and the share the path leaves
    const colour = water === 'tinted' ? new THREE.Color(ABSORPTION_TINT.waterColor) : new THREE.Color(0x000000);
    const kept = water === 'tinted' ? 1 - ABSORPTION_TINT.waterOpacity : 1;
    expect(lastFrame).toMatchObject({ absorbed: true, reusedOpaque: refraction === 'reuse', reflectionDrawn: true });
    const camera = new THREE.PerspectiveCamera(ABSORPTION_VIEW.fov, 1, ABSORPTION_VIEW.near, ABSORPTION_VIEW.far);
    camera.position.set(...ABSORPTION_VIEW.position);
    camera.lookAt(...ABSORPTION_VIEW.target);
    camera.updateMatrixWorld();
    const box = new THREE.Box3(new THREE.Vector3(-1.5, 0.5, -13.5), new THREE.Vector3(1.5, 3.5, -10.5));
    const fresnel = (cosI: number) => {
      const cosT = Math.sqrt(1 - (1 - cosI * cosI) / 1.333 ** 2);
      const rs = (cosI - 1.333 * cosT) / (cosI + 1.333 * cosT);
      const rp = (cosT - 1.333 * cosI) / (cosT + 1.333 * cosI);
      return 0.5 * (rs * rs + rp * rp);
    };
    let [worst, compared, longest] = [0, 0, 0];
    for (let row = 2; row < W - 2; row++) {
      for (let column = 2; column < W - 2; column++) {
        const d = new THREE.Vector3(((column + 0.5) / W) * 2 - 1, 1 - ((row + 0.5) / W) * 2, 0.5).unproject(camera).sub(camera.position).normalize();
        if (d.y >= 0) continue;
        const p = camera.position.clone().addScaledVector(d, -camera.position.y / d.y);
        // the bed y = −0.25 x − 5.2 met along the straight ray
        const L = (-0.25 * p.x - 5.2) / (d.y + 0.25 * d.x);
        const bed = p.clone().addScaledVector(d, L);
        if (Math.abs(p.x) > 19 || Math.abs(p.z) > 19 || Math.abs(bed.x) > 19 || Math.abs(bed.z) > 19) continue;
        if (new THREE.Ray(p, d.clone().setY(-d.y)).intersectsBox(box)) continue;
        const transmitted = 1 - fresnel(-d.y);
        for (let c = 0; c < 3; c++) {
          const through = kept * Math.exp(-SIGMA[c]! * L);
          const scattered = [colour.r, colour.g, colour.b][c]!;
          worst = Math.max(worst, Math.abs(pixels[(row * W + column) * 4 + c]! - 255 * encode(transmitted * (scattered * (1 - through) + through))));
        }
        compared++;
        longest = Math.max(longest, L);
      }
    }
    expect(compared).toBeGreaterThan(3000);
    expect(longest).toBeGreaterThan(4);
    // as straight down: two 8-bit roundings and the depth's precision (measured: 'reuse' 0.81, 'separate' 1.30)
    expect(worst).toBeLessThanOrEqual(1.5);
  });

  // From below, the surface reflects the water's own side, where nothing stands (no mirror drawn):
  // the clear water reflects the background there (white, as the transmitted sky), the absorbing
  // one deep water (its colour, black here). So the absorbing pixel is the transmitted share,
  // 1 − F(θ), of the sky dimmed over the eye's path, against the clear pixel's whole white.
  /** The exact Fresnel reflectance of the surface seen from below at `cosWater`, the ray's cosine to the normal in the water (inside Snell's window). */
  const reflectanceBelow = (cosWater: number): number => {
    const cosAir = Math.sqrt(1 - 1.333 ** 2 * (1 - cosWater * cosWater));
    const rs = (1.333 * cosWater - cosAir) / (1.333 * cosWater + cosAir);
    const rp = (cosWater - 1.333 * cosAir) / (cosWater + 1.333 * cosAir);
    return 0.5 * (rs * rs + rp * rp);
  };

  it.each(BACKENDS)('%s: from below, all the surface shows is dimmed by exp(−σ L) over the eye\'s 3 units of water', (backend) => {
    const { below } = result.absorption.find((a) => a.backend === backend)!;
    expect([below.clear!.lastFrame.absorbed, below.absorbed!.lastFrame.absorbed]).toEqual([false, true]);
    expect(below.absorbed!.lastFrame).toMatchObject({ reflection: false });
    const k = ((W >> 1) * W + (W >> 1)) * 4;
    for (let c = 0; c < 3; c++) {
      const ratio = decode(below.absorbed!.pixels[k + c]!) / decode(below.clear!.pixels[k + c]!);
      // 8-bit sRGB: half a level of the absorbed pixel (levels 221, 169, 112) is 0.5%, 0.7% and
      // 1.1% in linear light: bounds 1.2% and, for blue, 1.6% (measured 0.37%, 0.38%, 0.06% on
      // both backends); F₀ left out (the sky reflected, as before) is 2.4%, 2.4% and 2.0% off
      expect(Math.abs(ratio / ((1 - reflectanceBelow(1)) * Math.exp(-3 * SIGMA[c]!)) - 1)).toBeLessThan(c === 2 ? 0.016 : 0.012);
    }
  });

  // In perspective each pixel's ray meets the surface after its own slant path, 3 / cos θ: the
  // sky through it is dimmed by exp(−σ · 3 / cos θ), its transmitted share 1 − F(θ) (as above).
  // Bound 3% as the orthographic check's (8-bit rounding of the dimmest); the vertical 3 units
  // for every ray fail it by 40% at the corners (shown), and the reflected share taken as the
  // sky's (as before deep water was reflected) by 5.9%.
  it.each(BACKENDS)('%s: from below in perspective, each pixel is dimmed by exp(−σ L) over its own slant path L to the surface', (backend) => {
    const { below } = result.absorption.find((a) => a.backend === backend)!;
    const [clear, absorbed] = [below['clear perspective']!.pixels, below['absorbed perspective']!.pixels];
    const tanHalf = Math.tan((BELOW_FOV / 2) * Math.PI / 180);
    let checked = 0;
    let worst = 0;
    for (let y = 0; y < W; y++) {
      for (let x = 0; x < W; x++) {
        // the ray through the pixel's centre (rows top-down), its length per unit of height
        const [u, v] = [((x + 0.5) / W * 2 - 1) * tanHalf, (1 - (y + 0.5) / W * 2) * tanHalf];
        const path = 3 * Math.sqrt(1 + u * u + v * v);
        const transmitted = 1 - reflectanceBelow(3 / path);
        for (let c = 0; c < 3; c++) {
          const k = (y * W + x) * 4 + c;
          if (clear[k]! < 64) continue;
          const ratio = decode(absorbed[k]!) / decode(clear[k]!);
          worst = Math.max(worst, Math.abs(ratio / (transmitted * Math.exp(-path * SIGMA[c]!)) - 1));
          checked++;
        }
      }
    }
    expect(checked).toBeGreaterThan(0.9 * W * W * 3);
    expect(worst).toBeLessThan(0.03);
  });

  // Past the critical angle the surface seen from below mirrors the water's own side; with nothing
  // there no mirror is drawn, and what it mirrors is deep water: the water's colour (black here),
  // as the drawn mirror gives where it shows nothing. Before, the sky along the reflected ray (the
  // white background, dimmed by the eye's path) was taken there: 144 levels and more off (shown).
  it.each(BACKENDS.flatMap((backend) => [[backend, 'skipped'], [backend, 'drawn anyway']] as const))('%s: from below with nothing under the water, the surface past the critical angle mirrors deep water (mirror %s)', (backend, mirror) => {
    const { below } = result.absorption.find((a) => a.backend === backend)!;
    const slanted = below[mirror === 'skipped' ? 'absorbed slanted' : 'absorbed slanted drawn']!;
    expect(slanted.lastFrame).toMatchObject({ reflection: mirror !== 'skipped', absorbed: true });
    const camera = new THREE.PerspectiveCamera(BELOW_FOV, 1, 0.1, 100);
    const up = (BELOW_SLANT.elevation * Math.PI) / 180;
    camera.position.set(0, -BELOW_SLANT.depth, 0);
    camera.lookAt(0, -BELOW_SLANT.depth + Math.sin(up), -Math.cos(up));
    camera.updateMatrixWorld();
    const critical = Math.sqrt(1 - 1 / (1.333 * 1.333)); // the ray's cosine to the vertical where reflection becomes total
    let mirrored = 0;
    let worst = 0;
    for (let y = 0; y < W; y++) {
      for (let x = 0; x < W; x++) {
        const d = new THREE.Vector3(((x + 0.5) / W) * 2 - 1, 1 - ((y + 0.5) / W) * 2, 0.5).unproject(camera).sub(camera.position).normalize();
        // rays that meet the surface past the critical angle by a pixel's spread and more, inside
        // the water's square (40 wide) by a unit
        if (d.y <= 0 || d.y > critical - 0.04) continue;
        const met = camera.position.clone().addScaledVector(d, BELOW_SLANT.depth / d.y);
        if (Math.max(Math.abs(met.x), Math.abs(met.z)) > 19) continue;
        for (let c = 0; c < 3; c++) worst = Math.max(worst, slanted.pixels[(y * W + x) * 4 + c]!);
        mirrored++;
      }
    }
    expect(mirrored).toBeGreaterThan(0.2 * W * W);
    expect(worst).toBeLessThanOrEqual(1);
  });

  it.each(BACKENDS)('%s: the waters and the depth their refraction kept are freed', (backend) => {
    const { memoryBefore, memoryAfter } = result.absorption.find((a) => a.backend === backend)!;
    expect(memoryAfter).toEqual(memoryBefore);
  });
});

describe('the soft shoreline and its foam on WebGPURenderer (issue 17), against the fade computed here', () => {
  // as tests/three/shoreline.test.ts for WebGL: a bed y = 0.15 x rising out of flat, still water;
  // the depth each pixel sees through the water from the ramp's own equation, not a depth buffer
  const W = 96;
  const WIDTH = 0.6;
  const cameraAt = shoreCamera;
  const { surfacePoint, depthSeen, fadesOverWidth } = shoreRamp(W, WIDTH);
  const smoothstep = (x: number) => { const t = Math.min(1, Math.max(0, x / WIDTH)); return t * t * (3 - 2 * t); };
  const decode = (v: number) => { const s = v / 255; return s <= 0.04045 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4; };
  /** How far half an 8-bit sRGB level moves the linear value at level v. */
  const halfLevel = (v: number) => Math.abs(decode(Math.min(255, v + 0.5)) - decode(Math.max(0, v - 0.5))) / 2;
  const frames = (backend: string) => result.shorelines.find((s) => s.backend === backend)!.frames;
  // each refraction: the separate pass's depth, or the copy of the opaque pass's ('reuse')
  const cases = BACKENDS.flatMap((backend) => [[backend, 'separate'], [backend, 'reuse']] as const);

  it.each(cases)('%s, %s refraction: from 10 units, each pixel fades as smoothstep(0, width, depth) between the bare bed and the water', (backend, refraction) => {
    const camera = cameraAt(10);
    const f = frames(backend);
    const [bare, hard, soft] = ['bare', 'hard', 'soft'].map((name) => f[`10 ${refraction} ${name}`]!.pixels) as [number[], number[], number[]];
    expect(f[`10 ${refraction} soft`]!.lastFrame).toMatchObject({ softShore: true, ...(refraction === 'separate' ? { refraction: true } : { reusedOpaque: true }) });
    expect(f[`10 ${refraction} hard`]!.lastFrame).toMatchObject({ softShore: false });
    let worst = 0;
    let compared = 0;
    let fading = 0;
    for (let row = 2; row < W - 2; row++) {
      for (let column = 2; column < W - 2; column++) {
        const point = surfacePoint(camera, column, row);
        if (!point || point.x >= 0 || !fadesOverWidth(camera, column, row)) continue;
        const fade = smoothstep(depthSeen(camera, column, row));
        if (fade > 0 && fade < 1) fading++;
        const k = (row * W + column) * 4;
        for (let c = 0; c < 3; c++) {
          const expected = decode(bare[k + c]!) + (decode(hard[k + c]!) - decode(bare[k + c]!)) * fade;
          // each of the three images rounded to 8 bits, and the copy of the bare bed the fade mixes in once more
          const bound = halfLevel(soft[k + c]!) + 2 * halfLevel(bare[k + c]!) + halfLevel(hard[k + c]!) + 1e-4;
          const r = Math.abs(decode(soft[k + c]!) - expected) / bound;
          worst = Math.max(worst, r);
        }
        compared++;
      }
    }
    expect(compared).toBeGreaterThan(1000);
    expect(fading).toBeGreaterThan(20);
    expect(worst).toBeLessThan(1);
  });

  // each water is drawn from 10 (or 40) units first, then farther: a fresh water's first frames at
  // 320 units draw the same image (state kept from a nearer camera would show here)
  it.each(BACKENDS)('%s: a fresh water at 320 units draws what the water seen nearer first draws there', (backend) => {
    const f = frames(backend);
    const [fresh, reused] = [f['320 separate half soft, fresh']!, f['320 separate half soft']!];
    expect(fresh.lastFrame).toEqual(reused.lastFrame);
    expect(fresh.pixels.reduce((worst, value, k) => Math.max(worst, Math.abs(value - reused.pixels[k]!)), 0)).toBeLessThanOrEqual(1);
  });

  // and a separate pass at half the view's size, whose texels at the shore hold nothing: read as
  // deep water they left a ring a texel wide there (100% of the hard line's step, without the four
  // texels read). From 160 and 320 units the water wins the depth test over the land just above it
  // at the shore, and the full-size pass's texel, clipped away, read as deep (130% at 160 units and
  // 146% at 320 on WebGPU) until a texel beside a bank rising to the surface counted as land. With
  // the fade over at least eight pixels' change of depth, measured on both backends: 19–23% from
  // 40 units, 14–20% from 160, 9–17% from 320
  const farCases = BACKENDS.flatMap((backend) => [[backend, 'separate'], [backend, 'reuse'], [backend, 'separate half']] as const);
  it.each(farCases.flatMap(([backend, refraction]) => [[backend, refraction, 40], [backend, refraction, 160], [backend, refraction, 320]] as const))('%s, %s refraction: from %i units, no hard line: the largest step across the shore and the band is under 30%% of the hard line\'s', (backend, refraction, distance) => {
    const camera = cameraAt(distance);
    const f = frames(backend);
    const [hard, soft] = ['hard', 'soft'].map((name) => f[`${distance} ${refraction} ${name}`]!.pixels) as [number[], number[]];
    expect(f[`${distance} ${refraction} soft`]!.lastFrame).toMatchObject({ softShore: true, ...(refraction === 'reuse' ? { reusedOpaque: true } : { refraction: true }) });
    const { before, after } = shoreSteps(camera, W, hard.map(decode), soft.map(decode));
    expect(before).toBeGreaterThan(0.08);
    expect(after).toBeLessThan(0.3 * before);
  });

  it.each(cases)('%s, %s refraction: the foam lies in the band only, and brightens it in patches', (backend, refraction) => {
    const camera = cameraAt(10);
    const f = frames(backend);
    const [soft, foamy] = ['soft', 'foam'].map((name) => f[`10 ${refraction} ${name}`]!.pixels) as [number[], number[]];
    const luminance = (p: number[], k: number) => 0.2126 * decode(p[k]!) + 0.7152 * decode(p[k + 1]!) + 0.0722 * decode(p[k + 2]!);
    let [deepChanged, bandPixels, brighter, foamed] = [0, 0, 0, 0];
    for (let row = 2; row < W - 2; row++) {
      for (let column = 2; column < W - 2; column++) {
        const point = surfacePoint(camera, column, row);
        if (!point || point.x >= 0 || !fadesOverWidth(camera, column, row)) continue;
        const depth = depthSeen(camera, column, row);
        const k = (row * W + column) * 4;
        const added = luminance(foamy, k) - luminance(soft, k);
        if (depth > 1.2 * WIDTH) deepChanged = Math.max(deepChanged, Math.abs(added));
        if (depth >= 0.8 * WIDTH) continue;
        bandPixels++;
        brighter += added;
        if (added > 0.05) foamed++;
      }
    }
    expect(bandPixels).toBeGreaterThan(300);
    expect(deepChanged).toBe(0);
    expect(brighter / bandPixels).toBeGreaterThan(0.02);
    expect(foamed / bandPixels).toBeGreaterThan(0.1);
    expect(foamed / bandPixels).toBeLessThan(0.9);
  });
});
