// shoal_fresnelSchlick — Schlick's approximation of dielectric reflectance (Novén 2017, eqs 5–6),
// made correct from the denser side.
// Eq 5 as written uses the incident angle. That is only right when the incident side is the less
// dense one (n1 < n2): from underwater (n1 > n2) it never reaches total internal reflection and is
// off by up to ~0.9 near the critical angle (the table in tests/shaders/fresnel.test.ts). Fresnel
// reflectance is the same for a ray and its reverse, so for n1 > n2 this evaluates eq 5 at the
// transmitted angle (the one in the less dense medium) and returns 1 past the critical angle.
// in:  cosTheta — cosine between normal and viewer on the incident side (clamped to [0,1]);
//      n1, n2 — refractive indices of the incident and the other medium, both > 0
// out: reflectance in [0,1]; 1 past the critical angle when n1 > n2
// precision: as an approximation, within 0.059 of the exact form both ways (air→water at ~84°,
//            water→air at ~48°; the naive form errs by 0.975 there). Table: tests/shaders/fresnel.test.ts
// glslify keeps a renamed copy of a module per requirer, so the guard is for plain #includes only.
#if !defined(SHOAL_OPTICS_FRESNEL_SCHLICK) || defined(GLSLIFY)
#define SHOAL_OPTICS_FRESNEL_SCHLICK

float shoal_fresnelSchlick(float cosTheta, float n1, float n2) {
  float r0 = (n1 - n2) / (n1 + n2);
  r0 *= r0;                                  // eq 6
  float c = clamp(cosTheta, 0.0, 1.0);
  if (n1 > n2) {
    float eta = n1 / n2;
    float sin2T = eta * eta * (1.0 - c * c);
    if (sin2T > 1.0) return 1.0;
    c = sqrt(1.0 - sin2T);                   // cosine of the transmitted angle
  }
  float f = 1.0 - c;
  float f2 = f * f;
  return r0 + (1.0 - r0) * (f2 * f2 * f);    // eq 5
}

#endif
#pragma glslify: export(shoal_fresnelSchlick)
