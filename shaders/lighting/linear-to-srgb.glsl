// shoal_linearToSrgb — encodes linear light as sRGB (IEC 61966-2-1, the exact piecewise curve):
// the inverse of lighting/srgb-to-linear.glsl, for output a renderer shows as it is.
// in:  c — linear channels, ≥ 0 (negative values are taken as 0)
// out: encoded channels
// precision: float32; pow() is good to a few ulp, far below an 8-bit step
// glslify keeps a renamed copy of a module per requirer, so the guard is for plain #includes only.
#if !defined(SHOAL_LIGHTING_LINEAR_TO_SRGB) || defined(GLSLIFY)
#define SHOAL_LIGHTING_LINEAR_TO_SRGB

vec3 shoal_linearToSrgb(vec3 c) {
  c = max(c, vec3(0.0));
  return mix(1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, 12.92 * c, vec3(lessThanEqual(c, vec3(0.0031308))));
}

#endif
#pragma glslify: export(shoal_linearToSrgb)
