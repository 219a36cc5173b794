// shoal_fresnelExact — unpolarised dielectric reflectance from the Fresnel equations
// (Novén 2017, eqs 2–4).
// in:  cosTheta — cosine of the angle between the surface normal and the direction towards the
//      viewer, on the incident side; values outside [0,1] are clamped to it (|N·V| is what callers
//      mean). n1 — refractive index of the incident medium, n2 — of the other, both > 0.
// out: reflectance R in [0,1]. Past the critical angle (only when n1 > n2) there is no transmitted
//      ray: total internal reflection, R = 1.
// precision: float32; within 2e-6 of the float64 equations, plus R's own sensitivity to a 4-ulp change
//            of n1/n2, which grows near the critical angle (tests/shaders/fresnel.test.ts)
// glslify keeps a renamed copy of a module per requirer, so the guard is for plain #includes only.
#if !defined(SHOAL_OPTICS_FRESNEL_EXACT) || defined(GLSLIFY)
#define SHOAL_OPTICS_FRESNEL_EXACT

float shoal_fresnelExact(float cosTheta, float n1, float n2) {
  float cosI = clamp(cosTheta, 0.0, 1.0);
  float eta = n1 / n2;
  // (n1/n2 · sin θi)², the squared sine of the transmitted angle (Snell)
  float sin2T = eta * eta * (1.0 - cosI * cosI);
  if (sin2T > 1.0) return 1.0;
  float cosT = sqrt(1.0 - sin2T);
  // The floor only matters at n1 = n2 and grazing incidence, where both ratios are 0/0 (R = 0).
  float rs = (n1 * cosI - n2 * cosT) / max(n1 * cosI + n2 * cosT, 1e-30); // eq 2, unsquared
  float rp = (n1 * cosT - n2 * cosI) / max(n1 * cosT + n2 * cosI, 1e-30); // eq 3, unsquared
  return 0.5 * (rs * rs + rp * rp);                                       // eq 4
}

#endif
#pragma glslify: export(shoal_fresnelExact)
