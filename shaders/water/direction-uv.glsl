// shoal_directionUV — where a camera's image shows a direction: the image point of the point at
// infinity along it (a projective lookup of a direction, as an environment map is looked up).
// Seen from below, a ray leaving the water bends away from the normal (Snell's law; the whole sky
// above is squeezed into a cone of 48.6° about the zenith, Snell's window), so the image point
// straight behind the surface is not what the pixel sees: its bent ray's direction is, with what
// lies above taken as far away (exact for the sky; near objects are off by their parallax).
// in:  dir — a direction in world axes (any length; 0 finds nothing); viewRotation — world → view
//      axes; projection — the camera's (perspective: an orthographic camera's image holds no
//      direction, and nothing is found)
// out: (uv, inside): the image coordinate in [0,1]², and 1 where the direction lies in front of
//      the camera and inside its view, else 0 (the caller takes the sky along dir there)
// precision: float32
// glslify keeps a renamed copy of a module per requirer, so the guard is for plain #includes only.
#if !defined(SHOAL_WATER_DIRECTION_UV) || defined(GLSLIFY)
#define SHOAL_WATER_DIRECTION_UV

vec3 shoal_directionUV(vec3 dir, mat3 viewRotation, mat4 projection) {
  vec4 clip = projection * vec4(viewRotation * dir, 0.0);
  float inside = clip.w > 0.0 && max(abs(clip.x), abs(clip.y)) <= clip.w ? 1.0 : 0.0;
  return vec3(clip.xy / max(clip.w, 1e-30) * 0.5 + 0.5, inside);
}

#endif
#pragma glslify: export(shoal_directionUV)
