// The WebGPU path's shading is generated from the GLSL chunks (packages/three/scripts/generate-tsl.mjs):
// every generated TSL function, run by WebGPURenderer on its WebGPU backend and on its WebGL2
// fallback, gives what its GLSL chunk gives under three's WebGLRenderer, on the same 4096 inputs
// per function, within float32 bounds (pages/chunk-equivalence). A chunk changed on one path
// alone fails it.
import { spawnSync } from 'node:child_process';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Browser } from 'playwright-core';
import { launchChromium, serveFolder } from '../helpers/browser';

interface Difference { name: string; backend: string; maxAbs: number; maxRelative: number; worstReference: number; worstGot: number; nanMismatches: number; peak: number }
interface Result { functions: string[]; generated: string[]; octaveCases: string[]; differences: Difference[]; screenSpaceHits: number; error?: string }
let result: Result;
let browser: Browser;
let server: Awaited<ReturnType<typeof serveFolder>>;

beforeAll(async () => {
  const out = mkdtempSync(join(tmpdir(), 'shoal-chunk-equivalence-'));
  const built = spawnSync(process.execPath, ['node_modules/vite/bin/vite.js', 'build', '--config', 'tests/chromium/pages/chunk-equivalence/vite.config.ts', '--outDir', out, '--logLevel', 'warn'], { encoding: 'utf8' });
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
  await page.waitForFunction(() => (window as unknown as { shoalChunkEquivalence?: unknown }).shoalChunkEquivalence !== undefined, undefined, { timeout: 240_000 });
  result = await page.evaluate(() => (window as unknown as { shoalChunkEquivalence: Result }).shoalChunkEquivalence);
  if (result.error) throw new Error(result.error);
  expect(errors).toEqual([]);
}, 300_000);

afterAll(async () => {
  await browser?.close();
  await server?.close();
});

it('runs on both of WebGPURenderer\'s backends', () => {
  expect(new Set(result.differences.map((d) => d.backend))).toEqual(new Set(['WebGPU', 'WebGL2 fallback']));
});

it('checks every generated function (the one with an out parameter through its caller)', () => {
  expect(result.functions.length).toBeGreaterThan(20);
  expect(result.generated.filter((name) => !result.functions.includes(name))).toEqual(['shoal_fbmGradFiltered']);
  // the terrain's fBm, the ripple normal and the caustics (which call it) at every octave count the
  // materials allow (1–6), each its own generated copy
  // the screen-space reflection's march (its inputs a camera over water and a depth map) both hits and misses
  expect(result.functions).toContain('shoal_screenSpaceReflection');
  expect(result.screenSpaceHits).toBeGreaterThan(0.1);
  expect(result.screenSpaceHits).toBeLessThan(0.9);
  expect(result.octaveCases).toEqual([1, 2, 3, 4, 5, 6].flatMap((n) => [`shoal_fbmGrad (${n} octaves)`, `shoal_caustics (${n} octaves)`, `shoal_rippleNormal (${n} octaves)`, `shoal_causticRun (${n} octaves)`]));
});

// Measured here (SwiftShader on both sides): bit-identical but for 1.2e-7 in the terrain colour on
// WebGPU. The bound, 1e-5 of max(1, |value|) (about 80 float32 steps at 1), leaves room for
// another driver's rounding of the same operations; a changed constant or operation is far outside.
const BOUND = 1e-5;

it.each(['WebGPU', 'WebGL2 fallback'])('on %s, every function equals its GLSL chunk within float32 bounds', (backend) => {
  const off = result.differences
    .filter((d) => d.backend === backend && (d.maxRelative > BOUND || d.nanMismatches > 0))
    .map((d) => `${d.name}: ${d.maxRelative.toExponential(2)} of the value (GLSL ${d.worstReference}, TSL ${d.worstGot}), ${d.nanMismatches} NaN mismatches`);
  expect(off).toEqual([]);
  // and the inputs reached the functions (an output stuck at 0 would compare equal to nothing but 0)
  expect(result.differences.filter((d) => d.backend === backend && d.peak === 0).map((d) => d.name)).toEqual([]);
});
