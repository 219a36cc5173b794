/**
 * Shoal's GLSL chunks: simplex noise with gradients, Fresnel, Phong, terrain and ripples. As strings, as glslify modules, and as one copy-paste bundle.
 *
 * @packageDocumentation
 * @module @shoal/shaders
 */
export { chunkSources, type ChunkPath } from './chunks.generated.js';
export {
  allChunkPaths,
  bundleChunks,
  chunkDependencies,
  isChunkPath,
  orderChunks,
  plainChunkSource,
  resolveChunks,
} from './ChunkGraph.js';
export { chunkFamilies, familySource, registerShaderChunks, type ChunkFamily } from './registerShaderChunks.js';
export { GODOT_ADDON_PATH, godotFamilyDependencies, godotPackFiles, toGodotChunk, toGodotInclude } from './godot.js';
export { godotWaterShader } from './godotWater.js';
export { WATER_DEFAULTS } from './waterDefaults.js';
