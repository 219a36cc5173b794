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
// glslify keeps a renamed copy of a module per requirer, so the guard is for plain #includes only.
#if !defined(SHOAL_WATER_RIPPLE_CLOCK) || defined(GLSLIFY)
#define SHOAL_WATER_RIPPLE_CLOCK

vec2 shoal_rippleClock(float time, float speed, float period) {
  const float tau = 6.283185307179586;
  float radius = period * speed / tau;
  float angle = tau * fract(time / period);
  return radius * vec2(cos(angle) - 1.0, sin(angle));
}

#endif
#pragma glslify: export(shoal_rippleClock)
