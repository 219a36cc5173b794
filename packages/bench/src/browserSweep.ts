// The same sweep in Chromium (SwiftShader, or the machine's GPU where it has one): the page in
// ../browser is built with Vite, served on 127.0.0.1, and asked to time and draw every
// configuration; its images are compared with the same reference.
import { spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { launchChromium, readPNG, serveStatic } from '@shoal/testkit';
import type { ImageScore, ImageScorer } from './metrics/ImageScorer.js';
import type { ReflectionSource } from './reflectionSource.js';
import { differenceFromPlanar, type PlanarDifference } from './userSweep.js';

export interface BrowserMeasurement {
  name: string;
  cpuMedianMs: number;
  gpuMedianMs: number | null;
  ratioToFloor: number;
  gpuRatioToFloor: number | null;
  /** Against the default view's converged reference (the page draws that view). */
  score: ImageScore;
  /** Where Shoal's reflection came from (null for the floor and the peers). */
  reflectionSource: ReflectionSource | null;
}

export interface BrowserSweep {
  renderer: string;
  vendor: string;
  timerQueries: boolean;
  userAgent: string;
  results: BrowserMeasurement[];
}

interface PageResult {
  renderer: string;
  vendor: string;
  timerQueries: boolean;
  userAgent: string;
  results: Array<{ name: string; cpuMedianMs: number; gpuMedianMs: number | null; reflectionSource: ReflectionSource | null; png: string }>;
}

/** A configuration's CPU and GPU ratios to its floor's (null where GPU time is missing). */
export function ratios(r: { cpuMedianMs: number; gpuMedianMs: number | null }, floor: { cpuMedianMs: number; gpuMedianMs: number | null }) {
  return {
    cpuMedianMs: r.cpuMedianMs,
    gpuMedianMs: r.gpuMedianMs,
    ratioToFloor: r.cpuMedianMs / floor.cpuMedianMs,
    gpuRatioToFloor: r.gpuMedianMs !== null && floor.gpuMedianMs ? r.gpuMedianMs / floor.gpuMedianMs : null,
  };
}

type Page = Awaited<ReturnType<Awaited<ReturnType<typeof launchChromium>>['newPage']>>;

/**
 * Builds a bench page (`folder`: browser for WebGLRenderer, browser-webgpu for WebGPURenderer),
 * serves it on 127.0.0.1 (a secure context: WebGPU needs one) and runs `body` on it in Chromium
 * once the page defines `entry`; cleans up after.
 */
export async function withBenchPage<T>(size: number, body: (page: Page) => Promise<T>, folder = 'browser', entry = 'runShoalBench'): Promise<T> {
  const out = mkdtempSync(join(tmpdir(), 'shoal-bench-page-'));
  try {
    const built = spawnSync(process.execPath, ['node_modules/vite/bin/vite.js', 'build', '--config', `packages/bench/${folder}/vite.config.ts`, '--outDir', out], { encoding: 'utf8', env: { ...process.env, VITE_CONFIG_NATIVE_IGNORE_WARNING: 'true' } });
    if (built.status !== 0) throw new Error(`vite build of the bench page failed:\n${built.stderr}`);
    const server = await serveStatic(out);
    const browser = await launchChromium(undefined, { webgpu: folder === 'browser-webgpu' });
    try {
      const page = await browser.newPage({ viewport: { width: size, height: size } });
      await page.goto(server.url);
      await page.waitForFunction((name) => name in window, entry, { timeout: 60_000 });
      return await body(page);
    } finally {
      await browser.close();
      await server.close();
    }
  } finally {
    rmSync(out, { recursive: true, force: true });
  }
}

export async function runBrowserSweep(options: { size: number; quick: boolean; rounds: number; warmup: number; time: number; scorer: ImageScorer }): Promise<BrowserSweep> {
  return withBenchPage(options.size, async (page) => {
    const result = (await page.evaluate(
      (o) => (window as unknown as { runShoalBench(o: unknown): Promise<unknown> }).runShoalBench(o),
      { size: options.size, quick: options.quick, rounds: options.rounds, warmup: options.warmup, time: options.time },
    )) as PageResult;
    const floor = result.results[0]!;
    return {
      renderer: result.renderer,
      vendor: result.vendor,
      timerQueries: result.timerQueries,
      userAgent: result.userAgent,
      results: result.results.map((r) => {
        const image = readPNG(Buffer.from(r.png.slice(r.png.indexOf(',') + 1), 'base64'));
        return { name: r.name, ...ratios(r, floor), score: options.scorer.score(image), reflectionSource: r.reflectionSource };
      }),
    };
  });
}

export interface BrowserUserMeasurement {
  name: string;
  cpuMedianMs: number;
  gpuMedianMs: number | null;
  /** To the floor of the same camera (moving or still). */
  ratioToFloor: number;
  gpuRatioToFloor: number | null;
  /** Where the frame drawn after the timing took its reflection from (Shoal only). */
  reflectionSource: ReflectionSource | null;
}

export type BrowserUserSweep = Omit<BrowserSweep, 'results'> & { results: BrowserUserMeasurement[]; differenceFromPlanar: PlanarDifference };

/** The user-like scene (userScene.ts) in Chromium: CPU and GPU time per frame, ratios to the floor of the same camera. */
export async function runBrowserUserSweep(options: { size: number; rounds: number; warmup: number; time: number }): Promise<BrowserUserSweep> {
  return withBenchPage(options.size, async (page) => {
    type UserPageResult = Omit<PageResult, 'results'> & { results: Array<{ name: string; still: boolean; cpuMedianMs: number; gpuMedianMs: number | null; reflectionSource: ReflectionSource | null; png: string | null }> };
    const result = (await page.evaluate(
      (o) => (window as unknown as { runShoalUserBench(o: unknown): Promise<unknown> }).runShoalUserBench(o),
      { size: options.size, quick: false, rounds: options.rounds, warmup: options.warmup, time: options.time },
    )) as UserPageResult;
    const floorOf = (still: boolean) => result.results.find((r) => r.still === still && r.name.startsWith('floor'))!;
    const image = (name: string) => {
      const png = result.results.find((r) => r.name === name)!.png!;
      return readPNG(Buffer.from(png.slice(png.indexOf(',') + 1), 'base64'));
    };
    return {
      renderer: result.renderer,
      vendor: result.vendor,
      timerQueries: result.timerQueries,
      userAgent: result.userAgent,
      results: result.results.map((r) => ({ name: r.name, ...ratios(r, floorOf(r.still)), reflectionSource: r.reflectionSource })),
      differenceFromPlanar: differenceFromPlanar({ floor: image('floor (no water)'), planar: image('Shoal default'), screenSpace: image('Shoal, screen-space reflection'), skyOnly: image('Shoal, sky reflection only'), wholeGrids: image('Shoal, whole grids in the reflection') }),
    };
  });
}
