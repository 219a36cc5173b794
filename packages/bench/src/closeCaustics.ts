// The caustics up close (issue 17): over the clear lake's shallows looking down at the bed
// (CAUSTICS_CLOSE), where a pixel is far finer than the pattern the ripples focus. Four frames,
// timed interleaved and scored against references whose bed the sun lights through the ripples
// (@shoal/reference's CausticMap, traced forward in float64): the clear lake over an evenly lit
// bed, and the same with the terrain's caustics, against the reference seen through the water; and
// the bed alone, the water not drawn (so what is judged is the pattern, not the surface's own
// error), evenly lit (the lake without water: also the cost's floor) and with the caustics,
// against the reference of that bed seen with the water hidden; and the evenly lit bed against a
// reference lit evenly too: the terrain's own error, which the caustics' is measured beside.
import type { HeadlessRenderer } from '@shoal/testkit';
import type { ImageScorer } from './metrics/ImageScorer.js';
import { build, configurations, type Configuration } from './scenes.js';
import { measureViewFrames, type ViewFrameRow } from './viewFrames.js';
import { CAUSTICS_CLOSE } from './views.js';

/** The rows of the bed alone (the water not drawn), scored against the reference with the water hidden. */
export const CLOSE_BED_EVENLY_LIT = 'floor (no water): the bed alone, evenly lit';
export const CLOSE_BED_CAUSTICS = 'the bed alone, caustics';
export const CLOSE_BED_OWN = 'the bed alone, evenly lit, against even light';

export interface CloseCausticsOptions {
  kit: HeadlessRenderer;
  /** The clear lake's configuration, its bed evenly lit (the bench's ABSORPTION_CONFIG). */
  evenlyLit: Configuration;
  /** The same with caustics (the bench's CLEAR_CAUSTICS_CONFIG). */
  withCaustics: Configuration;
  /** The reference seen through the water. */
  scorer: ImageScorer;
  /** The reference of the same bed with the water hidden (its light still the ripples'). */
  bedScorer: ImageScorer;
  /** The reference of that bed lit evenly (no caustics), the water hidden. */
  bedEvenScorer: ImageScorer;
  time: number;
  rounds: number;
  warmup: number;
}

export function measureCloseCaustics(options: CloseCausticsOptions): ViewFrameRow[] {
  const floorConfig = configurations(false).find((c) => c.kind === 'floor')!;
  const floor = build(floorConfig, 1, options.time);
  // the caustics' bed with its water taken out of the scene (the terrain still follows that water's ripples)
  const bedAlone = build(options.withCaustics, 1, options.time);
  bedAlone.lake.scene.remove(bedAlone.lake.water);
  const frames = [
    { name: CLOSE_BED_EVENLY_LIT, built: floor, scorer: options.bedScorer },
    { name: 'clear lake, bed evenly lit', built: build(options.evenlyLit, 1, options.time) },
    { name: 'clear lake, caustics', built: build(options.withCaustics, 1, options.time) },
    { name: CLOSE_BED_CAUSTICS, built: bedAlone, scorer: options.bedScorer },
    { name: CLOSE_BED_OWN, built: build(floorConfig, 1, options.time), scorer: options.bedEvenScorer },
  ];
  return measureViewFrames({ kit: options.kit, view: CAUSTICS_CLOSE, frames, scorer: options.scorer, rounds: options.rounds, warmup: options.warmup }, (row) => row);
}
