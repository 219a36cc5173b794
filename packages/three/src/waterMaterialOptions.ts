// The water material's options, checked once for both renderers' materials (WaterMaterial for
// WebGLRenderer, WaterNodeMaterial for WebGPURenderer): the same option gets the same error.
import { Color, Vector3 } from 'three';
import { WATER_DEFAULTS } from '@shoal/shaders';
import { environmentFrom, type WaterEnvironment } from './WaterEnvironment.js';
import { checkChoice, checkColor, checkKnownKeys, checkNumber, checkOptionsObject } from './options.js';
import type { FresnelMode, WaterLookups } from './WaterMaterial.js';

/** The shared water defaults (@shoal/shaders' WATER_DEFAULTS: the Godot pack is generated with the same). */
export const WATER_MATERIAL_DEFAULTS = { ...WATER_DEFAULTS, fresnel: WATER_DEFAULTS.fresnel as FresnelMode };

// absorption, lookups, samples, shorelineWidth and shoreFoam are not in the shared defaults (the Godot pack's own properties; WebGPU lacks some)
export const WEBGL_WATER_KEYS = ['absorption', 'lookups', 'samples', 'shorelineWidth', 'shoreFoam'] as const;
const KNOWN = [...Object.keys(WATER_MATERIAL_DEFAULTS), 'environment', ...WEBGL_WATER_KEYS];
export const LOOKUPS = ['offset', 'traced'] as const;
export const SAMPLES_RANGE = { min: 1, max: 6, integer: true };
/** The shoreline's width in water depth (world units); 0: a hard line, as the paper's. */
export const SHORELINE_RANGE = { min: 0, max: 1000 };
/** The foam's cover at the waterline; 0: none. */
export const SHORE_FOAM_RANGE = { min: 0, max: 1 };
export const WATER_MATERIAL_OWNER = 'WaterMaterial';

export interface ResolvedWaterMaterialOptions {
  fresnel: FresnelMode;
  octaves: number;
  rippleScale: number;
  rippleSpeed: number;
  rippleStrength: number;
  ripplePeriod: number;
  normalStrength: number;
  ior: number;
  waterColor: Color;
  waterOpacity: number;
  shininess: number;
  specularStrength: number;
  /** Beer–Lambert extinction per world unit, per channel (0: none, the constant waterOpacity alone). */
  absorption: Vector3;
  lookups: WaterLookups;
  samples: number;
  /** The water depth (world units) over which the water fades in from the shore (0: off). */
  shorelineWidth: number;
  /** The foam's cover at the waterline, along the shoreline's band (0: none). */
  shoreFoam: number;
  environment: WaterEnvironment;
}

export function resolveWaterMaterialOptions(options: unknown): ResolvedWaterMaterialOptions {
  const OWNER = WATER_MATERIAL_OWNER;
  const given = checkOptionsObject(OWNER, options);
  checkKnownKeys(OWNER, given, KNOWN);
  const o = { ...WATER_MATERIAL_DEFAULTS, ...given } as typeof WATER_MATERIAL_DEFAULTS;
  return {
    fresnel: checkChoice(OWNER, 'fresnel', o.fresnel, ['exact', 'schlick'] as const),
    octaves: checkNumber(OWNER, 'octaves', o.octaves, { min: 1, max: 6, integer: true }),
    environment: environmentFrom(OWNER, given, { sunDirection: 'sunDirection', sunColor: 'sunColor', skyHorizon: 'skyHorizon', skyZenith: 'skyZenith' }),
    rippleScale: checkNumber(OWNER, 'rippleScale', o.rippleScale, { min: 0, minExclusive: true, max: 1e3 }),
    rippleSpeed: checkNumber(OWNER, 'rippleSpeed', o.rippleSpeed, { min: 0, max: 1e3 }),
    rippleStrength: checkNumber(OWNER, 'rippleStrength', o.rippleStrength, { min: 0, max: 0.2 }),
    ripplePeriod: checkNumber(OWNER, 'ripplePeriod', o.ripplePeriod, { min: 0, minExclusive: true, max: 1e6 }),
    normalStrength: checkNumber(OWNER, 'normalStrength', o.normalStrength, { min: 0, max: 10 }),
    ior: checkNumber(OWNER, 'ior', o.ior, { min: 1, max: 3 }),
    waterColor: checkColor(OWNER, 'waterColor', o.waterColor),
    waterOpacity: checkNumber(OWNER, 'waterOpacity', o.waterOpacity, { min: 0, max: 1 }),
    shininess: checkNumber(OWNER, 'shininess', o.shininess, { min: 0, minExclusive: true, max: 1e4 }),
    specularStrength: checkNumber(OWNER, 'specularStrength', o.specularStrength, { min: 0, max: 100 }),
    absorption: checkAbsorption(OWNER, (given as { absorption?: unknown }).absorption ?? 0),
    lookups: checkChoice(OWNER, 'lookups', given.lookups === undefined ? 'offset' : given.lookups, LOOKUPS),
    samples: checkNumber(OWNER, 'samples', given.samples === undefined ? 1 : given.samples, SAMPLES_RANGE),
    shorelineWidth: checkNumber(OWNER, 'shorelineWidth', given.shorelineWidth === undefined ? 0 : given.shorelineWidth, SHORELINE_RANGE),
    shoreFoam: checkNumber(OWNER, 'shoreFoam', given.shoreFoam === undefined ? 0 : given.shoreFoam, SHORE_FOAM_RANGE),
  };
}

/** The largest extinction per world unit accepted: light falls e^-1000-fold within one unit, opaque. */
export const MAX_ABSORPTION = 1000;

/** `absorption` as the option and the setter take it: one number for every channel, or [r, g, b] / a Vector3, each in [0, 1000] per world unit. */
export function checkAbsorption(owner: string, value: unknown): Vector3 {
  const range = { min: 0, max: MAX_ABSORPTION };
  if (typeof value === 'number') {
    const sigma = checkNumber(owner, 'absorption', value, range);
    return new Vector3(sigma, sigma, sigma);
  }
  const parts = value instanceof Vector3 ? [value.x, value.y, value.z] : Array.isArray(value) && value.length === 3 ? value : null;
  if (!parts) throw new TypeError(`${owner}: absorption must be a number or [r, g, b] per world unit, each in [0, ${MAX_ABSORPTION}], got ${JSON.stringify(value)}`);
  return new Vector3(...parts.map((p, i) => checkNumber(owner, `absorption[${i}]`, p, range)));
}
