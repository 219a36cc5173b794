// shoal_waterAbsorbed — what is seen through `pathLength` of water: `seen` dimmed by Beer–Lambert's
// transmittance (water/absorption.glsl), the light it loses made up by the water's own scattered
// colour. The water's composite calls it on the refraction (from above) and on all the surface
// shows (from below), so every engine absorbs alike.
// in:  seen — linear colour of what lies beyond the water; scatter — the water's own colour;
//      absorption ≥ 0 per unit length, per channel; pathLength; opacity in [0, 1]
// out: linear RGB
// precision: float32; that of water/absorption.glsl
// glslify keeps a renamed copy of a module per requirer, so the guard is for plain #includes only.
#if !defined(SHOAL_WATER_ABSORBED) || defined(GLSLIFY)
#define SHOAL_WATER_ABSORBED
#pragma glslify: shoal_waterTransmittance = require(./absorption.glsl)

vec3 shoal_waterAbsorbed(vec3 seen, vec3 scatter, vec3 absorption, float pathLength, float opacity) {
  return mix(scatter, seen, shoal_waterTransmittance(absorption, pathLength, opacity));
}

#endif
#pragma glslify: export(shoal_waterAbsorbed)
