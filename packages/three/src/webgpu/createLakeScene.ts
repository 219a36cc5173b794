// The paper's lake for WebGPURenderer: the WebGL createLakeScene's scene, views and options,
// built from this path's Sky, Terrain and WaterSystem.
import { composeLakeScene, type LakeScene, type LakeSceneOptions } from '../createLakeScene.js';
import { Sky } from './Sky.js';
import { Terrain } from './Terrain.js';
import { WaterSystem } from './WaterSystem.js';

/** The lake (see @shoal/three's createLakeScene) for WebGPURenderer. */
export function createLakeScene(options: LakeSceneOptions = {}): LakeScene<WaterSystem, Terrain, Sky> {
  return composeLakeScene({ Sky, Terrain, WaterSystem }, options);
}
