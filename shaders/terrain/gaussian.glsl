// shoal_gaussian2 — the 2D Gaussian height of the terrain (Novén 2017, eq 9):
// f(p) = A · exp(−((x − x0)² / 2σx² + (y − y0)² / 2σy²)).
// in:  p — position in the ground plane; center — (x0, y0); sigma — (σx, σy), both > 0;
//      amplitude — A (negative for a valley)
// out: f(p)
// precision: float32; relative error ~1e-6 where exp() does not underflow
// glslify keeps a renamed copy of a module per requirer, so the guard is for plain #includes only.
#if !defined(SHOAL_TERRAIN_GAUSSIAN) || defined(GLSLIFY)
#define SHOAL_TERRAIN_GAUSSIAN

float shoal_gaussian2(vec2 p, vec2 center, vec2 sigma, float amplitude) {
  vec2 d = (p - center) / sigma;
  return amplitude * exp(-0.5 * dot(d, d));
}

#endif
#pragma glslify: export(shoal_gaussian2)
