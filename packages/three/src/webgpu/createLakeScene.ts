// The paper's lake for WebGPURenderer: the WebGL createLakeScene's scene, views and options,
// built from this path's Sky, Terrain and WaterSystem.
import { composeLakeScene, type LakeScene, type LakeSceneOptions } from '../createLakeScene.js';
import { Sky } from './Sky.js';
import { Terrain } from './Terrain.js';
import { WaterSystem, type WebGPUWaterSystemOptions } from './WaterSystem.js';

/** The WebGL lake's options, the water's with the WebGPU path's own (reflectionPass). */
export interface WebGPULakeSceneOptions extends Omit<LakeSceneOptions, 'water'> {
  water?: WebGPUWaterSystemOptions;
}

/** The lake (see @shoal/three's createLakeScene) for WebGPURenderer. */
export function createLakeScene(options: WebGPULakeSceneOptions = {}): LakeScene<WaterSystem, Terrain, Sky> {
  return composeLakeScene({ Sky, Terrain, WaterSystem }, options as LakeSceneOptions);
}
