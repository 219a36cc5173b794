// The caustics up close (issue 17): over the clear lake's shallows looking down at the bed
// (CAUSTICS_CLOSE), where a pixel is far finer than the pattern the ripples focus. Three frames,
// timed interleaved and scored against the reference whose bed the sun lights through the ripples
// (@shoal/reference's CausticMap, traced forward in float64): the lake without water (the cost's
// floor), the clear lake over an evenly lit bed, and the same with the terrain's caustics.
import type { HeadlessRenderer } from '@shoal/testkit';
import type { ImageScorer } from './metrics/ImageScorer.js';
import { build, configurations, type Configuration } from './scenes.js';
import { measureViewFrames, type ViewFrameRow } from './viewFrames.js';
import { CAUSTICS_CLOSE } from './views.js';

export interface CloseCausticsOptions {
  kit: HeadlessRenderer;
  /** The clear lake's configuration, its bed evenly lit (the bench's ABSORPTION_CONFIG). */
  evenlyLit: Configuration;
  /** The same with caustics (the bench's CLEAR_CAUSTICS_CONFIG). */
  withCaustics: Configuration;
  scorer: ImageScorer;
  time: number;
  rounds: number;
  warmup: number;
}

export function measureCloseCaustics(options: CloseCausticsOptions): ViewFrameRow[] {
  const floor = build(configurations(false).find((c) => c.kind === 'floor')!, 1, options.time);
  const frames = [
    { name: 'floor (no water)', built: floor },
    { name: 'clear lake, bed evenly lit', built: build(options.evenlyLit, 1, options.time) },
    { name: 'clear lake, caustics', built: build(options.withCaustics, 1, options.time) },
  ];
  return measureViewFrames({ kit: options.kit, view: CAUSTICS_CLOSE, frames, scorer: options.scorer, rounds: options.rounds, warmup: options.warmup }, (row) => row);
}
