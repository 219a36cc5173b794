// shoal_srgbToLinear — decodes sRGB-encoded colour to linear light (IEC 61966-2-1, the exact
// piecewise curve). For renderers that hand a shader encoded colours and show its output as it
// is — Godot's Compatibility renderer, whose own lighting runs on encoded values: decode the
// inputs, shade in linear light as the other engines do, and encode the result
// (lighting/linear-to-srgb.glsl).
// in:  c — encoded channels, ≥ 0 (negative values are taken as 0)
// out: linear channels
// precision: float32; pow() is good to a few ulp, far below an 8-bit step
// glslify keeps a renamed copy of a module per requirer, so the guard is for plain #includes only.
#if !defined(SHOAL_LIGHTING_SRGB_TO_LINEAR) || defined(GLSLIFY)
#define SHOAL_LIGHTING_SRGB_TO_LINEAR

vec3 shoal_srgbToLinear(vec3 c) {
  c = max(c, vec3(0.0));
  return mix(pow((c + 0.055) / 1.055, vec3(2.4)), c / 12.92, vec3(lessThanEqual(c, vec3(0.04045))));
}

#endif
#pragma glslify: export(shoal_srgbToLinear)
