// shoal_edgeSafeUV — a distorted lookup that stays inside its texture.
// Plain uv + offset leaves the texture near its borders, where the lookup either clamps (a smear of
// edge texels) or wraps (the opposite side bleeds in). Here each component of the offset fades to
// zero as the undistorted uv nears the border, so the result never passes the outermost texel
// centre and the distortion stays continuous.
// in:  uv — undistorted coordinate; offset — the distortion; texel — 1 / texture size
// out: uv' within [texel/2, 1 − texel/2]²
// precision: float32
// glslify keeps a renamed copy of a module per requirer, so the guard is for plain #includes only.
#if !defined(SHOAL_WATER_EDGE_SAFE) || defined(GLSLIFY)
#define SHOAL_WATER_EDGE_SAFE

vec2 shoal_edgeSafeUV(vec2 uv, vec2 offset, vec2 texel) {
  vec2 lo = 0.5 * texel;
  vec2 hi = 1.0 - 0.5 * texel;
  vec2 room = max(min(uv - lo, hi - uv), 0.0);
  vec2 fade = clamp(room / max(abs(offset), 1e-6), 0.0, 1.0);
  return clamp(uv + offset * fade, lo, hi);
}

#endif
#pragma glslify: export(shoal_edgeSafeUV)
