import { Color, Vector3, type Object3D } from 'three';
import { WATER_DEFAULTS } from '@shoal/shaders';
import { checkColor, checkDirection, checkKnownKeys, checkOptionsObject } from './options.js';

export interface WaterEnvironmentOptions {
  /** Direction towards the sun (normalised). Default [0.45, 0.55, -0.7]. */
  sunDirection?: Vector3 | [number, number, number];
  sunColor?: Color | number | string;
  skyHorizon?: Color | number | string;
  skyZenith?: Color | number | string;
}

/** The options of WaterEnvironment, which WaterMaterial, Terrain and Sky accept in its place. */
export const ENVIRONMENT_KEYS = ['sunDirection', 'sunColor', 'skyHorizon', 'skyZenith'] as const;
type EnvironmentKey = (typeof ENVIRONMENT_KEYS)[number];

/**
 * The sun and the sky, shared: the water's glints and reflected sky, the terrain's light and the
 * Sky's colours all read these very objects (their uniforms hold them), so changing
 * `environment.sunDirection` moves the sun everywhere at once, with nothing to sync per frame.
 * A Sky makes one (`sky.environment`); hand it to `new WaterSystem({ environment })` and
 * `createTerrain({ environment })`.
 */
export class WaterEnvironment {
  readonly sunDirection: Vector3;
  readonly sunColor: Color;
  readonly skyHorizon: Color;
  readonly skyZenith: Color;
  /**
   * The object that draws this sky, if any (a Sky sets itself). The water leaves it out of its
   * pass decisions, shades its reflection analytically, and hides it where the scene beyond the
   * surface is rendered from above (nothing there is sky).
   */
  sky: Object3D | null = null;

  /**
   * @param owner, names — for errors only: who validates, and what the owner calls each option
   *   (a Sky's horizon is the environment's skyHorizon).
   */
  constructor(options: WaterEnvironmentOptions = {}, owner = 'WaterEnvironment', names: Partial<Record<EnvironmentKey, string>> = {}) {
    const given = checkOptionsObject(owner, options);
    checkKnownKeys(owner, given, ENVIRONMENT_KEYS);
    const o = { ...WATER_DEFAULTS, ...given };
    this.sunDirection = checkDirection(owner, names.sunDirection ?? 'sunDirection', o.sunDirection);
    this.sunColor = checkColor(owner, names.sunColor ?? 'sunColor', o.sunColor);
    this.skyHorizon = checkColor(owner, names.skyHorizon ?? 'skyHorizon', o.skyHorizon);
    this.skyZenith = checkColor(owner, names.skyZenith ?? 'skyZenith', o.skyZenith);
  }
}

/**
 * The environment an object was given, or one made from its own sun/sky options; both at once is
 * an error (which would win is not obvious, and nothing is silently overwritten).
 */
export function environmentFrom(owner: string, given: Record<string, unknown>, keys: Partial<Record<EnvironmentKey, string>>): WaterEnvironment {
  const own: Record<string, unknown> = {};
  for (const key of ENVIRONMENT_KEYS) {
    const name = keys[key];
    if (name !== undefined && given[name] !== undefined) own[key] = given[name];
  }
  const shared = given.environment;
  // (an object's own sun/sky option names map onto the environment's; a WaterEnvironment is made with them)
  if (shared === undefined) return new WaterEnvironment(own as WaterEnvironmentOptions, owner, keys);
  if (!(shared instanceof WaterEnvironment)) throw new TypeError(`${owner}: environment must be a WaterEnvironment (for example sky.environment), got ${typeof shared}`);
  const clash = Object.keys(own).map((key) => keys[key as EnvironmentKey]!);
  if (clash.length > 0) throw new TypeError(`${owner}: give either environment or ${clash.join(', ')}, not both (the environment's sun and sky are shared)`);
  return shared;
}
