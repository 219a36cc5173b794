// A terrain's options, checked once for both renderers' terrains (Terrain for WebGLRenderer,
// @shoal/three/webgpu's for WebGPURenderer): the same option gets the same error.
import type { Color, Vector2, Vector3 } from 'three';
import { WATER_DEFAULTS } from '@shoal/shaders';
import { checkBoolean, checkColor, checkKnownKeys, checkNumber, checkOptionsObject, checkVector2 } from './options.js';
import type { TerrainUniforms } from './TerrainMaterial.js';
import { environmentFrom, type WaterEnvironment } from './WaterEnvironment.js';

export interface TerrainOptions {
  /** Any number in [-1000, 1000]: picks the noise (the paper's "one number changes the look"). Default 1. */
  seed?: number;
  /** Noise on the Gaussian's amplitude and spreads, in [0, 4] (0: a perfect Gaussian). Default 0.45. */
  noiseStrength?: number;
  /** Gaussian amplitude A in world units, in [-1e4, 1e4]; negative makes a valley. Default -7. */
  amplitude?: number;
  /** Spreads (σx, σz), each in [1e-4, 1e6] world units. Default [26, 20]. */
  sigma?: [number, number] | Vector2;
  /** Centre (x0, z0) of the Gaussian. Default [0, 0]. */
  center?: [number, number] | Vector2;
  /** Height far from the centre. Default 2.5. */
  base?: number;
  /** Noise frequency, features per world unit, > 0. Default 0.035. */
  noiseScale?: number;
  /** Side of the square grid in world units, > 0. Default 160. */
  size?: number;
  /** Grid cells per side, an integer in [1, 2048]. Default 192. */
  segments?: number;
  /**
   * Grid cells per side of a coarser copy that a water's reflection draws instead (a rippled,
   * half-resolution mirror needs less detail), an integer in [1, segments]; null: the reflection
   * draws the terrain itself; 'auto': a quarter of `segments` (rounded up) for a grid of 64 cells
   * or more, none for a smaller one, which costs little to draw again. Default 'auto'. On the
   * bench's lake (192 cells) the quarter changes the error against the converged reference by
   * under 0.01 ΔE00 in every view and takes Shoal's GPU time in Chromium from about 2× the
   * floor's to about 1.15× (docs/bench/README.md).
   */
  reflectionSegments?: number | 'auto' | null;
  /**
   * Compute the heights once, on the GPU, and fetch them per vertex instead of evaluating the noise
   * in every vertex of every pass; baked again when a shape uniform (seed, amplitude, base,
   * noiseStrength, noiseScale, center, sigma) changes. The same float32 heights either way. Needs
   * float render targets (EXT_color_buffer_float); without them the terrain computes per vertex.
   * Default true.
   */
  bakeHeights?: boolean;
  /** Height where mud turns to grass. Default 0.6. */
  shoreHeight?: number;
  /** Half-width of the mud/grass blend, > 0. Default 0.6. */
  shoreBlend?: number;
  /** Frequency of the colour and bump noise, > 0. Default 0.15. */
  colorNoiseScale?: number;
  /** Height of the fine bump in world units, in [0, 10]. Default 0.15. */
  detailStrength?: number;
  /** Octaves of the colour/bump noise, 1–6. Default 3. */
  octaves?: number;
  grassColor?: Color | number | string;
  mudColor?: Color | number | string;
  sandColor?: Color | number | string;
  sunDirection?: Vector3 | [number, number, number];
  sunColor?: Color | number | string;
  /** The shared sun (for example `sky.environment`) instead of sunDirection and sunColor. */
  environment?: WaterEnvironment;
  ambientColor?: Color | number | string;
}

export const TERRAIN_DEFAULTS = {
  seed: 1,
  noiseStrength: 0.45,
  amplitude: -7,
  sigma: [26, 20] as [number, number],
  center: [0, 0] as [number, number],
  base: 2.5,
  noiseScale: 0.035,
  size: 160,
  segments: 192,
  reflectionSegments: 'auto' as number | 'auto' | null,
  bakeHeights: true,
  shoreHeight: 0.6,
  shoreBlend: 0.6,
  colorNoiseScale: 0.15,
  detailStrength: 0.15,
  octaves: 3,
  grassColor: 0x4d7a2a,
  mudColor: 0x5a4530,
  sandColor: 0xc2b080,
  sunDirection: WATER_DEFAULTS.sunDirection,
  sunColor: WATER_DEFAULTS.sunColor,
  ambientColor: 0x8797a8,
};

const OWNER = 'createTerrain';

/** A terrain's options, checked (the same errors for WebGLRenderer's Terrain and WebGPURenderer's), as the uniforms' values and the grid. */
export function resolveTerrainOptions(options: unknown): { uniforms: TerrainUniforms; size: number; segments: number; octaves: number; environment: WaterEnvironment; bake: boolean; reflectionSegments: number | null } {
  const given = checkOptionsObject(OWNER, options);
  checkKnownKeys(OWNER, given, [...Object.keys(TERRAIN_DEFAULTS), 'environment']);
  const environment = environmentFrom(OWNER, given, { sunDirection: 'sunDirection', sunColor: 'sunColor' });
  const o = { ...TERRAIN_DEFAULTS, ...given } as typeof TERRAIN_DEFAULTS;
  const size = checkNumber(OWNER, 'size', o.size, { min: 0, minExclusive: true, max: 1e6 });
  const segments = checkNumber(OWNER, 'segments', o.segments, { min: 1, max: 2048, integer: true });
  const uniforms: TerrainUniforms = {
    center: { value: checkVector2(OWNER, 'center', o.center, { min: -1e6, max: 1e6 }) },
    sigma: { value: checkVector2(OWNER, 'sigma', o.sigma, { min: 1e-4, max: 1e6 }) },
    amplitude: { value: checkNumber(OWNER, 'amplitude', o.amplitude, { min: -1e4, max: 1e4 }) },
    base: { value: checkNumber(OWNER, 'base', o.base, { min: -1e4, max: 1e4 }) },
    noiseStrength: { value: checkNumber(OWNER, 'noiseStrength', o.noiseStrength, { min: 0, max: 4 }) },
    noiseScale: { value: checkNumber(OWNER, 'noiseScale', o.noiseScale, { min: 0, minExclusive: true, max: 100 }) },
    seed: { value: checkNumber(OWNER, 'seed', o.seed, { min: -1000, max: 1000 }) },
    shoreHeight: { value: checkNumber(OWNER, 'shoreHeight', o.shoreHeight, { min: -1e4, max: 1e4 }) },
    shoreBlend: { value: checkNumber(OWNER, 'shoreBlend', o.shoreBlend, { min: 0, minExclusive: true, max: 1e4 }) },
    colorNoiseScale: { value: checkNumber(OWNER, 'colorNoiseScale', o.colorNoiseScale, { min: 0, minExclusive: true, max: 100 }) },
    detailStrength: { value: checkNumber(OWNER, 'detailStrength', o.detailStrength, { min: 0, max: 10 }) },
    grassColor: { value: checkColor(OWNER, 'grassColor', o.grassColor) },
    mudColor: { value: checkColor(OWNER, 'mudColor', o.mudColor) },
    sandColor: { value: checkColor(OWNER, 'sandColor', o.sandColor) },
    sunDirection: { value: environment.sunDirection },
    sunColor: { value: environment.sunColor },
    ambientColor: { value: checkColor(OWNER, 'ambientColor', o.ambientColor) },
    shoalHeights: { value: null },
    shoalGridColumns: { value: segments + 1 },
  };
  const octaves = checkNumber(OWNER, 'octaves', o.octaves, { min: 1, max: 6, integer: true });
  const bake = checkBoolean(OWNER, 'bakeHeights', o.bakeHeights);
  const reflectionSegments = resolveReflectionSegments(o.reflectionSegments, segments);
  return { uniforms, size, segments, octaves, environment, bake, reflectionSegments };
}

/** Grids this small are drawn again whole: a stand-in would save little and cost a program. */
const PROXY_FROM_SEGMENTS = 64;

/** The stand-in's cells per side: 'auto' a quarter of the grid's (from 64 cells), null none. */
function resolveReflectionSegments(value: unknown, segments: number): number | null {
  if (value === null) return null;
  if (value === 'auto') return segments >= PROXY_FROM_SEGMENTS ? Math.ceil(segments / 4) : null;
  if (typeof value === 'number' && Number.isInteger(value) && value >= 1 && value <= segments) return value;
  const shown = typeof value === 'string' ? `'${value}'` : typeof value === 'number' ? String(value) : typeof value;
  const kind = typeof value === 'number' || typeof value === 'string' ? RangeError : TypeError;
  throw new kind(`${OWNER}: reflectionSegments must be 'auto', null or an integer in [1, ${segments}] (the terrain's segments), got ${shown}`);
}
