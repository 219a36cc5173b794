// shoal_waterPathBelow — how far a line of sight runs under the water: the part of the segment
// start → end on the plane's water side, or with `endless` (it met nothing: the sky) of the ray
// from start through end, which stays in the water for ever unless it rises to the plane.
// in:  start, end — points in one space; plane — (n, w), unit n, dot(n, p) + w < 0 in the water
// out: the length under the water, ≥ 0; 1e30 for an endless ray that stays in it
// precision: float32 (relative 1e-6 of the segment's length)
// glslify keeps a renamed copy of a module per requirer, so the guard is for plain #includes only.
#if !defined(SHOAL_WATER_PATH_BELOW) || defined(GLSLIFY)
#define SHOAL_WATER_PATH_BELOW
float shoal_waterPathBelow(vec3 start, vec3 end, bool endless, vec4 plane) {
  float s0 = dot(plane.xyz, start) + plane.w;
  float s1 = dot(plane.xyz, end) + plane.w;
  float span = length(end - start);
  // where the line meets the plane, as a share of the segment (unused where it runs level)
  float t = s0 == s1 ? 0.0 : s0 / (s0 - s1);
  // a segment: all of it in the water, none, or the part on the water's side of t
  float part = s0 <= 0.0 ? (s1 <= 0.0 ? 1.0 : t) : (s1 <= 0.0 ? 1.0 - t : 0.0);
  // a ray: rising, in the water up to the plane; sinking or level, for ever where it is in the
  // water or enters it
  float ray = s1 > s0 ? (s0 < 0.0 ? span * t : 0.0) : (s0 < 0.0 || s1 < s0 ? 1e30 : 0.0);
  return endless ? ray : span * part;
}
#endif
#pragma glslify: export(shoal_waterPathBelow)
