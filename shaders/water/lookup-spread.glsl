// shoal_sampleSpread — the reflection's lookup blurred by the ripples a pixel cannot resolve, as
// far as shoal_lookupSpread says (footprint filtering, as LEAN mapping's roughness, Olano & Baker
// 2010, here applied to a projective lookup instead of a lobe). The normal's filter (water/ripple-normal.glsl)
// leaves slopes of variance σ² per axis unresolved; a slope δ turns the mirror ray by 2δ in the
// plane of incidence and by 2δ (N·V) across it. What the ray meets at a distance `reach` from the
// surface moves by reach · 2δ, which the mirrored eye, `eyeDistance` from the surface, sees turned
// by reach / (eyeDistance + reach) of that (all of it far away); near the view centre a direction
// turned by θ moves a projective lookup by θ · P/2 (P the projection's focal scale, P[0][0] and
// P[1][1]; an orthographic projection moves it by the distance moved · P/2). So the lookups of the
// pixel's facets spread, as a standard deviation in uv, by σ · (P[0][0] · (N·V), P[1][1]) times
// that share: first order in σ, with the plane of incidence upright on screen (a level camera).
// shoal_sampleSpread averages the texture over that Gaussian by a 3 × 3 Gauss–Hermite product
// rule (nodes 0, ±√3 σ, weights 2/3, 1/6: exact for polynomials of degree 5), edge-safe
// (water/edge-safe.glsl); one lookup where the spread is under a quarter texel.
// in:  slopeVariance ≥ 0 — unresolved slope variance per axis; cosView = |N·V| in [0, 1];
//      focal — (P[0][0], P[1][1]) of the camera the texture was drawn for; reach — from the
//      surface to what the lookup shows (< 0: nothing, the sky far away); eyeDistance — from the
//      eye to the surface (< 0: an orthographic camera)
//      tex, uv, offset, texel, margin — as shoal_sampleEdgeSafe; spread ≥ 0 — standard deviation (uv)
// out: the spread (uv units, per axis); the blurred texel colour
// precision: that of the sampler
// glslify keeps a renamed copy of a module per requirer, so the guard is for plain #includes only.
#if !defined(SHOAL_WATER_LOOKUP_SPREAD) || defined(GLSLIFY)
#define SHOAL_WATER_LOOKUP_SPREAD
#pragma glslify: shoal_sampleEdgeSafe = require(./sample-edge-safe.glsl)

vec2 shoal_lookupSpread(float slopeVariance, float cosView, vec2 focal, float reach, float eyeDistance) {
  // an orthographic mirror moves a lookup only by what the ray meets: the sky (none) stays put
  float share = eyeDistance < 0.0 ? max(reach, 0.0) : reach < 0.0 ? 1.0 : reach / (eyeDistance + reach);
  return sqrt(max(slopeVariance, 0.0)) * share * focal * vec2(cosView, 1.0);
}

vec4 shoal_sampleSpread(sampler2D tex, vec2 uv, vec2 offset, vec2 spread, vec2 texel, float margin) {
  if (spread.x < 0.25 * texel.x && spread.y < 0.25 * texel.y) return shoal_sampleEdgeSafe(tex, uv, offset, texel, margin);
  vec2 step = 1.7320508 * spread;
  // the taps reach √3 σ past the offset: their distortion fades over that much more at the borders
  float reach = margin + max(step.x, step.y);
  vec4 sum = vec4(0.0);
  for (int i = -1; i <= 1; i++) {
    for (int j = -1; j <= 1; j++) {
      float weight = (i == 0 ? 0.6666667 : 0.1666667) * (j == 0 ? 0.6666667 : 0.1666667);
      sum += weight * shoal_sampleEdgeSafe(tex, uv, offset + step * vec2(float(i), float(j)), texel, reach);
    }
  }
  return sum;
}

#endif
#pragma glslify: export(shoal_sampleSpread)
