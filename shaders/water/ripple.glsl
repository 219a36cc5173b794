// shoal_rippleOffset — animated distortion of the reflection/refraction lookups (Novén 2017, eqs 7–8):
//   nx = snoise(u, v, t),  ny = snoise(u, v + t, c),  with (u, v) = uv · scale and t = time · speed.
// shoal_rippleOffsetAt takes the noise-space (u, v) and t directly, for callers that run the
// clock themselves (water/ripple-clock.glsl keeps t bounded and periodic).
// in:  uv — surface coordinate (world xz or texture uv); time — seconds; scale > 0 — ripples per
//      unit; speed — noise-space units per second; strength — offset size in texture uv
// out: the uv offset, each component in [−strength, strength]
// precision: float32; t must stay small enough to keep sub-unit resolution in the noise's z
//      (|t| < ~1e4; long-running callers use shoal_rippleClock)
// glslify keeps a renamed copy of a module per requirer, so the guard is for plain #includes only.
#if !defined(SHOAL_WATER_RIPPLE) || defined(GLSLIFY)
#define SHOAL_WATER_RIPPLE
#pragma glslify: shoal_snoise = require(../noise/snoise.glsl)

vec2 shoal_rippleOffsetAt(vec2 q, float t, float strength) {
  const float slice = 7.31; // the constant c of eq 8: any slice away from eq 7's z = t
  float nx = shoal_snoise(vec3(q, t));                            // eq 7
  float ny = shoal_snoise(vec3(q.x, q.y + t, slice));             // eq 8
  return strength * vec2(nx, ny);
}

vec2 shoal_rippleOffset(vec2 uv, float time, float scale, float speed, float strength) {
  return shoal_rippleOffsetAt(uv * scale, time * speed, strength);
}

#endif
#pragma glslify: export(shoal_rippleOffset)
