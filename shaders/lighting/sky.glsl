// shoal_skyColor — an analytic sky: a horizon-to-zenith gradient with a sun disc and glow, and a
// darker ground tone below the horizon. Cheap enough to shade the reflected ray directly, which
// lets the water skip its reflection pass when nothing but sky stands above it.
// in:  dir — unit view direction; sunDir — unit direction to the sun; horizon, zenith — linear
//      colours; sunColor — linear radiance of the sun's disc
// out: linear colour
// precision: float32; the disc uses pow(·, 2000), so its edge is ~1e-3 rad wide
// glslify keeps a renamed copy of a module per requirer, so the guard is for plain #includes only.
#if !defined(SHOAL_LIGHTING_SKY) || defined(GLSLIFY)
#define SHOAL_LIGHTING_SKY

vec3 shoal_skyColor(vec3 dir, vec3 sunDir, vec3 horizon, vec3 zenith, vec3 sunColor) {
  float up = clamp(dir.y, -1.0, 1.0);
  // sqrt widens the bright band near the horizon, as aerial perspective does
  vec3 sky = mix(horizon, zenith, sqrt(max(up, 0.0)));
  vec3 ground = horizon * 0.35;
  vec3 base = up >= 0.0 ? sky : mix(horizon, ground, sqrt(-up));
  float toSun = max(dot(dir, sunDir), 0.0);
  return base + sunColor * (pow(toSun, 2000.0) + 0.04 * pow(toSun, 32.0));
}

#endif
#pragma glslify: export(shoal_skyColor)
