import { PerspectiveCamera, Scene, Vector3, type Object3D } from 'three';
import { checkChoice, checkKnownKeys, checkNumber, checkOptionsObject } from './options.js';
import { Sky } from './Sky.js';
import { Terrain, type TerrainOptions } from './Terrain.js';
import { ENVIRONMENT_KEYS, type WaterEnvironment } from './WaterEnvironment.js';
import { WaterSystem, type WaterSystemOptions } from './WaterSystem.js';

export type LakePreset = 'calm' | 'rugged';
export type LakeView = 'default' | 'grazing' | 'topDown' | 'underwater';

export interface LakeSceneOptions {
  /** 'calm' (the paper's Figures 1 and 6, default) or 'rugged' (Figure 8: strong noise). */
  preset?: LakePreset;
  /** Camera placement: 'default', 'grazing' (Figure 7: just above the water), 'topDown' or 'underwater' (in the lake, looking up). */
  view?: LakeView;
  /** Width / height of the view, > 0. Default 1. */
  aspect?: number;
  /** Ripple clock in seconds, ≥ 0. Default 0. */
  time?: number;
  /** Overrides for the terrain and the water. */
  terrain?: TerrainOptions;
  water?: WaterSystemOptions;
}

export interface LakeScene<W = WaterSystem, T = Terrain, S = Sky> {
  scene: Scene;
  camera: PerspectiveCamera;
  water: W;
  terrain: T;
  sky: S;
  /** Moves the camera to one of the named views. */
  setView(view: LakeView): void;
  dispose(): void;
}

export const LAKE_PRESETS: Record<LakePreset, TerrainOptions> = {
  calm: {},
  rugged: { seed: 7, noiseStrength: 1.4, amplitude: -8, sigma: [24, 22], noiseScale: 0.05 },
};

const VIEWS: Record<LakeView, { position: [number, number, number]; target: [number, number, number] }> = {
  default: { position: [-58, 20, 52], target: [0, -1, 0] },
  // over the water (the terrain there is ~2 below it), 0.8 up, looking across the lake
  grazing: { position: [-12, 0.8, 12], target: [25, 0.3, -25] },
  topDown: { position: [0.01, 70, 0], target: [0, 0, 0] },
  // in the lake, looking up at the surface and the far bank: Snell's window, total internal reflection
  underwater: { position: [-8, -2, 8], target: [2, 6, -2] },
};

const OWNER = 'createLakeScene';

/** Whether options set a sun or sky of their own (or an environment). */
function ownsSun(options: object): boolean {
  return ['environment', ...ENVIRONMENT_KEYS].some((key) => (options as Record<string, unknown>)[key] !== undefined);
}

/**
 * The paper's scene: a lake in a Gaussian valley with grass, mud and sand banks, an analytic sky
 * with a sun, and rippling water with reflection and refraction. One builder for the demo, the
 * headless render and the benchmark, so all three show the same thing.
 */
export function createLakeScene(options: LakeSceneOptions = {}): LakeScene {
  return composeLakeScene({ Sky, Terrain, WaterSystem }, options);
}

/** The classes a lake is built from: WebGLRenderer's (above) or WebGPURenderer's (@shoal/three/webgpu). */
export interface LakeParts<W, T, S> {
  Sky: new () => S & { environment: WaterEnvironment; dispose(): void } & Object3D;
  Terrain: new (options: TerrainOptions) => T & { size: number; dispose(): void } & Object3D;
  WaterSystem: new (options: WaterSystemOptions) => W & { update(deltaSeconds: number): void; dispose(): void } & Object3D;
}

/** The lake built from `parts`: one scene, views and checks for both renderers. */
export function composeLakeScene<W, T, S>(parts: LakeParts<W, T, S>, options: LakeSceneOptions = {}): LakeScene<W, T, S> {
  const { Sky, Terrain, WaterSystem } = parts;
  const given = checkOptionsObject(OWNER, options);
  checkKnownKeys(OWNER, given, ['preset', 'view', 'aspect', 'time', 'terrain', 'water']);
  const preset = checkChoice(OWNER, 'preset', (given.preset === undefined ? 'calm' : given.preset), ['calm', 'rugged'] as const);
  const view = checkChoice(OWNER, 'view', (given.view === undefined ? 'default' : given.view), ['default', 'grazing', 'topDown', 'underwater'] as const);
  const aspect = checkNumber(OWNER, 'aspect', (given.aspect === undefined ? 1 : given.aspect), { min: 0, minExclusive: true, max: 100 });
  const time = checkNumber(OWNER, 'time', (given.time === undefined ? 0 : given.time), { min: 0, max: 1e7 });

  const scene = new Scene();
  // one sun and sky for all three: the sky's environment, shared by the terrain and the water
  const sky = new Sky();
  // (an override of the sun or sky gives that object an environment of its own instead)
  const terrainOptions = (given.terrain ?? {}) as TerrainOptions;
  const waterOptions = (given.water ?? {}) as WaterSystemOptions;
  const terrain = new Terrain({ ...LAKE_PRESETS[preset], ...(ownsSun(terrainOptions) ? {} : { environment: sky.environment }), ...terrainOptions });
  const water = new WaterSystem({ size: terrain.size, level: 0, ...(ownsSun(waterOptions) ? {} : { environment: sky.environment }), ...waterOptions });
  water.update(time);
  scene.add(sky, terrain, water);

  const camera = new PerspectiveCamera(50, aspect, 0.5, 1000);
  const setView = (name: LakeView): void => {
    const v = VIEWS[checkChoice(OWNER, 'view', name, ['default', 'grazing', 'topDown', 'underwater'] as const)];
    camera.position.set(...v.position);
    camera.up.set(0, 1, 0);
    camera.lookAt(new Vector3(...v.target));
    camera.updateMatrixWorld();
  };
  setView(view);

  return {
    scene,
    camera,
    water,
    terrain,
    sky,
    setView,
    dispose() {
      water.dispose();
      terrain.dispose();
      sky.dispose();
    },
  };
}
