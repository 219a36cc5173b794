// The sanity ladder: deliberate degradations of Shoal's default that any metric fit to rank must
// score worse than the default, with no water at all the worst. A metric that cannot does not rank.
import { createLakeScene, type LakeScene, type PassPolicy } from '@shoal/three';

export interface Rung {
  name: string;
  /** Builds the lake with this rung's degradation. */
  build(aspect: number, time: number): LakeScene;
}

/** A pass policy that never runs `skip`: the frame goes without that pass's image. */
function without(skip: 'reflection' | 'refraction', lake: LakeScene): void {
  const policy = lake.water.passPolicy;
  const replaced: PassPolicy = {
    decide(query, decision) {
      policy.decide(query, decision);
      decision[skip] = false;
      return decision;
    },
  };
  lake.water.passPolicy = replaced;
}

export const DEFAULT_RUNG: Rung = { name: 'Shoal default', build: (aspect, time) => createLakeScene({ aspect, time }) };

export const LADDER: readonly Rung[] = [
  {
    name: 'no water',
    build: (aspect, time) => {
      const lake = createLakeScene({ aspect, time });
      lake.scene.remove(lake.water);
      return lake;
    },
  },
  {
    name: 'no reflection (sky only)',
    build: (aspect, time) => {
      const lake = createLakeScene({ aspect, time });
      without('reflection', lake);
      return lake;
    },
  },
  {
    name: 'no refraction (water colour only)',
    build: (aspect, time) => {
      const lake = createLakeScene({ aspect, time });
      without('refraction', lake);
      return lake;
    },
  },
  { name: 'wrong index (ior 2)', build: (aspect, time) => createLakeScene({ aspect, time, water: { ior: 2 } }) },
  { name: 'targets 1/8', build: (aspect, time) => createLakeScene({ aspect, time, water: { resolutionScale: 0.125 } }) },
];
