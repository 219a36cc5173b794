// Shoal for Godot 4 — terrain (generated from shaders/terrain/*.glsl by @shoal/shaders' build; do not edit).
// Copy the folder to res://addons/shoal/ and #include "res://addons/shoal/terrain.gdshaderinc".
#ifndef SHOAL_GODOT_TERRAIN
#define SHOAL_GODOT_TERRAIN
#include "res://addons/shoal/noise.gdshaderinc"

// ---- terrain/color.glsl
// shoal_terrainColor — grass, mud and sand by height and noise (Novén 2017, section 7).
// Mud below the shore line, grass above it, the boundary blended over ±blend and moved by the
// noise so it is not a contour line; where the noise is high, sand is mixed in.
// in:  height — terrain height; shoreHeight — where mud turns to grass; blend > 0 — half-width of
//      that transition; noise — a noise value in [-1,1]; grass, mud, sand — linear colours
// out: linear colour
// precision: float32, no cancellation
#ifndef SHOAL_TERRAIN_COLOR
#define SHOAL_TERRAIN_COLOR

float shoal_terrainGrassWeight(float height, float shoreHeight, float blend, float noise) {
  return smoothstep(shoreHeight - blend, shoreHeight + blend, height + blend * noise);
}

vec3 shoal_terrainColor(float height, float shoreHeight, float blend, float noise,
                        vec3 grass, vec3 mud, vec3 sand) {
  vec3 ground = mix(mud, grass, shoal_terrainGrassWeight(height, shoreHeight, blend, noise));
  // Sand only where the noise is in its upper ~third, so it forms patches rather than a tint.
  return mix(ground, sand, smoothstep(0.35, 0.9, noise));
}

#endif

// ---- terrain/gaussian.glsl
// shoal_gaussian2 — the 2D Gaussian height of the terrain (Novén 2017, eq 9):
// f(p) = A · exp(−((x − x0)² / 2σx² + (y − y0)² / 2σy²)).
// in:  p — position in the ground plane; center — (x0, y0); sigma — (σx, σy), both > 0;
//      amplitude — A (negative for a valley)
// out: f(p)
// precision: float32; relative error ~1e-6 where exp() does not underflow
#ifndef SHOAL_TERRAIN_GAUSSIAN
#define SHOAL_TERRAIN_GAUSSIAN

float shoal_gaussian2(vec2 p, vec2 center, vec2 sigma, float amplitude) {
  vec2 d = (p - center) / sigma;
  return amplitude * exp(-0.5 * dot(d, d));
}

#endif

// ---- terrain/height.glsl
// shoal_terrainHeight — the terrain of Novén 2017 (section 7): the Gaussian of eq 9 with simplex
// noise on its amplitude and on both spreads, plus its analytic gradient.
//   h(p) = base + A(p) · exp(−Q(p)),  Q = (x − x0)² / 2σx(p)² + (y − y0)² / 2σy(p)²
//   A(p) = A · (1 + s·nA(p)),  σx(p) = σx · exp(s·nX(p)),  σy(p) = σy · exp(s·nY(p))
// The spreads are scaled by exp(·) rather than (1 + ·) so they stay positive for any strength s.
// nA, nX, nY are three decorrelated slices of shoal_snoiseGrad at (p · noiseScale, seed).
//   ∇h = exp(−Q) · (∇A − A ∇Q),  ∇Q = (d/σ²) − s (ex ∇nX + ey ∇nY),  e = d²/σ²,  ∇n = noiseScale · ∇snoise
// in:  p — ground-plane position; center; sigma > 0; amplitude (negative for a valley);
//      base — height far from the centre; noiseStrength s ≥ 0; noiseScale > 0 (1/feature size);
//      (finite for any sigma > 0: a spread that rounds to nothing gives the base height, slope 0)
//      seed — any number of moderate size (|seed| < ~1e3 keeps float32 noise detail)
// out: .x the height; .yz = (∂h/∂x, ∂h/∂y)
// precision: float32; see tests/shaders/terrain.test.ts for the measured bounds
#ifndef SHOAL_TERRAIN_HEIGHT
#define SHOAL_TERRAIN_HEIGHT

vec3 shoal_terrainHeight(vec2 p, vec2 center, vec2 sigma, float amplitude, float base,
                         float noiseStrength, float noiseScale, float seed) {
  // Offsets that give the spreads' noise fields their own regions of the noise: a few units is
  // uncorrelated (features are ~0.5 wide), and small offsets keep float32 detail in the lookups.
  const vec2 shiftX = vec2(5.31, 2.93);
  const vec2 shiftY = vec2(-3.67, 6.21);
  vec2 q = p * noiseScale;
  vec4 nA = shoal_snoiseGrad(vec3(q, seed));
  vec4 nX = shoal_snoiseGrad(vec3(q + shiftX, seed));
  vec4 nY = shoal_snoiseGrad(vec3(q + shiftY, seed));
  float s = noiseStrength;
  float a = amplitude * (1.0 + s * nA.x);
  vec2 spread = sigma * exp(s * vec2(nX.x, nY.x));
  vec2 d = p - center;
  vec2 r = d / spread;  // (x − x0)/σ: no σ², which underflows for tiny spreads
  vec2 e = r * r;
  float g = shoal_gaussian2(p, center, spread, 1.0); // eq 9 with the noisy spreads; A(p) applied below
  vec2 u = r / spread;  // d/σ²
  vec2 gradQ = u - (s * noiseScale) * (e.x * nX.yz + e.y * nY.yz);
  vec2 gradA = (amplitude * s * noiseScale) * nA.yz;
  // Where the Gaussian has vanished (g = 0: far out, or a needle-thin spread) so has its slope;
  // testing first keeps 0 · ∞ from making a NaN.
  vec2 slope = g > 0.0 ? g * (gradA - a * gradQ) : vec2(0.0);
  return vec3(base + a * g, slope);
}

#endif

#endif // SHOAL_GODOT_TERRAIN
