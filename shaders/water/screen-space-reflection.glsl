// shoal_screenSpaceReflection — the water's mirror image found in the opaque image already drawn,
// instead of drawing the scene again from a mirrored camera (Novén 2017, section 5, does the
// latter). The flat plane's mirror ray from the water point is marched across the screen against
// the opaque pass's depth buffer, perspective-correctly (McGuire & Mara 2014: equal steps on the
// screen, depth interpolated as 1/w), then refined by bisection. It finds what the planar pass
// would draw where that is on screen and not hidden; elsewhere it reports a miss, and the caller
// looks up the sky.
// in:  start — the water point relative to the eye, in world axes; dir — the unit mirror direction
//      (the view ray reflected in the mean plane: the ripples offset the found coordinate, as they
//      offset the planar lookup); viewRotation — world → view axes; projection — the camera's;
//      depthMap — the opaque pass's depth over this view; ndcFromDepth — (scale, bias) taking a
//      depth sample to NDC z (OpenGL: (2, −1); a [0, 1] clip depth: (1, 0)); clearDepth — the
//      depth sample where nothing was drawn (1, or 0 for a reversed buffer); reach — the longest
//      ray in world units (the camera's far distance); thickness — how far behind a depth sample
//      an object is taken to extend, as a share of its distance from the eye
// out: (uv, share): the screen coordinate of the reflected point, and how much of its colour to
//      take — 1 for a hit, fading to 0 near the screen's edges where the image ends, 0 for a miss
// precision: float32; depth as stored (24-bit: ~1e-7 of the depth range)
// glslify keeps a renamed copy of a module per requirer, so the guard is for plain #includes only.
#if !defined(SHOAL_WATER_SCREEN_SPACE_REFLECTION) || defined(GLSLIFY)
#define SHOAL_WATER_SCREEN_SPACE_REFLECTION

// steps across the screen, then bisections between the last two
#ifndef SHOAL_SSR_STEPS
#define SHOAL_SSR_STEPS 24
#endif
#define SHOAL_SSR_REFINE 5

float shoal_ssrDepth(sampler2D depthMap, vec2 uv) {
#if __VERSION__ >= 300
  return texture(depthMap, uv).x;
#else
  return texture2D(depthMap, uv).x;
#endif
}

// The view-space z whose projection has NDC z `ndcZ` (perspective or orthographic alike): solves
// ndcZ = (p[2][2] z + p[3][2]) / (p[2][3] z + p[3][3]).
float shoal_ssrViewZ(float ndcZ, mat4 p) {
  return (p[3][2] - ndcZ * p[3][3]) / (ndcZ * p[2][3] - p[2][2]);
}

// The NDC z of view-space z.
float shoal_ssrNdcZ(float z, mat4 p) {
  return (p[2][2] * z + p[3][2]) / (p[2][3] * z + p[3][3]);
}

vec3 shoal_screenSpaceReflection(vec3 start, vec3 dir, mat3 viewRotation, mat4 projection, sampler2D depthMap,
                                 vec2 ndcFromDepth, float clearDepth, float reach, float thickness) {
  vec3 v0 = viewRotation * start;
  vec3 vd = viewRotation * dir;
  vec4 c0 = projection * vec4(v0, 1.0);
  vec4 cd = projection * vec4(vd, 0.0);
  // a ray turning towards the eye stops before it reaches the eye's plane (w = 0)
  float len = cd.w < 0.0 ? min(reach, 0.99 * c0.w / -cd.w) : reach;
  vec4 c1 = c0 + cd * len;
  vec2 p0 = c0.xy / c0.w;
  vec2 p1 = c1.xy / c1.w;
  // only the part of the segment on the screen (p0 is: the water point is visible)
  vec2 d = p1 - p0;
  float f = 1.0;
  if (d.x > 0.0) f = min(f, (1.0 - p0.x) / d.x);
  if (d.x < 0.0) f = min(f, (p0.x + 1.0) / -d.x);
  if (d.y > 0.0) f = min(f, (1.0 - p0.y) / d.y);
  if (d.y < 0.0) f = min(f, (p0.y + 1.0) / -d.y);
  // NDC depth is affine along the screen, so the ray's is a mix of its ends'; view z (for the
  // thickness test) interpolates as z/w over 1/w
  float n0 = c0.z / c0.w;
  float n1 = c1.z / c1.w;
  vec2 zw0 = vec2(v0.z, 1.0) / c0.w;
  vec2 zw1 = vec2(v0.z + vd.z * len, 1.0) / c1.w;
  // +1 where NDC depth grows with distance (OpenGL's), −1 where it falls (a reversed buffer)
  float order = sign(shoal_ssrNdcZ(-2.0, projection) - shoal_ssrNdcZ(-1.0, projection));
  float stride = f / float(SHOAL_SSR_STEPS);

  float before = 0.0;
  float after = -1.0;
  for (int k = 1; k <= SHOAL_SSR_STEPS; k++) {
    float g = stride * float(k);
    float depth = shoal_ssrDepth(depthMap, mix(p0, p1, g) * 0.5 + 0.5);
    // behind what was drawn there (compared in NDC depth, one mix per step) …
    if (abs(depth - clearDepth) > 1e-7 && order * (mix(n0, n1, g) - (depth * ndcFromDepth.x + ndcFromDepth.y)) > 0.0) {
      // … and by no more than that object's assumed thickness plus the depth the step spans
      // (else the ray passed behind it)
      vec2 zw = mix(zw0, zw1, g);
      vec2 zwLast = mix(zw0, zw1, g - stride);
      float rayZ = zw.x / zw.y;
      float sceneZ = shoal_ssrViewZ(depth * ndcFromDepth.x + ndcFromDepth.y, projection);
      if (sceneZ - rayZ < thickness * -sceneZ + abs(rayZ - zwLast.x / zwLast.y)) {
        after = g;
        break;
      }
    }
    before = g;
  }
  // (no early return on a miss: one exit, as TSL, which this chunk is translated to, needs)
  bool hit = after >= 0.0;
  // the crossing lies between `before` (in front of the depth, or behind an object the ray passed
  // behind) and `after` (on the surface): bisect with the same test, so a thin object the ray
  // passed behind just before is not what it finds
  if (hit) {
    for (int k = 0; k < SHOAL_SSR_REFINE; k++) {
      float g = 0.5 * (before + after);
      float depth = shoal_ssrDepth(depthMap, mix(p0, p1, g) * 0.5 + 0.5);
      vec2 zw = mix(zw0, zw1, g);
      vec2 zwBefore = mix(zw0, zw1, before);
      float rayZ = zw.x / zw.y;
      float sceneZ = shoal_ssrViewZ(depth * ndcFromDepth.x + ndcFromDepth.y, projection);
      float behind = sceneZ - rayZ;
      if (abs(depth - clearDepth) > 1e-7 && behind > 0.0 && behind < thickness * -sceneZ + abs(rayZ - zwBefore.x / zwBefore.y)) after = g;
      else before = g;
    }
  }
  vec2 uv = mix(p0, p1, after) * 0.5 + 0.5;
  // the image ends at the screen's edges: fade the hit out over the last 4% of it
  vec2 edge = min(uv, 1.0 - uv);
  return hit ? vec3(uv, smoothstep(0.0, 0.04, min(edge.x, edge.y))) : vec3(0.0);
}

#endif
#pragma glslify: export(shoal_screenSpaceReflection)
