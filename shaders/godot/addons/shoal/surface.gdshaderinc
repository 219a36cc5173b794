// Shoal for Godot 4 — surface (generated from shaders/surface/*.glsl by @shoal/shaders' build; do not edit).
// Copy the folder to res://addons/shoal/ and #include "res://addons/shoal/surface.gdshaderinc".
#ifndef SHOAL_GODOT_SURFACE
#define SHOAL_GODOT_SURFACE

// ---- surface/face-viewer.glsl
// shoal_faceViewer — keeps a shading normal on the viewer's side of the surface.
// A bump normal tilted by a strong gradient (eqs 10–13) can face away from the camera; reflecting
// the view about it then points under the surface, and such pixels flash dark ("sparkles").
// Normals with n·v below minCos are rotated towards v, in the plane of n and v, until n·v = minCos
// exactly; the others are returned unchanged, so the mapping is continuous.
// in:  n, v — unit normal and unit direction to the viewer; minCos in [0, 1)
// out: a unit normal with n·v ≥ minCos
// precision: float32; |n| = 1 within 1e-6
#ifndef SHOAL_SURFACE_FACE_VIEWER
#define SHOAL_SURFACE_FACE_VIEWER

vec3 shoal_faceViewer(vec3 n, vec3 v, float minCos) {
  float c = dot(n, v);
  if (c >= minCos) return n;
  vec3 tangent = n - c * v;
  float len = length(tangent);
  // n = −v exactly has no preferred direction: the viewer's direction itself is the best guess
  if (len < 1e-6) return v;
  return (tangent / len) * sqrt(1.0 - minCos * minCos) + minCos * v;
}

#endif

// ---- surface/perturb-normal.glsl
// shoal_perturbNormal — bump a normal by a gradient (Novén 2017, eqs 10–13; Gustavson 2016,
// "Recomputing normals for displacement and bump mapping, procedural style").
// Only the part of g orthogonal to the normal tilts it; the part along it would only stretch it.
// in:  n0 — the unperturbed normal (any length > 0; it is normalised, as N̂0 in eq 10);
//      g  — the gradient, already scaled by the caller. Eq 12 adds g⊥, so for a surface displaced
//           by +h along n0 pass g = −∇h (times the bump strength).
// out: the unit perturbed normal N̂
// precision: float32; |N̂| = 1 within 1e-6
#ifndef SHOAL_SURFACE_PERTURB_NORMAL
#define SHOAL_SURFACE_PERTURB_NORMAL

vec3 shoal_perturbNormal(vec3 n0, vec3 g) {
  vec3 n = normalize(n0);
  vec3 gParallel = dot(g, n) * n;     // eq 10
  vec3 gPerpendicular = g - gParallel; // eq 11
  return normalize(n + gPerpendicular); // eqs 12–13
}

#endif

#endif // SHOAL_GODOT_SURFACE
