// The sweep: every configuration renders the same lake, camera and resolution in one process;
// timings are interleaved (A B C … C A B …: each round in its own order, roundOrder.ts, after
// warm-up rounds) and reduced to medians, and each configuration's image in every view is scored
// against that view's converged reference. Every configuration draws into the view target
// (viewTarget.ts).
import { cpus } from 'node:os';
import type { WebGLRenderTarget } from 'three';
import type { HeadlessRenderer } from '@shoal/testkit';
import type { ImageScore, ImageScorer } from './metrics/ImageScorer.js';
import { build, configurations, type Built, type Configuration } from './scenes.js';
import { reflectionSourceOf, type ReflectionSource } from './reflectionSource.js';
import { roundOrder } from './roundOrder.js';
import { createViewTarget } from './viewTarget.js';
import { enterView, type BenchView } from './views.js';

export interface Measurement {
  name: string;
  kind: Configuration['kind'];
  options: Record<string, unknown>;
  medianMs: number;
  ratioToFloor: number;
  drawCalls: number;
  /** Where Shoal's reflection came from in the timed view (null for the floor and the peers). */
  reflectionSource: ReflectionSource | null;
  /** Against the converged references, the mean over the views: whole-frame mean CIEDE2000 ranks. */
  score: ImageScore;
  /** The same per view. */
  views: Record<string, ImageScore>;
  /** Where the reflection came from in each view (null for the floor and the peers). */
  viewSources: Record<string, ReflectionSource | null>;
}

/** One frame, waited for: a 1-pixel readback makes the GPU finish before the clock stops. */
export function timedFrame(kit: HeadlessRenderer, built: Built, view: WebGLRenderTarget): number {
  const start = performance.now();
  kit.renderer.setRenderTarget(view);
  kit.renderer.render(built.lake.scene, built.lake.camera);
  kit.readPixels(view, 'rgba8', { x: 0, y: 0, width: 1, height: 1 });
  return performance.now() - start;
}

export const median = (values: number[]): number => {
  const sorted = [...values].sort((a, b) => a - b);
  const mid = sorted.length >> 1;
  return sorted.length % 2 ? sorted[mid]! : (sorted[mid - 1]! + sorted[mid]!) / 2;
};

export interface SweepOptions {
  kit: HeadlessRenderer;
  /** One scorer per view, against that view's converged reference; timing uses the first view. */
  views: ReadonlyArray<{ view: BenchView; scorer: ImageScorer }>;
  time: number;
  rounds: number;
  warmup: number;
  quick: boolean;
  log?: (line: string) => void;
}

/** The mean of each figure over the views: the accuracy a configuration has on all of them. */
export function meanScore(scores: readonly ImageScore[]): ImageScore {
  const mean = (pick: (s: ImageScore) => number): number => scores.reduce((sum, s) => sum + pick(s), 0) / scores.length;
  const region = (key: 'frame' | 'water') => ({
    deltaE: mean((s) => s[key].deltaE),
    deltaE95: mean((s) => s[key].deltaE95),
    mae: mean((s) => s[key].mae),
    pixels: mean((s) => s[key].pixels),
  });
  return { frame: region('frame'), water: region('water'), waterSSIM: mean((s) => s.waterSSIM) };
}

export function runSweep(options: SweepOptions): Measurement[] {
  const { kit } = options;
  const built = configurations(options.quick).map((config) => build(config, 1, options.time));
  const timedView = options.views[0]!.view;
  const leave = built.map((b) => enterView(b.lake, timedView));
  const times = built.map(() => [] as number[]);
  const target = createViewTarget(kit);
  for (let round = 0; round < options.warmup + options.rounds; round++) {
    for (const i of roundOrder(built.length, round)) {
      const ms = timedFrame(kit, built[i]!, target);
      if (round >= options.warmup) times[i]!.push(ms);
    }
    options.log?.(`round ${round + 1}/${options.warmup + options.rounds}`);
  }
  leave.forEach((undo) => undo());
  const floor = median(times[0]!);
  const results = built.map((b, i): Measurement => {
    const undoTimed = enterView(b.lake, timedView);
    kit.renderer.info.autoReset = false;
    kit.renderer.info.reset();
    kit.renderer.setRenderTarget(target);
    kit.renderer.render(b.lake.scene, b.lake.camera);
    const drawCalls = kit.renderer.info.render.calls;
    const reflectionSource = b.config.kind === 'shoal' ? reflectionSourceOf(b.lake.water.lastFrame) : null;
    kit.renderer.info.autoReset = true;
    undoTimed();
    const perView = options.views.map(({ view, scorer }) => {
      const undo = enterView(b.lake, view);
      kit.renderer.setRenderTarget(target);
      kit.renderer.render(b.lake.scene, b.lake.camera);
      const source = b.config.kind === 'shoal' ? reflectionSourceOf(b.lake.water.lastFrame) : null;
      undo();
      return { view: view.name, score: scorer.score(kit.readPixels(target)), source };
    });
    return {
      name: b.config.name,
      kind: b.config.kind,
      options: { ...(b.config.water ?? {}), ...(b.config.segments ? { segments: b.config.segments } : {}), ...(b.config.terrain ?? {}), ...(b.config.peer ? { peer: b.config.peer } : {}), ...(b.config.caustics !== undefined ? { caustics: b.config.caustics } : {}) },
      medianMs: median(times[i]!),
      ratioToFloor: median(times[i]!) / floor,
      drawCalls,
      reflectionSource,
      score: meanScore(perView.map((v) => v.score)),
      views: Object.fromEntries(perView.map((v) => [v.view, v.score])),
      viewSources: Object.fromEntries(perView.map((v) => [v.view, v.source])),
    };
  });
  for (const b of built) {
    b.peer?.dispose();
    b.lake.dispose();
  }
  kit.renderer.setRenderTarget(null);
  target.dispose();
  return results;
}

/** Where the numbers came from: never mix ratios from different devices. */
export function deviceRecord(kit: HeadlessRenderer): Record<string, unknown> {
  const caps = kit.capabilities();
  return {
    backend: 'headless-gl (ANGLE → Mesa under Xvfb)',
    glVersion: caps.version,
    glRenderer: caps.renderer,
    glVendor: caps.vendor,
    cpu: cpus()[0]?.model ?? 'unknown',
    cores: cpus().length,
    node: process.version,
    platform: `${process.platform} ${process.arch}`,
  };
}
