/**
 * Shoal's water, sky and terrain for three's WebGPURenderer (WebGPU, or its WebGL2 fallback): the
 * same options and shading as `@shoal/three`'s, as node materials whose shading is generated from
 * the GLSL chunks at build time. Needs three r187 or later (importing it with an older three
 * throws, saying so); @shoal/three's peer range ends at r187.
 *
 * @packageDocumentation
 * @module @shoal/three/webgpu
 */
import { REVISION } from 'three/webgpu';
import { checkWebGPURevision } from '../rendererCheck.js';

checkWebGPURevision(REVISION);

export { WaterSystem, type ReflectionPassKind, type WebGPUWaterSystemOptions } from './WaterSystem.js';
export { MirrorReflectionNode, type MirroredSurface, type MirrorPassReport, type DrawnMirror } from './MirrorReflectionNode.js';
export { WaterNodeMaterial, type WaterNodeUniforms, type UniformValue, type ReflectionSampler } from './WaterNodeMaterial.js';
export { Sky } from './Sky.js';
export { Terrain, TerrainNodeMaterial, createTerrain, type TerrainNodeUniforms } from './Terrain.js';
export { createLakeScene, type WebGPULakeSceneOptions } from './createLakeScene.js';
export { LAKE_PRESETS, type LakeScene, type LakeSceneOptions, type LakePreset, type LakeView } from '../createLakeScene.js';
export { TERRAIN_DEFAULTS, type TerrainOptions } from '../terrainOptions.js';
export { shoalNodes, shoalNodesByOctaves, SHOAL_TSL_CHUNKS } from './nodes.generated.js';
export { WaterEnvironment, type WaterEnvironmentOptions } from '../WaterEnvironment.js';
export type { WaterSystemOptions, RefractionMode } from '../waterSystemOptions.js';
export type { WaterMaterialOptions, FresnelMode } from '../WaterMaterial.js';
export type { SkyOptions } from '../Sky.js';
