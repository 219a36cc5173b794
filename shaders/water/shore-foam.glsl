// shoal_shoreFoam — how much foam covers the water along the shore: patches from the ripples' own
// noise (noise/snoise.glsl, at six times their scale and drifting with their clock), solid at the
// waterline and thinning out to none where the water is as deep as the shoreline's width. Where
// the pixel cannot resolve the patches (far away), their contrast fades with the footprint
// (as noise/fbm-filtered.glsl weighs an octave), leaving their average: a soft band, no sparkle.
// in:  q, t — the ripples' noise-space position and slice (water/ripple-clock.glsl); band in
//      [0, 1] — 1 at the waterline, 0 at the shoreline's width of water depth and deeper;
//      footprint ≥ 0 — a pixel's size in ripple noise cells; amount in [0, 1] — the foam's cover at
//      the waterline
// out: the share of the water foam covers, in [0, amount]; 0 wherever band is 0
// precision: float32
// glslify keeps a renamed copy of a module per requirer, so the guard is for plain #includes only.
#if !defined(SHOAL_WATER_SHORE_FOAM) || defined(GLSLIFY)
#define SHOAL_WATER_SHORE_FOAM
#pragma glslify: shoal_snoise = require(../noise/snoise.glsl)

// foam cells per ripple cell, and how fast the pattern drifts against the ripples' slice
#define SHOAL_FOAM_SCALE 6.0
#define SHOAL_FOAM_DRIFT 1.7

float shoal_shoreFoam(vec2 q, float t, float band, float footprint, float amount) {
  // the patches' contrast, by how well the pixel resolves them (the octaves' weight of
  // noise/fbm-filtered.glsl, for noise spanning that many pixel-sized cells)
  float cells = footprint * SHOAL_FOAM_SCALE;
  float n = shoal_snoise(vec3(q * SHOAL_FOAM_SCALE, t * SHOAL_FOAM_DRIFT + 11.0)) / (1.0 + 4.0 * cells * cells);
  // noise in [−1, 1] against a threshold the band lowers: above 0.8 of it (near the waterline) most
  // of the water clears it, at 0.2 little does, at 0 none (n − 1.2 < −0.2)
  return amount * smoothstep(-0.2, 0.2, n + 2.0 * band - 1.2);
}

#endif
#pragma glslify: export(shoal_shoreFoam)
