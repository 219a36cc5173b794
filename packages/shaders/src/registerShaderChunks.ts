import type { ChunkPath } from './chunks.generated.js';
import { allChunkPaths, resolveChunks } from './ChunkGraph.js';

/** A family name as used in `#include <shoal_noise>`: the chunk's folder. */
export type ChunkFamily = 'noise' | 'optics' | 'lighting' | 'surface' | 'terrain' | 'water' | 'caustics';

export const chunkFamilies: readonly ChunkFamily[] = ['noise', 'optics', 'lighting', 'surface', 'terrain', 'water', 'caustics'];

/** The chunks of one family (folder), with what they need from other families inlined. */
export function familySource(family: ChunkFamily): string {
  const paths = allChunkPaths().filter((path): path is ChunkPath => path.startsWith(`${family}/`));
  return resolveChunks(paths);
}

/**
 * Adds `shoal_<family>` entries (shoal_noise, shoal_optics, …) to a three.js-style chunk table, so
 * `#include <shoal_noise>` works in a ShaderMaterial. Include guards make including two families
 * that share a dependency safe. Pass `THREE.ShaderChunk`; this package does not import three.
 */
export function registerShaderChunks(shaderChunk: Record<string, string>): void {
  for (const family of chunkFamilies) shaderChunk[`shoal_${family}`] = familySource(family);
}
