// shoal_projectiveUV — the texture coordinate at which a projective texture (a reflection or
// refraction target rendered from the same or a mirrored view) holds the point whose clip-space
// position is clipPos (Belyaev 2003, projective texturing; Novén 2017, section 5).
// in:  clipPos — clip-space position (w > 0 for points in front of the camera), interpolated
//      per fragment; divide here, not in the vertex shader, or the mapping is not projective
// out: uv in [0,1]² for points inside the view
// precision: float32
// glslify keeps a renamed copy of a module per requirer, so the guard is for plain #includes only.
#if !defined(SHOAL_WATER_PROJECTIVE) || defined(GLSLIFY)
#define SHOAL_WATER_PROJECTIVE

vec2 shoal_projectiveUV(vec4 clipPos) { return clipPos.xy / clipPos.w * 0.5 + 0.5; }

#endif
#pragma glslify: export(shoal_projectiveUV)
