// The materials' shader sources with Shoal's includes resolved here, per material: `#include
// <shoal_noise>` and the other families (@shoal/shaders' chunks, embedded at build time) and this package's own parts
// (glsl/terrain-displacement.glsl, glsl/inverse-tone-mapping.glsl). Nothing is written into
// three's global ShaderChunk, so two copies of Shoal in one page cannot overwrite each other's chunks.
import { families } from './families.generated.js';
import { glsl } from './glsl.generated.js';

const parts: Record<string, string> = {
  shoal_terrain_displacement: glsl['terrain-displacement.glsl'],
  shoal_inverse_tone_mapping: glsl['inverse-tone-mapping.glsl'],
};
function includeOf(name: string): string | undefined {
  if (name in parts) return parts[name];
  const family = name.slice('shoal_'.length);
  // (embedded at build time, without comments: scripts/embed-shaders.mjs)
  return name.startsWith('shoal_') && Object.hasOwn(families, family) ? families[family as keyof typeof families] : undefined;
}

/** `source` with every `#include <shoal_…>` replaced by its code (repeatedly: parts include families); three's own includes stay. */
export function resolveShoalIncludes(source: string): string {
  let out = source;
  for (let depth = 0; depth < 4; depth++) {
    const next = out.replace(/^[ \t]*#include\s+<(shoal_\w+)>[^\n]*$/gm, (line, name: string) => {
      const code = includeOf(name);
      if (code === undefined) throw new Error(`@shoal/three: unknown shader include <${name}>`);
      return code;
    });
    if (next === out) return out;
    out = next;
  }
  return out;
}
