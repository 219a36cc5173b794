// shoal_waterTransmittance — the share of the light from behind the surface that reaches it
// through `pathLength` of water, per colour channel: Beer–Lambert, exp(−σ·d) with σ each channel's
// extinction per unit length, times 1 − opacity (waterOpacity's constant share of the water's
// colour; 0 leaves the law alone). The rest of the light is the water's own, scattered colour.
// in:  absorption ≥ 0 — extinction per unit length, per channel; pathLength — the distance the
//      light travels in water (below 0 counts as 0); opacity in [0, 1]
// out: per-channel transmittance in [0, 1]
// precision: float32 exp (relative 1e-6)
// glslify keeps a renamed copy of a module per requirer, so the guard is for plain #includes only.
#if !defined(SHOAL_WATER_ABSORPTION) || defined(GLSLIFY)
#define SHOAL_WATER_ABSORPTION

vec3 shoal_waterTransmittance(vec3 absorption, float pathLength, float opacity) {
  return (1.0 - opacity) * exp(-absorption * max(pathLength, 0.0));
}

#endif
#pragma glslify: export(shoal_waterTransmittance)
