// The lake on three's WebGPURenderer in Chromium (WebGPU on SwiftShader here, or the machine's
// GPU): @shoal/three/webgpu's water beside three's own TSL waters, WaterMesh and Water2Mesh, on
// the same scene and camera, timed with CPU time per frame and GPU timestamp queries, each image
// scored against the default view's converged reference. Ratios are to this page's own floor.
import { readPNG } from '@shoal/testkit';
import type { ImageScorer } from './metrics/ImageScorer.js';
import { ratios, withBenchPage, type BrowserSweep, type BrowserUserMeasurement } from './browserSweep.js';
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

/** The user-like scene on WebGPURenderer, with the goals of the WebGL one (CPU time: three r187's timestamp is the last pass's only). */
export type WebGPUUserSweep = Omit<BrowserSweep, 'results'> & {
  results: BrowserUserMeasurement[];
  goals: Record<string, { value: number; goal: string; met: boolean }>;
};

export async function runWebGPUUserSweep(options: { size: number; rounds: number; warmup: number; time: number }): Promise<WebGPUUserSweep> {
  return withBenchPage(options.size, async (page) => {
    type UserPageResult = Omit<PageResult, 'results'> & { results: Array<{ name: string; still: boolean; cpuMedianMs: number; gpuMedianMs: number | null; reflectionSource: ReflectionSource | null }> };
    const result = (await page.evaluate(
      (o) => (window as unknown as { runShoalWebGPUUserBench(o: unknown): Promise<unknown> }).runShoalWebGPUUserBench(o),
      { size: options.size, rounds: options.rounds, warmup: options.warmup, time: options.time },
    )) as UserPageResult;
    const floorOf = (still: boolean) => result.results.find((r) => r.still === still && r.name.startsWith('floor'))!;
    const results = result.results.map((r) => ({ name: r.name, ...ratios(r, floorOf(r.still)), reflectionSource: r.reflectionSource }));
    const of = (name: string) => results.find((r) => r.name === name)!;
    const goal = (value: number, text: string, met: boolean) => ({ value, goal: text, met });
    const shoal = of('Shoal (WebGPU)');
    const water2 = of('three Water2Mesh').cpuMedianMs / shoal.cpuMedianMs;
    const still = of("Shoal (WebGPU) 'onChange', still camera").ratioToFloor;
    return {
      renderer: result.renderer,
      vendor: result.vendor,
      timerQueries: result.timerQueries,
      userAgent: result.userAgent,
      results,
      goals: {
        shoalToFloorMoving: goal(shoal.ratioToFloor, '≤ 1.35× the floor, moving camera', shoal.ratioToFloor <= 1.35),
        water2MeshToShoal: goal(water2, "≥ 2.5× faster than three's Water2Mesh", water2 >= 2.5),
        shoalToFloorStill: goal(still, "≤ 1.10× the floor, still camera ('onChange')", still <= 1.1),
      },
    };
  }, 'browser-webgpu', 'runShoalWebGPUUserBench');
}
