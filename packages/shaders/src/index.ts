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
