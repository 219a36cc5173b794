/**
 * The water's look parameters and their defaults, once for every engine: @shoal/three's
 * WaterMaterial takes them as its option defaults, and the Godot pack's water.gdshader is
 * generated with them as its uniforms' defaults. Colours are sRGB hex, as three.js's Color and
 * Godot's source_color both read them.
 */
export const WATER_DEFAULTS = {
  fresnel: 'exact' as 'exact' | 'schlick',
  octaves: 3,
  rippleScale: 0.35,
  rippleSpeed: 0.4,
  rippleStrength: 0.012,
  ripplePeriod: 3600,
  normalStrength: 0.12,
  ior: 1.333,
  waterColor: 0x1b4a52,
  waterOpacity: 0.35,
  sunDirection: [0.45, 0.55, -0.7] as [number, number, number],
  sunColor: 0xfff3dd,
  shininess: 200,
  specularStrength: 1.0,
  skyHorizon: 0xbcd3e6,
  skyZenith: 0x3f6fb0,
};
