// What the terrain draws into shadow maps: three's own depth (directional and spot lights) and
// distance (point lights) materials, with the terrain's displacement put in where they place the
// vertex, so the shadows have the terrain's shape and not its flat grid's.
import { BasicDepthPacking, MeshDepthMaterial, MeshDistanceMaterial, REVISION, RGBADepthPacking, type IUniform } from 'three';
import type { TerrainUniforms } from './TerrainMaterial.js';
import { resolveShoalIncludes } from './shaderSource.js';

// three r182 turned shadow maps into depth textures; before it they held depth packed into RGBA
const DEPTH_PACKING = Number.parseInt(REVISION, 10) >= 182 ? BasicDepthPacking : RGBADepthPacking;

/** A key of this copy's displacement code: its length and a 32-bit FNV-1a hash of it. */
const PROGRAM_KEY = ((code: string): string => {
  let hash = 0x811c9dc5;
  for (let i = 0; i < code.length; i++) hash = Math.imul(hash ^ code.charCodeAt(i), 0x01000193);
  return `shoal-terrain-${code.length}-${(hash >>> 0).toString(16)}`;
})(resolveShoalIncludes('#include <shoal_terrain_displacement>'));

/** The shape's uniforms (the terrain material's own objects: live changes move the shadow too). */
function shapeUniforms(u: TerrainUniforms): Record<string, IUniform> {
  const { center, sigma, amplitude, base, noiseStrength, noiseScale, seed, shoalHeights, shoalGridColumns } = u;
  return { center, sigma, amplitude, base, noiseStrength, noiseScale, seed, shoalHeights, shoalGridColumns };
}

/** Displaces three's `transformed` (its begin_vertex) by the terrain's height. */
function displace(material: MeshDepthMaterial | MeshDistanceMaterial, uniforms: TerrainUniforms): void {
  material.onBeforeCompile = (shader) => {
    Object.assign(shader.uniforms, shapeUniforms(uniforms));
    shader.vertexShader = resolveShoalIncludes(`#include <shoal_terrain_displacement>\n${shader.vertexShader}`).replace(
      '#include <begin_vertex>',
      'vec3 transformed = vec3(position.x, position.y + shoal_terrainAtVertex(position.xz).x, position.z);',
    );
  };
  // the defines (baked or not) are in three's program key already, and the code is the same for
  // every terrain of this copy of Shoal; another copy's (another version's) must not share its program
  material.customProgramCacheKey = () => PROGRAM_KEY;
}

export interface TerrainShadowMaterials {
  depth: MeshDepthMaterial;
  distance: MeshDistanceMaterial;
}

/** A terrain's depth and distance materials, drawing the shape `uniforms` hold. */
export function createTerrainShadowMaterials(uniforms: TerrainUniforms): TerrainShadowMaterials {
  const depth = new MeshDepthMaterial({ depthPacking: DEPTH_PACKING });
  const distance = new MeshDistanceMaterial();
  depth.name = 'ShoalTerrain.shadowDepth';
  distance.name = 'ShoalTerrain.shadowDistance';
  displace(depth, uniforms);
  displace(distance, uniforms);
  return { depth, distance };
}
