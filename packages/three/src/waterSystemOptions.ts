import { checkBoolean, checkChoice, checkKnownKeys, checkNumber, checkOptionsObject } from './options.js';
import { Layers } from 'three';
import type { ClipMode, ReflectionUpdate } from './passes/ReflectionPass.js';
import { chooseQualityProfile } from './quality.js';
import { ENVIRONMENT_KEYS, environmentFrom } from './WaterEnvironment.js';
import { WATER_MATERIAL_DEFAULTS, type WaterMaterialOptions } from './WaterMaterial.js';
import { WEBGL_WATER_KEYS } from './waterMaterialOptions.js';

export type RefractionMode = 'separate' | 'reuse';
export type ReflectionMethod = 'planar' | 'screenSpace';

export interface WaterSystemOptions extends WaterMaterialOptions {
  /** Side of the square water plane in world units, > 0. Default 200. */
  size?: number;
  /** Height of the water plane (y), finite. Default 0. Rotate or scale the system as any Object3D: it reflects in its own plane. */
  level?: number;
  /** Reflection/refraction target size as a share of the view being drawn, in (0, 1]. Default 0.5. */
  resolutionScale?: number;
  /** How the reflection keeps only what is on the camera's side: 'oblique' near plane (default) or 'clipPlane'. */
  clipMode?: ClipMode;
  /** Offset of the clip plane into the clipped side, ≥ 0 world units: hides seams at the waterline. Default 0.01. */
  clipBias?: number;
  /**
   * 'separate' (the paper's method): the scene beyond the water is rendered again into its own
   * target. 'reuse': the opaque scene drawn before the water is copied and looked up instead —
   * no second scene pass (the default; see README for when it falls back to 'separate').
   */
  refraction?: RefractionMode;
  /**
   * 'planar' (the paper's method, the default): the scene is drawn again from the mirrored camera.
   * 'screenSpace': the reflection is found in the opaque pass's image by a ray march against its
   * depth, with no second drawing of the scene; where it finds nothing on screen (off screen, or
   * hidden in the view) the sky is reflected. Frames it cannot serve use the planar pass (README).
   */
  reflectionMethod?: ReflectionMethod;
  /** Skip passes that add nothing (no geometry on that side, or only sky). Default true. */
  skipEmptyPasses?: boolean;
  /**
   * 'always' (default): the reflection is rendered every frame. 'onChange': only when the camera
   * or anything the scene shows changed (matrices, geometry, materials and their uniforms, lights,
   * background); call `invalidate()` for what it cannot see. The ripples' clock alone never
   * re-renders it. 'onChange' also keeps the copy of the opaque pass ('reuse' refraction, the
   * screen-space reflection; on WebGPURenderer three's copy nodes, the colour's and the depth's),
   * not taking it again, while neither the view it was taken of nor the renderer's settings for
   * it changed; a renderer that does not clear before each render (autoClear off, as an
   * EffectComposer's passes set it) copies every frame, as do views that alternate (a split
   * screen, XR), a scene with another water whose clock runs, and on WebGLRenderer an eye under
   * the water; what the signature cannot see (see invalidate()) leaves the refraction, not only
   * the reflection, as it was until then.
   */
  reflectionUpdate?: ReflectionUpdate;
  /** The layers the reflection draws (with the camera's own): a THREE.Layers. Default: all. */
  reflectionLayers?: Layers;
  /**
   * 'auto' (default): a mesh of yours whose geometry is a three PlaneGeometry of 64 or more
   * segments a side (a heightfield), under one of three's built-in materials, is drawn by the
   * mirror from above with every fourth row and column of its own vertices, as Shoal's terrain is
   * (its reflectionSegments); a rippled reflection shows no more (docs/bench gives the cost and
   * the difference). Shader materials, onBeforeCompile, node materials that move vertices,
   * wireframe and flat shading are drawn whole (packages/three README). `null`: every grid drawn
   * whole. One mesh is kept whole by `mesh.userData.shoalReflectionProxy = null`, or given a
   * stand-in of your own there.
   */
  reflectionGrids?: 'auto' | null;
  /**
   * 'auto' picks, from the configurations the benchmark measured (docs/bench), the cheapest whose
   * error against the ray-traced reference is within `errorBudget`; options given explicitly
   * still win. Default 'manual'.
   */
  quality?: 'manual' | 'auto';
  /**
   * With quality 'auto': the largest acceptable error, the whole-frame mean CIEDE2000 against the
   * converged reference over the bench's views (docs/bench; ~1–2.5 is one just-noticeable
   * difference), in [0, 100]. Default 4.
   */
  errorBudget?: number;
}

export const SYSTEM_DEFAULTS = {
  size: 200,
  level: 0,
  resolutionScale: 0.5,
  clipMode: 'oblique' as ClipMode,
  clipBias: 0.01,
  // measured by the benchmark: the same error against the reference, ~1.6× cheaper (docs/bench)
  refraction: 'reuse' as RefractionMode,
  reflectionMethod: 'planar' as ReflectionMethod,
  skipEmptyPasses: true,
  reflectionUpdate: 'always' as ReflectionUpdate,
  reflectionLayers: null as Layers | null,
  reflectionGrids: 'auto' as 'auto' | null,
  quality: 'manual' as 'manual' | 'auto',
  errorBudget: 4,
};

const OWNER = 'WaterSystem';
const KNOWN = [...Object.keys(SYSTEM_DEFAULTS), ...Object.keys(WATER_MATERIAL_DEFAULTS), 'environment', ...WEBGL_WATER_KEYS];

export interface ResolvedWaterSystemOptions {
  size: number;
  level: number;
  resolutionScale: number;
  clipMode: ClipMode;
  clipBias: number;
  refraction: RefractionMode;
  reflectionMethod: ReflectionMethod;
  skipEmptyPasses: boolean;
  reflectionUpdate: ReflectionUpdate;
  /** Mask of the layers the reflection draws. */
  reflectionLayers: number;
  /** Whether users' large plane grids are thinned in the mirror (GridStandIns). */
  reflectionGrids: boolean;
  /** The measured profile quality 'auto' chose, or null. */
  qualityProfile: string | null;
  material: WaterMaterialOptions;
}

/** Validates a WaterSystem's options once; quality 'auto' merges the chosen profile under the options given. */
export function resolveWaterSystemOptions(options: unknown): ResolvedWaterSystemOptions {
  const given = checkOptionsObject(OWNER, options);
  checkKnownKeys(OWNER, given, KNOWN);
  const quality = checkChoice(OWNER, 'quality', given.quality === undefined ? SYSTEM_DEFAULTS.quality : given.quality, ['manual', 'auto'] as const);
  const errorBudget = checkNumber(OWNER, 'errorBudget', given.errorBudget === undefined ? SYSTEM_DEFAULTS.errorBudget : given.errorBudget, { min: 0, max: 100 });
  const profile = quality === 'auto' ? chooseQualityProfile(errorBudget) : null;
  // the chosen profile's options, under the ones given explicitly (the caller's object is not touched)
  const chosen: Record<string, unknown> = { ...(profile?.options ?? {}), ...given };
  const o = { ...SYSTEM_DEFAULTS, ...chosen };
  const material: Record<string, unknown> = {};
  for (const key of [...Object.keys(WATER_MATERIAL_DEFAULTS), ...WEBGL_WATER_KEYS]) if (chosen[key] !== undefined && !ENVIRONMENT_KEYS.includes(key as never)) material[key] = chosen[key];
  // the sun and sky, checked here so errors name the WaterSystem
  material.environment = environmentFrom(OWNER, chosen, { sunDirection: 'sunDirection', sunColor: 'sunColor', skyHorizon: 'skyHorizon', skyZenith: 'skyZenith' });
  return {
    size: checkNumber(OWNER, 'size', o.size, { min: 0, minExclusive: true, max: 1e7 }),
    level: checkNumber(OWNER, 'level', o.level, { min: -1e7, max: 1e7 }),
    resolutionScale: checkNumber(OWNER, 'resolutionScale', o.resolutionScale, { min: 0, minExclusive: true, max: 1 }),
    clipMode: checkChoice(OWNER, 'clipMode', o.clipMode, ['oblique', 'clipPlane'] as const),
    clipBias: checkNumber(OWNER, 'clipBias', o.clipBias, { min: 0, max: 1e3 }),
    refraction: checkChoice(OWNER, 'refraction', o.refraction, ['separate', 'reuse'] as const),
    reflectionMethod: checkChoice(OWNER, 'reflectionMethod', o.reflectionMethod, ['planar', 'screenSpace'] as const),
    skipEmptyPasses: checkBoolean(OWNER, 'skipEmptyPasses', o.skipEmptyPasses),
    reflectionUpdate: checkChoice(OWNER, 'reflectionUpdate', o.reflectionUpdate, ['always', 'onChange'] as const),
    reflectionLayers: checkLayers(o.reflectionLayers),
    reflectionGrids: checkReflectionGrids(OWNER, o.reflectionGrids),
    qualityProfile: profile?.name ?? null,
    material: material as WaterMaterialOptions,
  };
}

/** reflectionGrids: 'auto' (true) or null (false); nothing else. */
export function checkReflectionGrids(owner: string, value: unknown): boolean {
  if (value === 'auto' || value === null) return value === 'auto';
  throw new RangeError(`${owner}: reflectionGrids must be 'auto' or null, got ${typeof value === 'string' ? `'${value}'` : String(value)}`);
}

/** A THREE.Layers (its mask), or null for all layers. */
function checkLayers(value: unknown): number {
  if (value === null || value === undefined) return 0xffffffff | 0;
  if (!(value instanceof Layers) && !(typeof value === 'object' && Number.isInteger((value as { mask?: unknown }).mask))) {
    throw new TypeError(`${OWNER}: reflectionLayers must be a THREE.Layers (e.g. new THREE.Layers() with .enable(n)), got ${typeof value === 'object' ? JSON.stringify(value) : String(value)}`);
  }
  return (value as Layers).mask;
}
