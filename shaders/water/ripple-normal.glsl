// shoal_rippleNormal — the water's normal from the analytic gradient of its ripple noise
// (Novén 2017, eqs 10–13), in the plane's own frame (x, z along the surface, y its normal),
// filtered to the pixel. The surface is y = h, h = height · fbm(q, t) with q the noise-space
// position; its normal is (−∇h, 1), so eq 12 adds g⊥ with g = −∇h. Octaves finer than the pixel
// would alias into sparkling glints: noise/fbm-filtered.glsl fades them with the footprint and
// returns the slope variance they carried, for the glint's lobe (water/shade.glsl).
// in:  q, t — the noise-space position and slice (water/ripple-clock.glsl gives the moving ones);
//      slope — height · (noise units per world unit): the bump's world-space scale of ∇fbm;
//      footprint ≥ 0 — a pixel's size in first-octave noise units (length(fwidth(q)))
// out: .xyz the unit normal, y ≥ 0; .w the unresolved slope variance per axis (world slopes)
// options: SHOAL_FBM_OCTAVES (noise/fbm.glsl), the most octaves evaluated
// precision: float32
// glslify keeps a renamed copy of a module per requirer, so the guard is for plain #includes only.
#if !defined(SHOAL_WATER_RIPPLE_NORMAL) || defined(GLSLIFY)
#define SHOAL_WATER_RIPPLE_NORMAL
#pragma glslify: shoal_fbmGradFiltered = require(../noise/fbm-filtered.glsl)
#pragma glslify: shoal_perturbNormal = require(../surface/perturb-normal.glsl)

vec4 shoal_rippleNormal(vec2 q, float t, float slope, float footprint) {
  float unresolved;
  vec4 ripple = shoal_fbmGradFiltered(vec3(q, t), 2.0, 0.5, footprint, unresolved);
  vec3 gradient = slope * vec3(ripple.y, 0.0, ripple.z);
  return vec4(shoal_perturbNormal(vec3(0.0, 1.0, 0.0), -gradient), slope * slope * unresolved);
}

#endif
#pragma glslify: export(shoal_rippleNormal)
