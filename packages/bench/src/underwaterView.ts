// The underwater view's cost and its effect on the error (issue 17): under the absorbing water
// looking down the lake's bank (BANK_FROM_BELOW), where the eye sees the bed directly through the
// water. Three frames of the same scene, timed interleaved and scored against the reference
// traced with the same absorption: the lake without water (the cost's floor), the absorbing water
// with its underwater view hidden (the bed as if in air, as before the view), and with it.
import type { HeadlessRenderer } from '@shoal/testkit';
import type { ImageScore, ImageScorer } from './metrics/ImageScorer.js';
import { build, configurations, type Configuration } from './scenes.js';
import { median, timedFrame } from './sweep.js';
import { roundOrder } from './roundOrder.js';
import { createViewTarget } from './viewTarget.js';
import { BANK_FROM_BELOW, enterView } from './views.js';

export interface UnderwaterViewRow {
  name: string;
  medianMs: number;
  ratioToFloor: number;
  /** Whether the water drew its underwater view in the scored frame (lastFrame.underwater). */
  underwater: boolean;
  score: ImageScore;
}

export interface UnderwaterViewOptions {
  kit: HeadlessRenderer;
  /** The absorbing water's configuration (the bench's ABSORPTION_CONFIG). */
  absorbing: Configuration;
  scorer: ImageScorer;
  time: number;
  rounds: number;
  warmup: number;
}

export function measureUnderwaterView(options: UnderwaterViewOptions): UnderwaterViewRow[] {
  const { kit } = options;
  const floor = build(configurations(false).find((c) => c.kind === 'floor')!, 1, options.time);
  const hidden = build(options.absorbing, 1, options.time);
  const shown = build(options.absorbing, 1, options.time);
  // the view's triangle left out of the frame: what the same water drew before it had the view
  const view = hidden.lake.water.getObjectByName('ShoalWater.underwater');
  if (!view) throw new Error("bench: the water has no object named 'ShoalWater.underwater' (its underwater view) to hide");
  view.visible = false;
  const built = [floor, hidden, shown];
  const names = ['floor (no water)', 'absorption, bed as if in air', 'absorption, underwater view'];
  for (const b of built) enterView(b.lake, BANK_FROM_BELOW);
  const target = createViewTarget(kit);
  const times = built.map(() => [] as number[]);
  for (let round = 0; round < options.warmup + options.rounds; round++) {
    for (const i of roundOrder(built.length, round)) {
      const ms = timedFrame(kit, built[i]!, target);
      if (round >= options.warmup) times[i]!.push(ms);
    }
  }
  const floorMs = median(times[0]!);
  const rows = built.map((b, i): UnderwaterViewRow => {
    kit.renderer.setRenderTarget(target);
    kit.renderer.render(b.lake.scene, b.lake.camera);
    return { name: names[i]!, medianMs: median(times[i]!), ratioToFloor: median(times[i]!) / floorMs, underwater: b.config.kind === 'shoal' && b.lake.water.lastFrame.underwater, score: options.scorer.score(kit.readPixels(target)) };
  });
  kit.renderer.setRenderTarget(null);
  target.dispose();
  for (const b of built) b.lake.dispose();
  return rows;
}
