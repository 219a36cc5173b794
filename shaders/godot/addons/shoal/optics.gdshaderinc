// Shoal for Godot 4 — optics (generated from shaders/optics/*.glsl by @shoal/shaders' build; do not edit).
// Copy the folder to res://addons/shoal/ and #include "res://addons/shoal/optics.gdshaderinc".
#ifndef SHOAL_GODOT_OPTICS
#define SHOAL_GODOT_OPTICS

// ---- optics/fresnel-exact.glsl
// shoal_fresnelExact — unpolarised dielectric reflectance from the Fresnel equations
// (Novén 2017, eqs 2–4).
// in:  cosTheta — cosine of the angle between the surface normal and the direction towards the
//      viewer, on the incident side; values outside [0,1] are clamped to it (|N·V| is what callers
//      mean). n1 — refractive index of the incident medium, n2 — of the other, both > 0.
// out: reflectance R in [0,1]. Past the critical angle (only when n1 > n2) there is no transmitted
//      ray: total internal reflection, R = 1.
// precision: float32; within 2e-6 of the float64 equations, plus R's own sensitivity to a 4-ulp change
//            of n1/n2, which grows near the critical angle (tests/shaders/fresnel.test.ts)
#ifndef SHOAL_OPTICS_FRESNEL_EXACT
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

// ---- optics/fresnel-schlick.glsl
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
#ifndef SHOAL_OPTICS_FRESNEL_SCHLICK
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

#endif // SHOAL_GODOT_OPTICS
