// shoal_rippleNormal — the water's normal from the analytic gradient of its ripple noise
// (Novén 2017, eqs 10–13), in the plane's own frame (x, z along the surface, y its normal).
// The surface is y = h, h = height · fbm(q, t) with q the noise-space position; its normal is
// (−∇h, 1), so eq 12 adds g⊥ with g = −∇h. Ripples finer than a pixel alias into sparkling
// glints: the bump fades as the pixel footprint, in the finest octave's periods
// (2^(octaves−1) times finer than the first), grows past ~1/4.
// in:  q, t — the noise-space position and slice (water/ripple-clock.glsl gives the moving ones);
//      slope — height · (noise units per world unit): the bump's world-space scale of ∇fbm;
//      footprint ≥ 0 — a pixel's size in first-octave noise units (length(fwidth(q)))
// out: the unit normal, y ≥ 0
// options: SHOAL_FBM_OCTAVES (noise/fbm.glsl)
// precision: float32
// glslify keeps a renamed copy of a module per requirer, so the guard is for plain #includes only.
#if !defined(SHOAL_WATER_RIPPLE_NORMAL) || defined(GLSLIFY)
#define SHOAL_WATER_RIPPLE_NORMAL
#pragma glslify: shoal_fbmGrad = require(../noise/fbm.glsl)
#pragma glslify: shoal_perturbNormal = require(../surface/perturb-normal.glsl)

vec3 shoal_rippleNormal(vec2 q, float t, float slope, float footprint) {
  vec4 ripple = shoal_fbmGrad(vec3(q, t), 2.0, 0.5);
  float finest = footprint * exp2(float(SHOAL_FBM_OCTAVES - 1));
  float antialias = 1.0 / (1.0 + 16.0 * finest * finest);
  vec3 gradient = antialias * slope * vec3(ripple.y, 0.0, ripple.z);
  return shoal_perturbNormal(vec3(0.0, 1.0, 0.0), -gradient);
}

#endif
#pragma glslify: export(shoal_rippleNormal)
