// shoal_faceViewer — keeps a shading normal on the viewer's side of the surface.
// A bump normal tilted by a strong gradient (eqs 10–13) can face away from the camera; reflecting
// the view about it then points under the surface, and such pixels flash dark ("sparkles").
// Normals with n·v below minCos are rotated towards v, in the plane of n and v, until n·v = minCos
// exactly; the others are returned unchanged, so the mapping is continuous.
// in:  n, v — unit normal and unit direction to the viewer; minCos in [0, 1)
// out: a unit normal with n·v ≥ minCos
// precision: float32; |n| = 1 within 1e-6
// glslify keeps a renamed copy of a module per requirer, so the guard is for plain #includes only.
#if !defined(SHOAL_SURFACE_FACE_VIEWER) || defined(GLSLIFY)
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
#pragma glslify: export(shoal_faceViewer)
