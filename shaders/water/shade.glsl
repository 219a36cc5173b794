// shoal_waterShade — the water's colour from what it reflects and what lies behind it: the one
// composite every engine calls (three.js's WaterMaterial, the Godot pack's water.gdshader) and the
// float64 reference mirrors (@shoal/reference, waterShade). Novén 2017: Fresnel reflectance, exact
// (eqs 2–4) or Schlick (eqs 5–6, taken at the transmitted angle from below), mixes reflection
// and refraction; the refracted light is the scene behind, seen through water colour; a Phong
// glint (eqs 14–15, specular only) adds the sun's reflection above the water.
// Two additions for ripples finer than the pixel (both on the filtered normal: where the slopes
// are unresolved, neither sees their spread — the Fresnel and crossing terms of the average are
// still those of the mean normal):
// - a facet tilted far enough sends the reflected ray across the mean plane, into the water (or,
//   from below, out of it): it meets the surface again at grazing incidence, where the share F of
//   it is reflected on (`reflected`, the colour the mirror shows there, or the sky along
//   water/reflected-ray.glsl's onward ray) and the rest is waterColor (from below, where that
//   rest would leave into the air, an approximation: past the critical angle it is 0);
// - the slope variance the normal's filter took away (water/ripple-normal.glsl) widens the glint's
//   lobe and lowers its peak, keeping its energy: for a lobe (R·V)^α ≈ exp(−α φ²/2), slopes of
//   variance σ² per axis spread R by 4σ² in the plane of incidence and 4σ² (N·L)² across it, so
//   with a = 4σ²α the lobe is 1 + a and 1 + a (N·L)² times as wide (in variance) along the two,
//   and its peak 1 / √((1 + a)(1 + a (N·L)²)) as high (Toksvig 2005; Olano & Baker 2010). Each
//   direction keeps its own width: with φ⊥ the eye's angle out of the plane of incidence,
//   lobe = (R·V)^(α/(1+a)) · exp(−α sin²φ⊥ / 2 · (1/(1 + a (N·L)²) − 1/(1 + a))) · peak. A low sun's
//   glitter is a long streak towards the eye, which one exponent for both (their geometric mean)
//   rounds off. At σ = 0 it is Phong's specular term (eqs 14–15) exactly.
// in:  facing — the unit normal on the viewer's side (surface/face-viewer.glsl); toEye — unit,
//      towards the eye; planeNormal — the mean plane's unit normal, towards the air; below — the
//      eye is under the water; ior ≥ 1 — the water's index; exactFresnel — eqs 2–4 rather than
//      Schlick (pass a constant and the other form compiles away); reflected — the colour seen
//      along the reflected ray; behind — the colour of the scene seen through the surface;
//      transmittance in [0, 1] — the share of `behind` that reaches the eye (the rest is
//      waterColor); sunDirection — unit, towards the sun; sunColor; specular ≥ 0 (k_s);
//      shininess > 0 (α); slopeVariance ≥ 0 — unresolved slope variance per axis (0: none)
// out: linear RGB
// precision: float32; that of the Fresnel forms (optics/) and of pow, as Phong's (lighting/phong.glsl)
// glslify keeps a renamed copy of a module per requirer, so the guard is for plain #includes only.
#if !defined(SHOAL_WATER_SHADE) || defined(GLSLIFY)
#define SHOAL_WATER_SHADE
#pragma glslify: shoal_fresnelExact = require(../optics/fresnel-exact.glsl)
#pragma glslify: shoal_fresnelSchlick = require(../optics/fresnel-schlick.glsl)
#pragma glslify: shoal_reflect = require(../lighting/reflect.glsl)

vec3 shoal_waterShade(vec3 facing, vec3 toEye, vec3 planeNormal, bool below, float ior, bool exactFresnel,
                      vec3 reflected, vec3 behind, float transmittance, vec3 waterColor,
                      vec3 sunDirection, vec3 sunColor, float specular, float shininess, float slopeVariance) {
  float cosTheta = abs(dot(facing, toEye));
  float n1 = below ? ior : 1.0;
  float n2 = below ? 1.0 : ior;
  float reflectance = exactFresnel ? shoal_fresnelExact(cosTheta, n1, n2) : shoal_fresnelSchlick(cosTheta, n1, n2);
  // the reflected ray's height over the plane, on the eye's side: < 0, it crosses into the other medium
  float away = dot(2.0 * dot(facing, toEye) * facing - toEye, planeNormal) * (below ? -1.0 : 1.0);
  if (away < 0.0) {
    float again = exactFresnel ? shoal_fresnelExact(-away, n1, n2) : shoal_fresnelSchlick(-away, n1, n2);
    reflected = mix(waterColor, reflected, again);
  }
  vec3 refracted = mix(waterColor, behind, transmittance);
  // From below the sun's glint would be seen through the surface, refracted: not modelled.
  float a = 4.0 * slopeVariance * shininess;
  float nDotL = dot(facing, sunDirection);
  float along = 1.0 + a;
  float across = 1.0 + a * nDotL * nDotL;
  vec3 incidence = cross(sunDirection, facing); // the normal of the plane of incidence
  float outOfPlane = dot(toEye, incidence);
  float outOfPlane2 = outOfPlane * outOfPlane / max(dot(incidence, incidence), 1e-12); // sin² φ⊥
  float rDotV = max(dot(shoal_reflect(sunDirection, facing), toEye), 0.0);
  float lobe = pow(rDotV, shininess / along) * exp(-0.5 * shininess * outOfPlane2 * (1.0 / across - 1.0 / along)) * inversesqrt(along * across);
  vec3 glint = below || nDotL <= 0.0 ? vec3(0.0) : specular * lobe * sunColor;
  return mix(refracted, reflected, reflectance) + glint;
}

#endif
#pragma glslify: export(shoal_waterShade)
