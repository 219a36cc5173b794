// Frames of a few built scenes in one view of their own, timed interleaved and scored against that
// view's reference: the rows of the bench's single-view sections (the underwater view, the close
// caustics), each with its cost to the first frame (the floor: the lake without water).
import type { HeadlessRenderer } from '@shoal/testkit';
import type { ImageScore, ImageScorer } from './metrics/ImageScorer.js';
import type { Built } from './scenes.js';
import { median, timedFrame } from './sweep.js';
import { roundOrder } from './roundOrder.js';
import { createViewTarget } from './viewTarget.js';
import { enterView, type BenchView } from './views.js';

export interface ViewFrameRow {
  name: string;
  medianMs: number;
  ratioToFloor: number;
  score: ImageScore;
}

export interface ViewFramesOptions {
  kit: HeadlessRenderer;
  view: BenchView;
  /** The frames, the floor first; each row is also handed its scene after the scored frame (`inspect`). */
  frames: Array<{ name: string; built: Built }>;
  scorer: ImageScorer;
  rounds: number;
  warmup: number;
}

/** Times and scores each frame in the view; `inspect` reads what its scene did in the scored frame. Disposes the scenes. */
export function measureViewFrames<Row extends ViewFrameRow>(options: ViewFramesOptions, inspect: (row: ViewFrameRow, built: Built) => Row): Row[] {
  const { kit, frames } = options;
  for (const f of frames) enterView(f.built.lake, options.view);
  const target = createViewTarget(kit);
  const times = frames.map(() => [] as number[]);
  try {
    for (let round = 0; round < options.warmup + options.rounds; round++) {
      for (const i of roundOrder(frames.length, round)) {
        const ms = timedFrame(kit, frames[i]!.built, target);
        if (round >= options.warmup) times[i]!.push(ms);
      }
    }
    const floorMs = median(times[0]!);
    return frames.map((f, i) => {
      kit.renderer.setRenderTarget(target);
      kit.renderer.render(f.built.lake.scene, f.built.lake.camera);
      const row = { name: f.name, medianMs: median(times[i]!), ratioToFloor: median(times[i]!) / floorMs, score: options.scorer.score(kit.readPixels(target)) };
      return inspect(row, f.built);
    });
  } finally {
    kit.renderer.setRenderTarget(null);
    target.dispose();
    for (const f of frames) f.built.lake.dispose();
  }
}
