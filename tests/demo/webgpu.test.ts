// The demo's renderer switch, in Chromium with WebGPU (SwiftShader's adapter): ?renderer=webgpu
// runs the lake on WebGPURenderer through @shoal/three/webgpu, the panel switches between the two
// renderers through the URL, and a wrong name in the URL is an error that names the choices.
// This headless Chromium loses the WebGPU device of any page that presents to a canvas (three's
// WebGPURenderer alone, drawing one box, gets "A valid external Instance reference no longer
// exists" and "Instance dropped in popErrorScope": pages/bare-webgpu): the demo's console may say what that page's says, and nothing else.
import { spawnSync } from 'node:child_process';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Browser, Page } from 'playwright-core';
import { launchChromium, serveFolder } from '../helpers/browser';

const out = mkdtempSync(join(tmpdir(), 'shoal-demo-webgpu-'));
let server: Awaited<ReturnType<typeof serveFolder>>;
let bareServer: Awaited<ReturnType<typeof serveFolder>>;
let browser: Browser;
/** What the browser says on a page of three's WebGPURenderer alone (its device lost), once per line. */
let bareMessages: Set<string>;
/**
 * The lines of that device loss: which of them a page prints, and when, varies from run to run
 * (seen: the bare page printing only the first while the demo printed all three), so they are
 * matched by what they say; anything else in the demo's console is the demo's own.
 */
const DEVICE_LOST = /Instance dropped in popErrorScope|A valid external Instance reference no longer exists|WebGPU Device Lost/;
const demoOwn = (messages: string[]): string[] => messages.filter((m) => !bareMessages.has(m) && !DEVICE_LOST.test(m));

interface DemoState { kind: string; backend: string; frames: number; webgpuRenderer: boolean; waterUniforms: string[] }
const state = (page: Page): Promise<DemoState> =>
  page.evaluate(() => {
    const demo = (window as unknown as { shoalDemo: { renderer_kind: string; backend: string; timer: { frames: number }; renderer: { isWebGPURenderer?: boolean }; lake: { water: { material: { uniforms: object } } } } }).shoalDemo;
    return { kind: demo.renderer_kind, backend: demo.backend, frames: demo.timer.frames, webgpuRenderer: demo.renderer.isWebGPURenderer === true, waterUniforms: Object.keys(demo.lake.water.material.uniforms) };
  });

async function open(query: string): Promise<{ page: Page; messages: string[] }> {
  const page = await browser.newPage({ viewport: { width: 320, height: 240 } });
  const messages: string[] = [];
  page.on('console', (message) => {
    if (message.type() === 'error' || message.type() === 'warning') messages.push(`${message.type()}: ${message.text()}`);
  });
  page.on('pageerror', (error) => messages.push(`pageerror: ${error.message}`));
  await page.goto(`${server.url}${query}`);
  return { page, messages };
}

async function running(page: Page): Promise<DemoState> {
  await page.waitForFunction(() => ((window as unknown as { shoalDemo?: { timer: { frames: number } } }).shoalDemo?.timer.frames ?? 0) >= 3, undefined, { timeout: 120_000, polling: 100 });
  return state(page);
}

beforeAll(async () => {
  const built = spawnSync(process.execPath, ['node_modules/vite/bin/vite.js', 'build', '--config', 'examples/demo/vite.config.ts', '--outDir', out, '--logLevel', 'warn'], { encoding: 'utf8' });
  if (built.status !== 0) throw new Error(`vite build failed:\n${built.stdout}\n${built.stderr}`);
  server = await serveFolder(out);
  browser = await launchChromium(undefined, { webgpu: true });
  const bareOut = mkdtempSync(join(tmpdir(), 'shoal-bare-webgpu-'));
  const bare = spawnSync(process.execPath, ['node_modules/vite/bin/vite.js', 'build', '--config', 'tests/demo/pages/bare-webgpu/vite.config.ts', '--outDir', bareOut, '--logLevel', 'warn'], { encoding: 'utf8' });
  if (bare.status !== 0) throw new Error(`vite build failed:\n${bare.stdout}\n${bare.stderr}`);
  bareServer = await serveFolder(bareOut);
  const page = await browser.newPage({ viewport: { width: 320, height: 240 } });
  const messages: string[] = [];
  page.on('console', (message) => {
    if (message.type() === 'error' || message.type() === 'warning') messages.push(`${message.type()}: ${message.text()}`);
  });
  page.on('pageerror', (error) => messages.push(`pageerror: ${error.message}`));
  await page.goto(bareServer.url);
  await page.waitForFunction(() => ((window as unknown as { bareFrames?: number }).bareFrames ?? 0) >= 10, undefined, { timeout: 60_000 });
  await page.waitForTimeout(2000);
  bareMessages = new Set(messages);
  await page.close();
}, 180_000);

afterAll(async () => {
  await browser?.close();
  await server?.close();
  await bareServer?.close();
});

it('(the browser, not Shoal: three\'s WebGPURenderer alone loses its canvas\'s device here)', () => {
  expect([...bareMessages].join('\n')).toMatch(DEVICE_LOST);
});

it('?renderer=webgpu runs the lake on WebGPURenderer (its WebGPU backend), with no console errors of its own', async () => {
  const { page, messages } = await open('?renderer=webgpu');
  const demo = await running(page);
  expect(demo).toMatchObject({ kind: 'webgpu', backend: 'WebGPU', webgpuRenderer: true });
  // the panel's controls bind the same uniform names on both paths
  expect(demo.waterUniforms).toEqual(expect.arrayContaining(['rippleScale', 'rippleStrength', 'normalStrength', 'waterColor', 'waterOpacity']));
  await page.waitForTimeout(500);
  expect(await page.locator('#stats').textContent()).toMatch(/^WebGPU · frame [\d.]+ ms/);
  expect(demoOwn(messages)).toEqual([]);
  await page.close();
}, 180_000);

it('the panel switches renderers through the URL, and the choice is remembered there', async () => {
  const { page, messages } = await open('');
  expect(await running(page)).toMatchObject({ kind: 'webgl2', backend: 'WebGL2', webgpuRenderer: false });
  const rendererSelect = () => page.locator('.lil-gui select').filter({ has: page.locator('option', { hasText: 'WebGPU' }) });
  await Promise.all([page.waitForURL(/\?renderer=webgpu$/), rendererSelect().selectOption('WebGPU')]);
  expect(await running(page)).toMatchObject({ kind: 'webgpu', webgpuRenderer: true });
  await page.reload();
  expect(await running(page)).toMatchObject({ kind: 'webgpu' });
  await Promise.all([page.waitForURL((url) => url.search === ''), rendererSelect().selectOption('WebGL2')]);
  expect(await running(page)).toMatchObject({ kind: 'webgl2', webgpuRenderer: false });
  expect(demoOwn(messages)).toEqual([]);
  await page.close();
}, 240_000);

it('a renderer name it does not know is an error naming the choices', async () => {
  const { page, messages } = await open('?renderer=vulkan');
  await page.waitForFunction(() => document.getElementById('stats')?.textContent?.includes('?renderer'), undefined, { timeout: 60_000 });
  expect(await page.locator('#stats').textContent()).toBe("demo: ?renderer must be one of 'webgl2', 'webgpu', got 'vulkan'");
  expect(messages.join('\n')).toContain("?renderer must be one of 'webgl2', 'webgpu'");
  await page.close();
}, 120_000);
