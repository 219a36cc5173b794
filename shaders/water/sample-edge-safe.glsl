// shoal_sampleEdgeSafe — sample a projective texture at a distorted coordinate that stays inside it
// (see water/edge-safe.glsl for why).
// in:  tex — the texture; uv — undistorted coordinate; offset — the distortion (uv units);
//      texel — 1 / texture size; margin — the largest |offset| component (see water/edge-safe.glsl)
// out: the texel colour at the kept-inside coordinate
// precision: that of the sampler
// glslify keeps a renamed copy of a module per requirer, so the guard is for plain #includes only.
#if !defined(SHOAL_WATER_SAMPLE_EDGE_SAFE) || defined(GLSLIFY)
#define SHOAL_WATER_SAMPLE_EDGE_SAFE
#pragma glslify: shoal_edgeSafeUV = require(./edge-safe.glsl)

vec4 shoal_sampleEdgeSafe(sampler2D tex, vec2 uv, vec2 offset, vec2 texel, float margin) {
#if __VERSION__ >= 300
  return texture(tex, shoal_edgeSafeUV(uv, offset, texel, margin));
#else
  return texture2D(tex, shoal_edgeSafeUV(uv, offset, texel, margin));
#endif
}

#endif
#pragma glslify: export(shoal_sampleEdgeSafe)
