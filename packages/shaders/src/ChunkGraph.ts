import { chunkSources, type ChunkPath } from './chunks.generated.js';

/** Matches `#pragma glslify: name = require(./path.glsl)`: the one place a chunk names what it needs. */
const REQUIRE_PRAGMA = /^[ \t]*#pragma\s+glslify:\s*(\w+)\s*=\s*require\(\s*['"]?([^'")\s]+)['"]?\s*\)[ \t]*$/gm;
/** Any glslify pragma line (require or export): meaningful to glslify only. */
const GLSLIFY_PRAGMA = /^[ \t]*#pragma\s+glslify:.*(?:\r?\n|$)/gm;

export function isChunkPath(path: string): path is ChunkPath {
  return Object.prototype.hasOwnProperty.call(chunkSources, path);
}

function joinChunkPath(from: string, request: string): string {
  const parts = from.split('/').slice(0, -1);
  for (const part of request.split('/')) {
    if (part === '.' || part === '') continue;
    if (part === '..') parts.pop();
    else parts.push(part);
  }
  return parts.join('/');
}

/** The chunks that `path` requires directly, as chunk paths. */
export function chunkDependencies(path: ChunkPath): ChunkPath[] {
  const found: ChunkPath[] = [];
  for (const match of chunkSources[path].matchAll(REQUIRE_PRAGMA)) {
    const request = match[2] ?? '';
    const target = request.startsWith('.') ? joinChunkPath(path, request) : request.replace(/^@shoal\/shaders\//, '');
    if (!isChunkPath(target)) {
      throw new Error(`Shader chunk '${path}' requires '${request}', which is not a chunk of @shoal/shaders`);
    }
    found.push(target);
  }
  return found;
}

/** `paths` and everything they need, each once, every chunk after its dependencies. */
export function orderChunks(paths: readonly ChunkPath[]): ChunkPath[] {
  const ordered: ChunkPath[] = [];
  const state = new Map<ChunkPath, 'visiting' | 'done'>();
  const visit = (path: ChunkPath, trail: ChunkPath[]): void => {
    const seen = state.get(path);
    if (seen === 'done') return;
    if (seen === 'visiting') throw new Error(`Shader chunks require each other in a cycle: ${[...trail, path].join(' → ')}`);
    state.set(path, 'visiting');
    for (const dependency of chunkDependencies(path)) visit(dependency, [...trail, path]);
    state.set(path, 'done');
    ordered.push(path);
  };
  for (const path of paths) visit(path, []);
  return ordered;
}

/** A chunk's source without the glslify pragmas, for plain GLSL (which does not know them). */
export function plainChunkSource(path: ChunkPath): string {
  return chunkSources[path].replace(GLSLIFY_PRAGMA, '');
}

/** Plain GLSL for `paths` with everything they need inlined before them: compiles on its own. */
export function resolveChunks(paths: readonly ChunkPath[]): string {
  return orderChunks(paths)
    .map((path) => `// ---- @shoal/shaders/${path}\n${plainChunkSource(path)}`)
    .join('\n');
}

export function allChunkPaths(): ChunkPath[] {
  return Object.keys(chunkSources).filter(isChunkPath).sort();
}

/** Every chunk, in dependency order, as one file for copy-paste into another engine. */
export function bundleChunks(): string {
  const header = [
    '// Shoal — every GLSL chunk of @shoal/shaders in dependency order (GLSL ES 3.00; ES 1.00 where the',
    '// language allows). Generated from the shaders/ folder; paste it after your #version and precision lines.',
    '// Options (define before this text): SHOAL_SNOISE_LEGACY, SHOAL_FBM_OCTAVES.',
    '',
  ].join('\n');
  return header + resolveChunks(allChunkPaths());
}
