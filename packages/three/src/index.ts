/**
 * Procedural water and terrain for three.js: a WaterSystem with reflection and refraction targets, WaterMaterial, createTerrain and the paper's lake scene.
 *
 * @packageDocumentation
 * @module @shoal/three
 */
export { WaterSystem, type WaterSystemOptions, type ClipMode, type RefractionMode, type ReflectionMethod, type ReflectionUpdate } from './WaterSystem.js';
export { WaterEnvironment, type WaterEnvironmentOptions } from './WaterEnvironment.js';
export { ReflectionPass } from './passes/ReflectionPass.js';
export { RefractionPass } from './passes/RefractionPass.js';
export { OpaqueCopy } from './passes/OpaqueCopy.js';
export { RendererState } from './passes/RendererState.js';
export { ScenePassPolicy, worldBounds, type PassPolicy, type PassQuery, type PassDecision } from './passes/PassPolicy.js';
export { WaterMaterial, WATER_MATERIAL_DEFAULTS, type WaterMaterialOptions, type WaterUniforms, type FresnelMode } from './WaterMaterial.js';
export { Terrain, createTerrain, TERRAIN_DEFAULTS, type TerrainOptions } from './Terrain.js';
export { TerrainMaterial, type TerrainUniforms } from './TerrainMaterial.js';
export { Sky, SKY_DEFAULTS, type SkyOptions, type SkyUniforms } from './Sky.js';
export { createLakeScene, LAKE_PRESETS, type LakeScene, type LakeSceneOptions, type LakePreset, type LakeView } from './createLakeScene.js';
export { chooseQualityProfile, QUALITY_PROFILES, QUALITY_PROFILES_MEASURED, type QualityProfile } from './quality.js';
