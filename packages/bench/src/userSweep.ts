// The user-like scene's sweep: every configuration of userScene.ts in one process, interleaved
// round by round (each round moves every moving camera one step along the same path), medians of
// frame times; ratios to the same scene without water, and a breakdown of Shoal's cost by
// measured differences (headless-gl has no timer queries): the water plane's own draw (an unlit
// plane), the water's shading with the opaque copy (Shoal without a reflection pass), and the
// reflection pass (the rest).
import type { HeadlessRenderer } from '@shoal/testkit';
import { buildUserScene, userConfigurations, type UserScene } from './userScene.js';

export interface UserMeasurement {
  name: string;
  medianMs: number;
  /** To the floor of the same camera (moving or still). */
  ratioToFloor: number;
  /** Draw calls of the reflection pass in the first frame timed (Shoal only). */
  reflectionDrawCalls: number | null;
}

export interface UserSweep {
  size: number;
  rounds: number;
  results: UserMeasurement[];
  /** Shoal default's cost over the floor, by measured differences, in ms per frame. */
  breakdown: { waterPlane: number; shadingAndCopy: number; reflection: number; total: number };
  goals: Record<string, { value: number; goal: string; met: boolean }>;
}

const median = (values: number[]): number => {
  const sorted = [...values].sort((a, b) => a - b);
  const mid = sorted.length >> 1;
  return sorted.length % 2 ? sorted[mid]! : (sorted[mid - 1]! + sorted[mid]!) / 2;
};

/** One frame, waited for: a 1-pixel readback makes the GPU finish before the clock stops. */
function frame(kit: HeadlessRenderer, built: UserScene): number {
  const start = performance.now();
  kit.renderer.render(built.scene, built.camera);
  kit.readPixels(null, 'rgba8', { x: 0, y: 0, width: 1, height: 1 });
  return performance.now() - start;
}

export function runUserSweep(options: { kit: HeadlessRenderer; size: number; time: number; rounds: number; warmup: number; log?: (line: string) => void }): UserSweep {
  const { kit } = options;
  const built = userConfigurations().map((config) => buildUserScene(config, 1, options.time));
  const times = built.map(() => [] as number[]);
  const reflectionCalls = built.map(() => null as number | null);
  try {
    for (let round = 0; round < options.warmup + options.rounds; round++) {
      built.forEach((b, i) => {
        b.place(round);
        const ms = frame(kit, b);
        if (round >= options.warmup) times[i]!.push(ms);
        if (round === options.warmup && b.water) reflectionCalls[i] = b.water.lastFrame.reflectionDrawCalls;
      });
      options.log?.(`user scene: round ${round + 1}/${options.warmup + options.rounds}`);
    }
  } finally {
    for (const b of built) b.dispose();
  }
  const ms = (name: string): number => median(times[built.findIndex((b) => b.config.name === name)]!);
  const results = built.map((b, i): UserMeasurement => {
    const floor = ms(b.config.still ? 'floor, still camera' : 'floor (no water)');
    return { name: b.config.name, medianMs: median(times[i]!), ratioToFloor: median(times[i]!) / floor, reflectionDrawCalls: reflectionCalls[i]! };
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
    goals: {
      shoalToFloorMoving: goal(ratio('Shoal default'), '≤ 1.35× the floor, moving camera', ratio('Shoal default') <= 1.35),
      water2ToShoal: goal(ms('three Water2') / shoal, "≥ 2.5× faster than three's Water2", ms('three Water2') / shoal >= 2.5),
      shoalToFloorStill: goal(ratio("Shoal 'onChange', still camera"), "≤ 1.10× the floor, still camera ('onChange')", ratio("Shoal 'onChange', still camera") <= 1.1),
    },
  };
}
