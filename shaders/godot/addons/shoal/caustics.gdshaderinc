// Shoal for Godot 4 — caustics (generated from shaders/caustics/*.glsl by @shoal/shaders' build; do not edit).
// Copy the folder to res://addons/shoal/ and #include "res://addons/shoal/caustics.gdshaderinc".
#ifndef SHOAL_GODOT_CAUSTICS
#define SHOAL_GODOT_CAUSTICS
#include "res://addons/shoal/water.gdshaderinc"

// ---- caustics/caustics.glsl
// shoal_caustics — the sun's light on a bed under the ripples, 1 under flat water: the surface area
// whose refracted light (Snell, eq 1, through the normals of eqs 10–13) lands on a patch of the bed
// over that patch's area. From bed point q at depth d, two fixed-point steps find the surface point
// x with x + d·D(x) = q (D: the ray's run along the plane per unit depth); the ratio is 1 / |det J|,
// J = I + d·∂D/∂x by differences. While the map is one-to-one its mean over the bed is 1. Deeper it
// folds and one x no longer gives the light, so the depth is held below the first focus, at
// SHOAL_CAUSTICS_FOCUS / (slope · s · (2^octaves − 1)), s the run's change per unit tilt of a flat
// normal (float64 put the first focus at 0.0275–0.030 over that, for four suns 0°–72° from the
// zenith), then shifted by the flat run over the rest of the depth. Ripples finer than the pixel
// are filtered out (water/ripple-normal.glsl): towards 1.
// in:  q — the bed point in the ripples' noise space (as the water's q); t — their slice; slope —
//      normalStrength · rippleScale; footprint ≥ 0 — the pixel in noise cells; depth — below the
//      surface, in noise cells; sun — unit, towards the sun, in the plane's frame (y up); ior ≥ 1
// out: the ratio, in (0, SHOAL_CAUSTICS_PEAK]; 1 where depth ≤ 0 or the sun is below the plane
// options: SHOAL_FBM_FILTERED_OCTAVES (noise/fbm-filtered.glsl), the ripples' octaves, as the water's
// precision: float32
#ifndef SHOAL_CAUSTICS_CAUSTICS
#define SHOAL_CAUSTICS_CAUSTICS

// the brightest a point is drawn, and the held depth's constant (0.73–0.80 of the first focus)
#ifndef SHOAL_CAUSTICS_PEAK
#define SHOAL_CAUSTICS_PEAK 12.0
#endif
#ifndef SHOAL_CAUSTICS_FOCUS
#define SHOAL_CAUSTICS_FOCUS 0.022
#endif

// The sun's refracted ray's run along the plane per unit of depth, leaving the surface at q.
vec2 shoal_causticRun(vec2 q, float t, float slope, float footprint, vec3 sun, float ior) {
  vec3 ray = refract(-sun, shoal_rippleNormal(q, t, slope, footprint).xyz, 1.0 / ior);
  return ray.xz / max(-ray.y, 1e-3);
}

float shoal_caustics(vec2 q, float t, float slope, float footprint, float depth, vec3 sun, float ior) {
  if (depth <= 0.0 || sun.y <= 0.0) return 1.0;
  vec3 straight = refract(-sun, vec3(0.0, 1.0, 0.0), 1.0 / ior);
  vec2 flatRun = straight.xz / -straight.y;
  // s: how far the run moves per unit of the normal's tilt, along x or along z
  const float tilt = 1e-2;
  vec3 tiltedX = refract(-sun, normalize(vec3(-tilt, 1.0, 0.0)), 1.0 / ior);
  vec3 tiltedZ = refract(-sun, normalize(vec3(0.0, 1.0, -tilt)), 1.0 / ior);
  float s = max(length(tiltedX.xz / -tiltedX.y - flatRun), length(tiltedZ.xz / -tiltedZ.y - flatRun)) / tilt;
  float held = min(depth, SHOAL_CAUSTICS_FOCUS / max(slope * s * (exp2(float(SHOAL_FBM_FILTERED_OCTAVES)) - 1.0), 1e-9));
  vec2 p = q - (depth - held) * flatRun;
  vec2 x = q - depth * flatRun;
  for (int i = 0; i < 2; i++) {
    x = p - held * shoal_causticRun(x, t, slope, footprint, sun, ior);
  }
  const float h = 0.01;
  vec2 run = shoal_causticRun(x, t, slope, footprint, sun, ior);
  vec2 alongX = (shoal_causticRun(x + vec2(h, 0.0), t, slope, footprint, sun, ior) - run) * (held / h);
  vec2 alongZ = (shoal_causticRun(x + vec2(0.0, h), t, slope, footprint, sun, ior) - run) * (held / h);
  float det = (1.0 + alongX.x) * (1.0 + alongZ.y) - alongX.y * alongZ.x;
  return 1.0 / max(abs(det), 1.0 / SHOAL_CAUSTICS_PEAK);
}

#endif

#endif // SHOAL_GODOT_CAUSTICS
