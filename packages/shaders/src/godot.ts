import type { ChunkPath } from './chunks.generated.js';
import { allChunkPaths, chunkDependencies, plainChunkSource } from './ChunkGraph.js';
import { godotSkyShader, godotWaterNode, godotWaterShader } from './godotWater.js';
import { chunkFamilies, type ChunkFamily } from './registerShaderChunks.js';

/** Where the pack goes in a Godot project; the includes name each other by this path. */
export const GODOT_ADDON_PATH = 'res://addons/shoal';

/**
 * One chunk as Godot shading language. The chunks are written in the common subset of GLSL ES
 * and Godot's language, so little changes: the include guard loses its glslify clause (Godot's
 * preprocessor knows neither GLSLIFY nor __VERSION__), and `#if __VERSION__ >= 300` blocks keep
 * their GLSL 3 branch (Godot's texture() is GLSL 3's).
 */
export function toGodotChunk(path: ChunkPath): string {
  return plainChunkSource(path)
    .replace(/^#if !defined\((SHOAL_\w+)\) \|\| defined\(GLSLIFY\)$/m, '#ifndef $1')
    .replace(/^\/\/ glslify keeps a renamed copy.*\n/m, '')
    .replace(/^#if __VERSION__ >= 300\n([\s\S]*?)^#else\n[\s\S]*?^#endif\n/gm, '$1');
}

function familyOf(path: ChunkPath): ChunkFamily {
  return path.slice(0, path.indexOf('/')) as ChunkFamily;
}

/** The families a family's chunks need, other than itself, in a stable order. */
export function godotFamilyDependencies(family: ChunkFamily): ChunkFamily[] {
  const needed = new Set<ChunkFamily>();
  for (const path of allChunkPaths()) {
    if (familyOf(path) !== family) continue;
    for (const dependency of chunkDependencies(path)) if (familyOf(dependency) !== family) needed.add(familyOf(dependency));
  }
  return chunkFamilies.filter((f) => needed.has(f));
}

/** The `.gdshaderinc` of one family: its chunks in dependency order, guarded, including what it needs. */
export function toGodotInclude(family: ChunkFamily): string {
  const guard = `SHOAL_GODOT_${family.toUpperCase()}`;
  const own = allChunkPaths().filter((path) => familyOf(path) === family);
  // order within the family: a chunk after the same-family chunks it requires
  const ordered: ChunkPath[] = [];
  const visit = (path: ChunkPath): void => {
    if (ordered.includes(path)) return;
    for (const dependency of chunkDependencies(path)) if (familyOf(dependency) === family) visit(dependency);
    ordered.push(path);
  };
  own.forEach(visit);
  return [
    `// Shoal for Godot 4 — ${family} (generated from shaders/${family}/*.glsl by @shoal/shaders' build; do not edit).`,
    `// Copy the folder to ${GODOT_ADDON_PATH}/ and #include "${GODOT_ADDON_PATH}/${family}.gdshaderinc".`,
    `#ifndef ${guard}`,
    `#define ${guard}`,
    ...godotFamilyDependencies(family).map((dependency) => `#include "${GODOT_ADDON_PATH}/${dependency}.gdshaderinc"`),
    '',
    ...ordered.map((path) => `// ---- ${path}\n${toGodotChunk(path)}`),
    `#endif // ${guard}`,
    '',
  ].join('\n');
}

/** Every generated file of the Godot pack (addons/shoal/), by file name: a .gdshaderinc per family, water.gdshader and the ShoalWater node. */
export function godotPackFiles(): Record<string, string> {
  const files: Record<string, string> = {};
  for (const family of chunkFamilies) files[`${family}.gdshaderinc`] = toGodotInclude(family);
  files['water.gdshader'] = godotWaterShader();
  files['shoal_water.gd'] = godotWaterNode();
  files['sky.gdshader'] = godotSkyShader();
  return files;
}
