// shoal_waterAbsorbed — what is seen through water: `seen` dimmed by the transmittance of its path
// (Beer–Lambert's, water/absorption.glsl), the light it loses made up by the water's own scattered
// colour. The water's composite calls it on the refraction (from above) and on all the surface
// shows (from below), so every engine absorbs alike.
// in:  seen — linear colour of what lies beyond the water; scatter — the water's own colour;
//      transmittance in [0, 1] per channel
// out: linear RGB
// precision: float32
// glslify keeps a renamed copy of a module per requirer, so the guard is for plain #includes only.
#if !defined(SHOAL_WATER_ABSORBED) || defined(GLSLIFY)
#define SHOAL_WATER_ABSORBED

vec3 shoal_waterAbsorbed(vec3 seen, vec3 scatter, vec3 transmittance) {
  return mix(scatter, seen, transmittance);
}

#endif
#pragma glslify: export(shoal_waterAbsorbed)
