// shoal_reflect — the perfect reflection of the light direction about the normal (Novén 2017, eq 15).
// Unlike GLSL's reflect(I, N), which reflects an incoming direction, this takes L pointing from the
// surface towards the light and returns R pointing away from the surface: R = 2(L·N)N − L.
// in:  L, N — unit vectors
// out: R, a unit vector
// precision: float32 (a dot product and a multiply-add)
// glslify keeps a renamed copy of a module per requirer, so the guard is for plain #includes only.
#if !defined(SHOAL_LIGHTING_REFLECT) || defined(GLSLIFY)
#define SHOAL_LIGHTING_REFLECT

vec3 shoal_reflect(vec3 L, vec3 N) { return 2.0 * dot(L, N) * N - L; }

#endif
#pragma glslify: export(shoal_reflect)
