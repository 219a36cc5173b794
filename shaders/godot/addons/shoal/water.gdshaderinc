// Shoal for Godot 4 — water (generated from shaders/water/*.glsl by @shoal/shaders' build; do not edit).
// Copy the folder to res://addons/shoal/ and #include "res://addons/shoal/water.gdshaderinc".
#ifndef SHOAL_GODOT_WATER
#define SHOAL_GODOT_WATER
#include "res://addons/shoal/noise.gdshaderinc"

// ---- water/edge-safe.glsl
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
#ifndef SHOAL_WATER_EDGE_SAFE
#define SHOAL_WATER_EDGE_SAFE

vec2 shoal_edgeSafeUV(vec2 uv, vec2 offset, vec2 texel, float margin) {
  vec2 lo = 0.5 * texel;
  vec2 hi = 1.0 - 0.5 * texel;
  vec2 room = max(min(uv - lo, hi - uv), 0.0);
  vec2 fade = clamp(room / margin, 0.0, 1.0);
  return clamp(uv + offset * fade, lo, hi);
}

#endif

// ---- water/projective.glsl
// shoal_projectiveUV — the texture coordinate at which a projective texture (a reflection or
// refraction target rendered from the same or a mirrored view) holds the point whose clip-space
// position is clipPos (Belyaev 2003, projective texturing; Novén 2017, section 5).
// in:  clipPos — clip-space position (w > 0 for points in front of the camera), interpolated
//      per fragment; divide here, not in the vertex shader, or the mapping is not projective
// out: uv in [0,1]² for points inside the view
// precision: float32
#ifndef SHOAL_WATER_PROJECTIVE
#define SHOAL_WATER_PROJECTIVE

vec2 shoal_projectiveUV(vec4 clipPos) { return clipPos.xy / clipPos.w * 0.5 + 0.5; }

#endif

// ---- water/ripple-clock.glsl
// shoal_rippleClock — a bounded, periodic clock for the ripples' noise.
// Eqs 7–8 move through the noise along z = time · speed, which grows without bound: float32 loses
// the noise's detail after hours, and an engine clock that wraps (Godot's TIME, at 3600 s) makes
// the ripples jump. Here the noise coordinate runs round a circle instead, of circumference
// period · speed in the (x, z) plane of noise space: it moves at the same speed, repeats exactly
// every `period` seconds (choose one that divides the engine's wrap), and stays within
// period · speed / π of the start. Add .x to the noise-space x, use .y as eq 7's t.
// in:  time — seconds (any; only time mod period matters); speed ≥ 0 — noise units per second;
//      period > 0 — seconds per cycle
// out: vec2(x drift, t) in noise units; (0, 0) at time 0, ≈ (0, speed · time) for small times
// precision: float32; the phase carries the rounding of time / period, a position error of
//            ~2·2^-23·speed·time: keep time within a period or two (WaterSystem wraps it on the CPU)
#ifndef SHOAL_WATER_RIPPLE_CLOCK
#define SHOAL_WATER_RIPPLE_CLOCK

vec2 shoal_rippleClock(float time, float speed, float period) {
  const float tau = 6.283185307179586;
  float radius = period * speed / tau;
  float angle = tau * fract(time / period);
  return radius * vec2(cos(angle) - 1.0, sin(angle));
}

#endif

// ---- water/ripple.glsl
// shoal_rippleOffset — animated distortion of the reflection/refraction lookups (Novén 2017, eqs 7–8):
//   nx = snoise(u, v, t),  ny = snoise(u, v + t, c),  with (u, v) = uv · scale and t = time · speed.
// shoal_rippleOffsetAt takes the noise-space (u, v) and t directly, for callers that run the
// clock themselves (water/ripple-clock.glsl keeps t bounded and periodic).
// in:  uv — surface coordinate (world xz or texture uv); time — seconds; scale > 0 — ripples per
//      unit; speed — noise-space units per second; strength — offset size in texture uv
// out: the uv offset, each component in [−strength, strength]
// precision: float32; t must stay small enough to keep sub-unit resolution in the noise's z
//      (|t| < ~1e4; long-running callers use shoal_rippleClock)
#ifndef SHOAL_WATER_RIPPLE
#define SHOAL_WATER_RIPPLE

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

// ---- water/sample-edge-safe.glsl
// shoal_sampleEdgeSafe — sample a projective texture at a distorted coordinate that stays inside it
// (see water/edge-safe.glsl for why).
// in:  tex — the texture; uv — undistorted coordinate; offset — the distortion (uv units);
//      texel — 1 / texture size; margin — the largest |offset| component (see water/edge-safe.glsl)
// out: the texel colour at the kept-inside coordinate
// precision: that of the sampler
#ifndef SHOAL_WATER_SAMPLE_EDGE_SAFE
#define SHOAL_WATER_SAMPLE_EDGE_SAFE

vec4 shoal_sampleEdgeSafe(sampler2D tex, vec2 uv, vec2 offset, vec2 texel, float margin) {
  return texture(tex, shoal_edgeSafeUV(uv, offset, texel, margin));
}

#endif

#endif // SHOAL_GODOT_WATER
