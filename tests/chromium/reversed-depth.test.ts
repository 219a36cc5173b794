// three's reversed depth buffer (EXT_clip_control: depth 1 at near, 0 at far), drawn in Chromium
// (headless-gl lacks the extension): the water's passes, their oblique near planes built for it,
// draw the same frame as with the ordinary depth buffer, in both refraction modes, and the
// reflected ball lands where the mirror law puts it.
import { spawnSync } from 'node:child_process';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Browser } from 'playwright-core';
import { launchChromium, serveFolder } from '../helpers/browser';

interface Drawn { reversed: boolean; lastFrame: Record<string, unknown>; pixels: number[]; mirroredBox: [number, number] }
const SIZE = 96;
let frames: Array<{ refraction: string; plain: Drawn; reversed: Drawn }>;
let browser: Browser;
let server: Awaited<ReturnType<typeof serveFolder>>;

beforeAll(async () => {
  const out = mkdtempSync(join(tmpdir(), 'shoal-reversed-depth-'));
  const built = spawnSync(process.execPath, ['node_modules/vite/bin/vite.js', 'build', '--config', 'tests/chromium/pages/reversed-depth/vite.config.ts', '--outDir', out, '--logLevel', 'warn'], { encoding: 'utf8' });
  if (built.status !== 0) throw new Error(`vite build failed:\n${built.stdout}\n${built.stderr}`);
  server = await serveFolder(out);
  browser = await launchChromium();
  const page = await browser.newPage();
  const errors: string[] = [];
  page.on('pageerror', (error) => errors.push(error.message));
  page.on('console', (message) => {
    if (message.type() === 'error') errors.push(message.text());
  });
  await page.goto(server.url);
  await page.waitForFunction(() => (window as unknown as { shoalReversedDepth?: unknown }).shoalReversedDepth !== undefined, undefined, { timeout: 60_000 });
  frames = await page.evaluate(() => (window as unknown as { shoalReversedDepth: typeof frames }).shoalReversedDepth);
  expect(errors).toEqual([]);
}, 180_000);

afterAll(async () => {
  await browser?.close();
  await server?.close();
});

describe.each(['reuse', 'separate'])('%s refraction', (refraction) => {
  const frame = () => frames.find((f) => f.refraction === refraction)!;

  it('draws with a reversed depth buffer (Chromium has EXT_clip_control), the passes it needs included', () => {
    expect(frame().reversed.reversed).toBe(true);
    expect(frame().plain.reversed).toBe(false);
    expect(frame().reversed.lastFrame).toMatchObject({ reflection: true, reflectionDrawn: true, refraction: refraction === 'separate' });
  });

  it('draws the frame the ordinary depth buffer draws (within depth precision at the edges)', () => {
    const [a, b] = [frame().plain.pixels, frame().reversed.pixels];
    let off = 0;
    for (let k = 0; k < a.length; k++) if (Math.abs(a[k]! - b[k]!) > 2) off++;
    // an empty (clipped-away) reflection or refraction changes much of the water (measured with the
    // OpenGL oblique plane in reversed depth: 1.8% and 25% of the channels off)
    expect(off / (SIZE * SIZE * 4)).toBeLessThan(0.002);
  });

  it('puts the reflected red ball where the mirror law does', () => {
    const { pixels, mirroredBox } = frame().reversed;
    let [sx, sy, n] = [0, 0, 0];
    for (let y = 0; y < SIZE * 0.5; y++) {
      // the lower half of the image (rows bottom-up): the water, where only the reflection is red
      for (let x = 0; x < SIZE; x++) {
        const k = (y * SIZE + x) * 4;
        if (pixels[k]! > pixels[k + 1]! + 25 && pixels[k]! > pixels[k + 2]! + 25) {
          sx += x + 0.5;
          sy += y + 0.5;
          n++;
        }
      }
    }
    expect(n).toBeGreaterThan(10);
    expect(Math.hypot(sx / n - mirroredBox[0], sy / n - mirroredBox[1])).toBeLessThan(2.5);
  });
});
