// shoal_viewFromDepth — the view-space point a depth texture holds at a texture coordinate: the
// inverse of the projection that drew it, applied to the point's normalised device coordinates.
// in:  uv — the coordinate in [0, 1]² (up the image, as OpenGL's); depth — the texel's window
//      depth; ndcFromDepth — (scale, bias) to NDC z: (2, −1) for OpenGL's [−1, 1], (1, 0) for
//      [0, 1]; inverseProjection — the inverse of the projection that drew the depth
// out: the view-space position (the camera looks down −z)
// precision: float32; relative to the depth's own resolution near the far plane
// glslify keeps a renamed copy of a module per requirer, so the guard is for plain #includes only.
#if !defined(SHOAL_WATER_VIEW_FROM_DEPTH) || defined(GLSLIFY)
#define SHOAL_WATER_VIEW_FROM_DEPTH

vec3 shoal_viewFromDepth(vec2 uv, float depth, vec2 ndcFromDepth, mat4 inverseProjection) {
  vec4 view = inverseProjection * vec4(uv * 2.0 - 1.0, depth * ndcFromDepth.x + ndcFromDepth.y, 1.0);
  return view.xyz / view.w;
}

#endif
#pragma glslify: export(shoal_viewFromDepth)
