import { spawnSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Browser, ConsoleMessage, Page } from 'playwright-core';
import { compareImages, readPNG, type RGBA8Image } from '@shoal/testkit';
import { launchChromium, serveFolder } from '../helpers/browser';
import { recordStability } from '../helpers/stability';

// The built demo in real Chromium (Debian's, SwiftShader WebGL2), served on 127.0.0.1.
const out = mkdtempSync(join(tmpdir(), 'shoal-demo-'));
let server: Awaited<ReturnType<typeof serveFolder>>;
let browser: Browser;
let page: Page;
const messages: string[] = [];

async function frames(): Promise<number> {
  return page.evaluate(() => (window as unknown as { shoalDemo?: { timer: { frames: number } } }).shoalDemo?.timer.frames ?? 0);
}
async function waitFrames(count: number): Promise<void> {
  const start = await frames();
  await page.waitForFunction((target) => ((window as unknown as { shoalDemo?: { timer: { frames: number } } }).shoalDemo?.timer.frames ?? 0) >= target, start + count, { timeout: 90_000, polling: 100 });
}
/** The canvas with the overlays (title, readout, panel) masked by a flat colour. */
async function canvasImage(): Promise<RGBA8Image> {
  const mask = [page.locator('#stats'), page.locator('#title'), page.locator('.lil-gui.lil-root')];
  return readPNG(await page.locator('canvas').screenshot({ mask, maskColor: '#ff00ff' }));
}

beforeAll(async () => {
  const built = spawnSync(process.execPath, ['node_modules/vite/bin/vite.js', 'build', '--config', 'examples/demo/vite.config.ts', '--outDir', out, '--logLevel', 'warn'], { encoding: 'utf8' });
  if (built.status !== 0) throw new Error(`vite build failed:\n${built.stdout}\n${built.stderr}`);
  server = await serveFolder(out);
  browser = await launchChromium();
  page = await browser.newPage({ viewport: { width: 480, height: 320 } });
  page.on('console', (message: ConsoleMessage) => {
    if (message.type() === 'error' || message.type() === 'warning') messages.push(`${message.type()}: ${message.text()}`);
  });
  page.on('pageerror', (error) => messages.push(`pageerror: ${error.message}`));
  await page.goto(server.url);
  await page.waitForFunction(() => (window as unknown as { shoalDemo?: unknown }).shoalDemo !== undefined, undefined, { timeout: 60_000 });
  await waitFrames(3);
}, 180_000);

afterAll(async () => {
  await browser?.close();
  await server?.close();
});

it('loads without console errors or warnings', () => {
  expect([...messages]).toEqual([]);
});

it('shows water and terrain, not a blank or single-colour frame (screenshot in test-output/)', async () => {
  const image = await canvasImage();
  mkdirSync('test-output', { recursive: true });
  writeFileSync('test-output/demo.png', await page.screenshot());
  let green = 0;
  let water = 0;
  const colours = new Set<number>();
  for (let i = 0; i < image.data.length; i += 4) {
    const [r, g, b] = [image.data[i]!, image.data[i + 1]!, image.data[i + 2]!];
    colours.add((r << 16) | (g << 8) | b);
    if (g > r * 1.2 && g > b * 1.2) green++; // grass
    // the lake's grey-blues and its (white-blue) glints, below the horizon, where no sky shows
    const row = Math.floor(i / 4 / image.width);
    if (row > 0.45 * image.height && b >= r && b >= g * 0.9) water++;
  }
  const pixels = image.width * image.height;
  expect(colours.size).toBeGreaterThan(1000);
  expect(green / pixels).toBeGreaterThan(0.15);
  expect(water / pixels).toBeGreaterThan(0.05);
});

it('changing the seed in the GUI changes the picture', async () => {
  // Freeze the ripples (speed 0) so that only the seed can change the frame: first show that two
  // frames without a change are identical, then that the seed changes it.
  await page.evaluate(() => {
    (window as unknown as { shoalDemo: { lake: { water: { material: { uniforms: { rippleSpeed: { value: number } } } } } } }).shoalDemo.lake.water.material.uniforms.rippleSpeed.value = 0;
  });
  await waitFrames(2);
  const before = await canvasImage();
  await waitFrames(2);
  expect(compareImages(before, await canvasImage(), { threshold: 0 }).mismatched).toBe(0);
  const seed = page.locator('.lil-gui .lil-controller', { has: page.locator('.lil-name', { hasText: /^seed$/ }) }).locator('input').last();
  await seed.fill('17');
  await seed.press('Enter');
  const value = await page.evaluate(() => (window as unknown as { shoalDemo: { lake: { terrain: { material: { uniforms: { seed: { value: number } } } } } } }).shoalDemo.lake.terrain.material.uniforms.seed.value);
  expect(value).toBe(17);
  await waitFrames(2);
  const after = await canvasImage();
  // the shoreline and banks move (measured: ~3% of all pixels at this size; the panel covers a third)
  expect(compareImages(before, after, { threshold: 0.1 }).ratio).toBeGreaterThan(0.01);
});

it('the fog toggle and the tone-mapping choice change the picture, and undo cleanly', async () => {
  type Demo = { shoalDemo: { lake: { scene: { fog: unknown }; water: { material: { uniforms: { rippleSpeed: { value: number } } } } }; renderer: { toneMapping: number } } };
  // frozen ripples: two frames without a change are identical
  await page.evaluate(() => void ((window as unknown as Demo).shoalDemo.lake.water.material.uniforms.rippleSpeed.value = 0));
  const controller = (name: string) => page.locator('.lil-gui .lil-controller', { has: page.locator('.lil-name', { hasText: new RegExp(`^${name}$`) }) });
  await waitFrames(2);
  const before = await canvasImage();
  await controller('fog').locator('input[type=checkbox]').check();
  expect(await page.evaluate(() => (window as unknown as Demo).shoalDemo.lake.scene.fog !== null)).toBe(true);
  await waitFrames(3);
  const fogged = await canvasImage();
  expect(compareImages(before, fogged, { threshold: 0.05 }).ratio).toBeGreaterThan(0.05);
  await controller('fog').locator('input[type=checkbox]').uncheck();
  await waitFrames(3);
  expect(compareImages(before, await canvasImage(), { threshold: 0 }).mismatched).toBe(0);
  await controller('tone mapping').locator('select').selectOption('AgX');
  expect(await page.evaluate(() => (window as unknown as Demo).shoalDemo.renderer.toneMapping)).not.toBe(0);
  await waitFrames(3);
  expect(compareImages(before, await canvasImage(), { threshold: 0.05 }).ratio).toBeGreaterThan(0.05);
  await controller('tone mapping').locator('select').selectOption('none');
  await waitFrames(3);
  expect(compareImages(before, await canvasImage(), { threshold: 0 }).mismatched).toBe(0);
  expect([...messages]).toEqual([]);
});

it("the water looks ('clear lake', 'murky pond': absorption, a soft shoreline, caustics) and the traced lookups change the picture, and undo cleanly", async () => {
  type Demo = { shoalDemo: { lake: { water: { lastFrame: { absorbed: boolean; traced: boolean; softShore: boolean }; material: { uniforms: { rippleSpeed: { value: number } } } } } } };
  await page.evaluate(() => void ((window as unknown as Demo).shoalDemo.lake.water.material.uniforms.rippleSpeed.value = 0));
  const controller = (name: string) => page.locator('.lil-gui .lil-controller', { has: page.locator('.lil-name', { hasText: new RegExp(`^${name}$`) }) });
  const lastFrame = () => page.evaluate(() => ({ ...(window as unknown as Demo).shoalDemo.lake.water.lastFrame }));
  await waitFrames(2);
  const before = await canvasImage();
  for (const look of ['clear lake', 'murky pond']) {
    await controller('water look').locator('select').selectOption(look);
    await waitFrames(3);
    expect(await lastFrame()).toMatchObject({ absorbed: true, softShore: true });
    // the water is about 6% of this frame: measured 5.1% ('clear lake') and 4.5% ('murky pond') of pixels changed
    expect(compareImages(before, await canvasImage(), { threshold: 0.01 }).ratio).toBeGreaterThan(0.01);
  }
  await controller('water look').locator('select').selectOption('default');
  await waitFrames(3);
  expect(await lastFrame()).toMatchObject({ absorbed: false, softShore: false });
  expect(compareImages(before, await canvasImage(), { threshold: 0 }).mismatched).toBe(0);
  // the shoreline alone: its slider, and back
  const width = controller('shoreline width').locator('input').last();
  await width.fill('1');
  await width.press('Enter');
  await waitFrames(3);
  expect((await lastFrame()).softShore).toBe(true);
  expect(compareImages(before, await canvasImage(), { threshold: 0.01 }).ratio).toBeGreaterThan(0.002);
  await width.fill('0');
  await width.press('Enter');
  await waitFrames(3);
  expect(compareImages(before, await canvasImage(), { threshold: 0 }).mismatched).toBe(0);
  // caustics on the bed, seen through clear water (the default's opacity all but hides the bed):
  // their slider, and back
  const opacity = controller('water opacity').locator('input').last();
  const opaque = await opacity.inputValue();
  await opacity.fill('0');
  await opacity.press('Enter');
  await waitFrames(3);
  const clear = await canvasImage();
  const caustics = controller('caustics').locator('input').last();
  await caustics.fill('1');
  await caustics.press('Enter');
  await waitFrames(3);
  // (faint through the water: a tenth of the sun's share of the bed's light, moved, at most a few
  // levels; 2.5% of the pixels change in headless-gl's view of the lake)
  expect(compareImages(clear, await canvasImage(), { threshold: 0 }).ratio).toBeGreaterThan(0.005);
  await caustics.fill('0');
  await caustics.press('Enter');
  await waitFrames(3);
  expect(compareImages(clear, await canvasImage(), { threshold: 0 }).mismatched).toBe(0);
  await opacity.fill(opaque);
  await opacity.press('Enter');
  await waitFrames(3);
  expect(compareImages(before, await canvasImage(), { threshold: 0 }).mismatched).toBe(0);
  await controller('lookups').locator('select').selectOption('traced');
  await waitFrames(3);
  expect((await lastFrame()).traced).toBe(true);
  // measured 2.1%
  expect(compareImages(before, await canvasImage(), { threshold: 0.01 }).ratio).toBeGreaterThan(0.01);
  await controller('lookups').locator('select').selectOption('offset');
  await waitFrames(3);
  expect(compareImages(before, await canvasImage(), { threshold: 0 }).mismatched).toBe(0);
  expect([...messages]).toEqual([]);
});

it('updates the frame-time readout', async () => {
  const first = await page.textContent('#stats');
  await waitFrames(3);
  await page.waitForTimeout(300);
  const second = await page.textContent('#stats');
  // the readout names the renderer first (the demo's renderer switch)
  expect(first).toMatch(/^WebGL2 · frame \d+\.\d ms/);
  expect(second).toMatch(/^WebGL2 · frame \d+\.\d ms/);
  expect(second).not.toBe(first);
});

it('follows a resize of the window', async () => {
  await page.setViewportSize({ width: 360, height: 300 });
  await waitFrames(2);
  const size = await page.evaluate(() => {
    const canvas = document.querySelector('canvas')!;
    return [canvas.width, canvas.height, window.devicePixelRatio];
  });
  expect(size).toEqual([360 * size[2]!, 300 * size[2]!, size[2]]);
});

it('recovers from a WebGL context loss (WEBGL_lose_context) and keeps rendering', async () => {
  await page.evaluate(() => (window as unknown as { shoalDemo: { renderer: { forceContextLoss(): void } } }).shoalDemo.renderer.forceContextLoss());
  await page.waitForFunction(() => (window as unknown as { shoalDemo: { renderer: { getContext(): WebGL2RenderingContext } } }).shoalDemo.renderer.getContext().isContextLost(), undefined, { timeout: 10_000 });
  await page.evaluate(() => (window as unknown as { shoalDemo: { renderer: { forceContextRestore(): void } } }).shoalDemo.renderer.forceContextRestore());
  await page.waitForFunction(() => !(window as unknown as { shoalDemo: { renderer: { getContext(): WebGL2RenderingContext } } }).shoalDemo.renderer.getContext().isContextLost(), undefined, { timeout: 10_000 });
  await waitFrames(3);
  const image = await canvasImage();
  const colours = new Set<number>();
  for (let i = 0; i < image.data.length; i += 4) colours.add((image.data[i]! << 16) | (image.data[i + 1]! << 8) | image.data[i + 2]!);
  expect(colours.size).toBeGreaterThan(1000);
  // three reports the loss itself as a console message; nothing may be thrown, nor any other error
  expect(messages.filter((m) => m.startsWith('pageerror') || (m.startsWith('error') && !/context lost/i.test(m)))).toEqual([]);
  recordStability({
    id: '12',
    case: 'WebGL context loss and restore in Chromium (the demo)',
    breaks: 'every GPU resource is gone: targets, programs, timer queries',
    naive: '—',
    shoal: 'three rebuilds its state on restore; the WaterSystem re-creates its targets on the next frame; the demo resets its timer queries',
    measured: `after restore: ${colours.size} distinct colours on the canvas, no page error`,
  });
});
