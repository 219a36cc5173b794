// The benchmark's scenes, the same in node (headless-gl) and in the browser page (Chromium):
// the lake with Shoal in each configuration, without water (the floor), or with three's peers.
import { createLakeScene, type LakeScene, type TerrainOptions, type WaterSystemOptions } from '@shoal/three';
import { createWater1, createWater2, type Peer } from './peers.js';

export interface Configuration {
  name: string;
  kind: 'floor' | 'shoal' | 'peer';
  /** Shoal's options (water and terrain) or the peer to build. */
  water?: WaterSystemOptions;
  segments?: number;
  /** Terrain options beyond its segments. */
  terrain?: TerrainOptions;
  peer?: 'Water2' | 'Water';
  /** Caustics on the terrain under the water (Terrain.setCaustics), their strength; none when absent. */
  caustics?: number;
}

/** The configuration whose water absorbs: the bench traces it a reference of its own. */
export const ABSORPTION_CONFIG = 'absorption';
/** The configuration with caustics on the lake bed, judged against its own reference. */
export const CAUSTICS_CONFIG = 'caustics';
/** The same caustics under the absorbing water (ABSORPTION_CONFIG's, the demo's clear lake), where the bed shows: judged against a reference of their own. */
export const CLEAR_CAUSTICS_CONFIG = 'caustics, clear lake';
const CLEAR_LAKE = { absorption: [0.45, 0.12, 0.07] as [number, number, number], waterOpacity: 0 };

export function configurations(quick: boolean): Configuration[] {
  const shoal = (name: string, water: WaterSystemOptions = {}, segments?: number): Configuration => ({ name, kind: 'shoal', water, ...(segments ? { segments } : {}) });
  const full: Configuration[] = [
    { name: 'floor (no water)', kind: 'floor' },
    { name: 'three Water2', kind: 'peer', peer: 'Water2' },
    { name: 'three Water', kind: 'peer', peer: 'Water' },
    shoal('Shoal default'), // reuse refraction, targets 1/2, Schlick, 3 octaves, terrain 192
    shoal('Schlick Fresnel', { fresnel: 'schlick' }),
    shoal('targets 1', { resolutionScale: 1 }),
    shoal('targets 1/4', { resolutionScale: 0.25 }),
    shoal('separate refraction', { refraction: 'separate' }),
    shoal('separate + targets 1/4', { refraction: 'separate', resolutionScale: 0.25 }),
    shoal('1 octave', { octaves: 1 }),
    shoal('2 octaves', { octaves: 2 }),
    shoal('4 octaves', { octaves: 4 }),
    shoal('terrain 64', {}, 64),
    shoal('terrain 128', {}, 128),
    shoal('terrain 256', {}, 256),
    shoal('terrain 512', {}, 512),
    // the terrain's full grid drawn again in the mirror, where the default draws a quarter of it
    { name: 'whole terrain in the reflection', kind: 'shoal', water: {}, terrain: { reflectionSegments: null } },
    shoal('screen-space reflection', { reflectionMethod: 'screenSpace' }),
    // the accurate end (issue 11): the facets' own rays followed to the targets' depths, and the
    // pixel shaded at k × k points of its footprint
    shoal('traced lookups', { lookups: 'traced' }),
    shoal('4×4 samples', { samples: 4 }),
    shoal('traced + 4×4 samples', { lookups: 'traced', samples: 4 }),
    shoal('traced + 6×6 samples', { lookups: 'traced', samples: 6 }),
    // the soft shoreline (issue 17): what fading the water into the bed by the shore costs, and how
    // far it moves the picture from the reference's hard line
    shoal('soft shoreline 0.25', { shorelineWidth: 0.25 }),
    // and the foam along its band (the demo's clear lake's), a look the reference does not model
    shoal('shore foam 0.6', { shorelineWidth: 0.25, shoreFoam: 0.6 }),
    // Beer–Lambert absorption (issue 17), the demo's clear lake's: its cost, and (cli.ts) its
    // error against a reference traced with the same absorption over each ray's own path
    shoal(ABSORPTION_CONFIG, CLEAR_LAKE),
    // caustics on the lake bed (issue 17): their cost, and (cli.ts) their error against a reference
    // whose bed the ripples light
    { name: CAUSTICS_CONFIG, kind: 'shoal', water: {}, caustics: 1 },
    { name: CLEAR_CAUSTICS_CONFIG, kind: 'shoal', water: CLEAR_LAKE, caustics: 1 },
    // what baking the terrain's heights once buys (the default bakes them)
    { name: 'terrain heights per vertex', kind: 'shoal', water: {}, terrain: { bakeHeights: false } },
  ];
  return quick ? full.filter((c) => ['floor (no water)', 'three Water2', 'three Water', 'Shoal default', 'separate refraction', 'targets 1/4', 'terrain 64', 'screen-space reflection'].includes(c.name)) : full;
}

export interface Built {
  config: Configuration;
  lake: LakeScene;
  peer: Peer | null;
}

export function build(config: Configuration, aspect: number, time: number): Built {
  const lake = createLakeScene({ aspect, time, water: config.water ?? {}, terrain: { ...(config.terrain ?? {}), ...(config.segments ? { segments: config.segments } : {}) } });
  let peer: Peer | null = null;
  if (config.kind !== 'shoal') lake.scene.remove(lake.water);
  if (config.caustics !== undefined) lake.terrain.setCaustics(lake.water, config.caustics);
  if (config.peer === 'Water2') peer = createWater2(lake.terrain.size);
  if (config.peer === 'Water') peer = createWater1(lake.terrain.size, lake.sky.environment.sunDirection.clone());
  if (peer) lake.scene.add(peer.object);
  return { config, lake, peer };
}

