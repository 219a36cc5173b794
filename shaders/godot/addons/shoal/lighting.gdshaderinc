// Shoal for Godot 4 — lighting (generated from shaders/lighting/*.glsl by @shoal/shaders' build; do not edit).
// Copy the folder to res://addons/shoal/ and #include "res://addons/shoal/lighting.gdshaderinc".
#ifndef SHOAL_GODOT_LIGHTING
#define SHOAL_GODOT_LIGHTING

// ---- lighting/linear-to-srgb.glsl
// shoal_linearToSrgb — encodes linear light as sRGB (IEC 61966-2-1, the exact piecewise curve):
// the inverse of lighting/srgb-to-linear.glsl, for output a renderer shows as it is.
// in:  c — linear channels, ≥ 0 (negative values are taken as 0)
// out: encoded channels
// precision: float32; pow() is good to a few ulp, far below an 8-bit step
#ifndef SHOAL_LIGHTING_LINEAR_TO_SRGB
#define SHOAL_LIGHTING_LINEAR_TO_SRGB

vec3 shoal_linearToSrgb(vec3 c) {
  c = max(c, vec3(0.0));
  return mix(1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, 12.92 * c, vec3(lessThanEqual(c, vec3(0.0031308))));
}

#endif

// ---- lighting/reflect.glsl
// shoal_reflect — the perfect reflection of the light direction about the normal (Novén 2017, eq 15).
// Unlike GLSL's reflect(I, N), which reflects an incoming direction, this takes L pointing from the
// surface towards the light and returns R pointing away from the surface: R = 2(L·N)N − L.
// in:  L, N — unit vectors
// out: R, a unit vector
// precision: float32 (a dot product and a multiply-add)
#ifndef SHOAL_LIGHTING_REFLECT
#define SHOAL_LIGHTING_REFLECT

vec3 shoal_reflect(vec3 L, vec3 N) { return 2.0 * dot(L, N) * N - L; }

#endif

// ---- lighting/phong.glsl
// shoal_phong — the Phong reflection model for one directional light (Novén 2017, eqs 14–15).
// I = ka·ia + kd (L·N) id + ks (R·V)^α is, with the dot products clamped at 0 and no diffuse or
// specular term when the light is behind the surface (L·N ≤ 0), as eq 14 intends for a lit side.
// in:  N — unit normal; L — unit direction to the light; V — unit direction to the viewer;
//      ka, kd, ks — material ambient/diffuse/specular colours; alpha — shininess, > 0;
//      iAmbient, iDiffuse, iSpecular — the light's intensities
// out: outgoing colour (linear), ≥ 0
// precision: float32; pow() loses relative accuracy as (R·V) → 0, where the term is ~0 anyway
#ifndef SHOAL_LIGHTING_PHONG
#define SHOAL_LIGHTING_PHONG

vec3 shoal_phong(vec3 N, vec3 L, vec3 V, vec3 ka, vec3 kd, vec3 ks, float alpha,
                 vec3 iAmbient, vec3 iDiffuse, vec3 iSpecular) {
  float nDotL = dot(N, L);
  float lit = nDotL > 0.0 ? 1.0 : 0.0;
  float rDotV = max(dot(shoal_reflect(L, N), V), 0.0);
  return ka * iAmbient
       + lit * (kd * nDotL * iDiffuse + ks * pow(rDotV, alpha) * iSpecular);
}

#endif

// ---- lighting/sky.glsl
// shoal_skyColor — an analytic sky: a horizon-to-zenith gradient with a sun disc and glow, and a
// darker ground tone below the horizon. Cheap enough to shade the reflected ray directly, which
// lets the water skip its reflection pass when nothing but sky stands above it.
// in:  dir — unit view direction; sunDir — unit direction to the sun; horizon, zenith — linear
//      colours; sunColor — linear radiance of the sun's disc
// out: linear colour
// precision: float32; the disc uses pow(·, 2000), so its edge is ~1e-3 rad wide
#ifndef SHOAL_LIGHTING_SKY
#define SHOAL_LIGHTING_SKY

vec3 shoal_skyColor(vec3 dir, vec3 sunDir, vec3 horizon, vec3 zenith, vec3 sunColor) {
  float up = clamp(dir.y, -1.0, 1.0);
  // sqrt widens the bright band near the horizon, as aerial perspective does
  vec3 sky = mix(horizon, zenith, sqrt(max(up, 0.0)));
  vec3 ground = horizon * 0.35;
  vec3 base = up >= 0.0 ? sky : mix(horizon, ground, sqrt(-up));
  float toSun = max(dot(dir, sunDir), 0.0);
  return base + sunColor * (pow(toSun, 2000.0) + 0.04 * pow(toSun, 32.0));
}

#endif

// ---- lighting/srgb-to-linear.glsl
// shoal_srgbToLinear — decodes sRGB-encoded colour to linear light (IEC 61966-2-1, the exact
// piecewise curve). For renderers that hand a shader encoded colours and show its output as it
// is — Godot's Compatibility renderer, whose own lighting runs on encoded values: decode the
// inputs, shade in linear light as the other engines do, and encode the result
// (lighting/linear-to-srgb.glsl).
// in:  c — encoded channels, ≥ 0 (negative values are taken as 0)
// out: linear channels
// precision: float32; pow() is good to a few ulp, far below an 8-bit step
#ifndef SHOAL_LIGHTING_SRGB_TO_LINEAR
#define SHOAL_LIGHTING_SRGB_TO_LINEAR

vec3 shoal_srgbToLinear(vec3 c) {
  c = max(c, vec3(0.0));
  return mix(pow((c + 0.055) / 1.055, vec3(2.4)), c / 12.92, vec3(lessThanEqual(c, vec3(0.04045))));
}

#endif

#endif // SHOAL_GODOT_LIGHTING
