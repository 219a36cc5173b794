// The user-like scene's sweep: every configuration of userScene.ts in one process, interleaved
// round by round (each round moves every moving camera one step along the same path), medians of
// frame times; ratios to the same scene without water, and a breakdown of Shoal's cost by
// measured differences (headless-gl has no timer queries): the water plane's own draw (an unlit
// plane), the water's shading with the opaque copy (Shoal without a reflection pass), and the
// reflection pass (the rest). Every configuration draws into the view target (viewTarget.ts).
import type { WebGLRenderTarget } from 'three';
import type { HeadlessRenderer, RGBA8Image } from '@shoal/testkit';
import { ImageScorer } from './metrics/ImageScorer.js';
import { reflectionSourceOf, type ReflectionSource } from './reflectionSource.js';
import { roundOrder } from './roundOrder.js';
import { buildUserScene, userConfigurations, type UserScene } from './userScene.js';
import { createViewTarget } from './viewTarget.js';

export interface UserMeasurement {
  name: string;
  medianMs: number;
  /** To the floor of the same camera (moving or still). */
  ratioToFloor: number;
  /** Draw calls of the reflection pass in the first frame timed (Shoal only). */
  reflectionDrawCalls: number | null;
  /** Where the first frame timed took its reflection from (Shoal only). */
  reflectionSource: ReflectionSource | null;
}

/**
 * How far the cheaper reflections' frames are from Shoal default's (the planar pass, the paper's
 * method) at one camera: mean CIEDE2000 over the frame and over the pixels the water changes. Not
 * an error against the truth (this scene has no converged reference): what leaving out the
 * mirror pass changes.
 */
export interface PlanarDifference {
  screenSpace: { frame: number; water: number };
  skyOnly: { frame: number; water: number };
  /** The user's grid drawn whole in the mirror, where the default thins it (reflectionGrids null). */
  wholeGrids: { frame: number; water: number };
}

/** The difference of two configurations' frames from Shoal default's (see PlanarDifference). */
export function differenceFromPlanar(images: { floor: RGBA8Image; planar: RGBA8Image; screenSpace: RGBA8Image; skyOnly: RGBA8Image; wholeGrids: RGBA8Image }): PlanarDifference {
  const { floor, planar } = images;
  const water = new Uint8Array(planar.width * planar.height);
  for (let k = 0; k < water.length; k++) {
    for (let c = 0; c < 3; c++) if (planar.data[k * 4 + c] !== floor.data[k * 4 + c]) water[k] = 1;
  }
  const scorer = new ImageScorer(planar, water);
  const of = (image: RGBA8Image) => {
    const score = scorer.score(image);
    return { frame: score.frame.deltaE, water: score.water.deltaE };
  };
  return { screenSpace: of(images.screenSpace), skyOnly: of(images.skyOnly), wholeGrids: of(images.wholeGrids) };
}

export interface UserSweep {
  size: number;
  rounds: number;
  results: UserMeasurement[];
  /** Shoal default's cost over the floor, by measured differences, in ms per frame. */
  breakdown: { waterPlane: number; shadingAndCopy: number; reflection: number; total: number };
  differenceFromPlanar: PlanarDifference;
  goals: Record<string, { value: number; goal: string; met: boolean }>;
}

const median = (values: number[]): number => {
  const sorted = [...values].sort((a, b) => a - b);
  const mid = sorted.length >> 1;
  return sorted.length % 2 ? sorted[mid]! : (sorted[mid - 1]! + sorted[mid]!) / 2;
};

/** One frame, waited for: a 1-pixel readback makes the GPU finish before the clock stops. */
function frame(kit: HeadlessRenderer, built: UserScene, view: WebGLRenderTarget): number {
  const start = performance.now();
  kit.renderer.setRenderTarget(view);
  kit.renderer.render(built.scene, built.camera);
  kit.readPixels(view, 'rgba8', { x: 0, y: 0, width: 1, height: 1 });
  return performance.now() - start;
}

export function runUserSweep(options: { kit: HeadlessRenderer; size: number; time: number; rounds: number; warmup: number; log?: (line: string) => void }): UserSweep {
  const { kit } = options;
  const built = userConfigurations().map((config) => buildUserScene(config, 1, options.time));
  const times = built.map(() => [] as number[]);
  const reflectionCalls = built.map(() => null as number | null);
  const sources = built.map(() => null as ReflectionSource | null);
  const images = new Map<string, RGBA8Image>();
  const view = createViewTarget(kit);
  try {
    for (let round = 0; round < options.warmup + options.rounds; round++) {
      for (const i of roundOrder(built.length, round)) {
        const b = built[i]!;
        b.place(round);
        const ms = frame(kit, b, view);
        if (round >= options.warmup) times[i]!.push(ms);
        if (round === options.warmup) {
          if (b.water) reflectionCalls[i] = b.water.lastFrame.reflectionDrawCalls;
          if (b.water) sources[i] = reflectionSourceOf(b.water.lastFrame);
          if (!b.config.still) images.set(b.config.name, kit.readPixels(view));
        }
      }
      options.log?.(`user scene: round ${round + 1}/${options.warmup + options.rounds}`);
    }
  } finally {
    for (const b of built) b.dispose();
    kit.renderer.setRenderTarget(null);
    view.dispose();
  }
  const ms = (name: string): number => median(times[built.findIndex((b) => b.config.name === name)]!);
  const results = built.map((b, i): UserMeasurement => {
    const floor = ms(b.config.still ? 'floor, still camera' : 'floor (no water)');
    return { name: b.config.name, medianMs: median(times[i]!), ratioToFloor: median(times[i]!) / floor, reflectionDrawCalls: reflectionCalls[i]!, reflectionSource: sources[i]! };
  });
  const floor = ms('floor (no water)');
  const plane = ms('unlit plane');
  const skyOnly = ms('Shoal, sky reflection only');
  const shoal = ms('Shoal default');
  const ratio = (name: string): number => results.find((r) => r.name === name)!.ratioToFloor;
  const goal = (value: number, text: string, met: boolean) => ({ value, goal: text, met });
  return {
    size: options.size,
    rounds: options.rounds,
    results,
    breakdown: { waterPlane: plane - floor, shadingAndCopy: skyOnly - plane, reflection: shoal - skyOnly, total: shoal - floor },
    differenceFromPlanar: differenceFromPlanar({ floor: images.get('floor (no water)')!, planar: images.get('Shoal default')!, screenSpace: images.get('Shoal, screen-space reflection')!, skyOnly: images.get('Shoal, sky reflection only')!, wholeGrids: images.get('Shoal, whole grids in the reflection')! }),
    goals: {
      shoalToFloorMoving: goal(ratio('Shoal default'), '≤ 1.35× the floor, moving camera', ratio('Shoal default') <= 1.35),
      water2ToShoal: goal(ms('three Water2') / shoal, "≥ 2.5× faster than three's Water2", ms('three Water2') / shoal >= 2.5),
      screenSpaceToFloorMoving: goal(ratio('Shoal, screen-space reflection'), '≤ 1.35× the floor, moving camera, screen-space reflection', ratio('Shoal, screen-space reflection') <= 1.35),
      shoalToFloorStill: goal(ratio("Shoal 'onChange', still camera"), "≤ 1.10× the floor, still camera ('onChange')", ratio("Shoal 'onChange', still camera") <= 1.1),
    },
  };
}
