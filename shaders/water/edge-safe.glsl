// shoal_edgeSafeUV — a distorted lookup that stays inside its texture.
// Plain uv + offset leaves the texture near its borders, where the lookup either clamps (a smear:
// every pixel within |offset| of the border reads the same edge texel) or wraps (the opposite
// side bleeds in). Here the offset fades linearly to zero over a band of width `margin` at each
// border, so the distortion stays continuous and monotone (d uv'/d uv ∈ [0, 2]) and, when
// |offset| ≤ margin, never passes the outermost texel centre; a final clamp covers larger offsets.
// in:  uv — undistorted coordinate; offset — the distortion; texel — 1 / texture size;
//      margin > 0 — the largest |offset| component the caller makes (for ripples: their strength)
// out: uv' within [texel/2, 1 − texel/2]²
// precision: float32
// glslify keeps a renamed copy of a module per requirer, so the guard is for plain #includes only.
#if !defined(SHOAL_WATER_EDGE_SAFE) || defined(GLSLIFY)
#define SHOAL_WATER_EDGE_SAFE

vec2 shoal_edgeSafeUV(vec2 uv, vec2 offset, vec2 texel, float margin) {
  vec2 lo = 0.5 * texel;
  vec2 hi = 1.0 - 0.5 * texel;
  vec2 room = max(min(uv - lo, hi - uv), 0.0);
  vec2 fade = clamp(room / margin, 0.0, 1.0);
  return clamp(uv + offset * fade, lo, hi);
}

#endif
#pragma glslify: export(shoal_edgeSafeUV)
