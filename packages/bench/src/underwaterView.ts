// The underwater view's cost and its effect on the error (issue 17): under the absorbing water
// looking down the lake's bank (BANK_FROM_BELOW), where the eye sees the bed directly through the
// water. Three frames of the same scene, timed interleaved and scored against the reference
// traced with the same absorption: the lake without water (the cost's floor), the absorbing water
// with its underwater view hidden (the bed as if in air, as before the view), and with it.
import type { HeadlessRenderer } from '@shoal/testkit';
import type { ImageScorer } from './metrics/ImageScorer.js';
import { build, configurations, type Configuration } from './scenes.js';
import { measureViewFrames, type ViewFrameRow } from './viewFrames.js';
import { BANK_FROM_BELOW } from './views.js';

export interface UnderwaterViewRow extends ViewFrameRow {
  /** Whether the water drew its underwater view in the scored frame (lastFrame.underwater). */
  underwater: boolean;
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
  const floor = build(configurations(false).find((c) => c.kind === 'floor')!, 1, options.time);
  const hidden = build(options.absorbing, 1, options.time);
  const shown = build(options.absorbing, 1, options.time);
  // the view's triangle left out of the frame: what the same water drew before it had the view
  const view = hidden.lake.water.getObjectByName('ShoalWater.underwater');
  if (!view) throw new Error("bench: the water has no object named 'ShoalWater.underwater' (its underwater view) to hide");
  view.visible = false;
  const frames = [{ name: 'floor (no water)', built: floor }, { name: 'absorption, bed as if in air', built: hidden }, { name: 'absorption, underwater view', built: shown }];
  return measureViewFrames({ kit: options.kit, view: BANK_FROM_BELOW, frames, scorer: options.scorer, rounds: options.rounds, warmup: options.warmup },
    (row, built) => ({ ...row, underwater: built.config.kind === 'shoal' && built.lake.water.lastFrame.underwater }));
}
