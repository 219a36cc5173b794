// The lake on three's WebGPURenderer in Chromium (WebGPU on SwiftShader here, or the machine's
// GPU): @shoal/three/webgpu's water beside three's own TSL waters, WaterMesh and Water2Mesh, on
// the same scene and camera, timed with CPU time per frame and GPU timestamp queries, each image
// scored against the default view's converged reference. Ratios are to this page's own floor.
import { readPNG } from '@shoal/testkit';
import type { ImageScorer } from './metrics/ImageScorer.js';
import { ratios, withBenchPage, type BrowserSweep } from './browserSweep.js';
import type { ReflectionSource } from './reflectionSource.js';

interface PageResult {
  renderer: string;
  vendor: string;
  timerQueries: boolean;
  userAgent: string;
  results: Array<{ name: string; cpuMedianMs: number; gpuMedianMs: number | null; reflectionSource: ReflectionSource | null; png: string }>;
}

export async function runWebGPUSweep(options: { size: number; rounds: number; warmup: number; time: number; scorer: ImageScorer }): Promise<BrowserSweep> {
  return withBenchPage(options.size, async (page) => {
    const result = (await page.evaluate(
      (o) => (window as unknown as { runShoalWebGPUBench(o: unknown): Promise<unknown> }).runShoalWebGPUBench(o),
      { size: options.size, rounds: options.rounds, warmup: options.warmup, time: options.time },
    )) as PageResult;
    const floor = result.results[0]!;
    return {
      renderer: result.renderer,
      vendor: result.vendor,
      timerQueries: result.timerQueries,
      userAgent: result.userAgent,
      results: result.results.map((r) => ({
        name: r.name,
        ...ratios(r, floor),
        score: options.scorer.score(readPNG(Buffer.from(r.png.slice(r.png.indexOf(',') + 1), 'base64'))),
        reflectionSource: r.reflectionSource,
      })),
    };
  }, 'browser-webgpu', 'runShoalWebGPUBench');
}
