// shoal_phong — the Phong reflection model for one directional light (Novén 2017, eqs 14–15).
// I = ka·ia + kd (L·N) id + ks (R·V)^α is, with the dot products clamped at 0 and no diffuse or
// specular term when the light is behind the surface (L·N ≤ 0), as eq 14 intends for a lit side.
// in:  N — unit normal; L — unit direction to the light; V — unit direction to the viewer;
//      ka, kd, ks — material ambient/diffuse/specular colours; alpha — shininess, > 0;
//      iAmbient, iDiffuse, iSpecular — the light's intensities
// out: outgoing colour (linear), ≥ 0
// precision: float32; pow() loses relative accuracy as (R·V) → 0, where the term is ~0 anyway
// glslify keeps a renamed copy of a module per requirer, so the guard is for plain #includes only.
#if !defined(SHOAL_LIGHTING_PHONG) || defined(GLSLIFY)
#define SHOAL_LIGHTING_PHONG
#pragma glslify: shoal_reflect = require(./reflect.glsl)

vec3 shoal_phong(vec3 N, vec3 L, vec3 V, vec3 ka, vec3 kd, vec3 ks, float alpha,
                 vec3 iAmbient, vec3 iDiffuse, vec3 iSpecular) {
  float nDotL = dot(N, L);
  float lit = nDotL > 0.0 ? 1.0 : 0.0;
  float rDotV = max(dot(shoal_reflect(L, N), V), 0.0);
  return ka * iAmbient
       + lit * (kd * nDotL * iDiffuse + ks * pow(rDotV, alpha) * iSpecular);
}

#endif
#pragma glslify: export(shoal_phong)
