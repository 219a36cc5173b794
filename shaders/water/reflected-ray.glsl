// shoal_waterReflectedRay — the direction to look along for the water's reflection, where the
// reflected ray is looked up by direction (an analytic sky): the mirror direction of toEye about
// the facing normal, or, where a tilted facet sends it across the mean plane, that ray after its
// second reflection there (mirrored in the plane), the ray water/shade.glsl weighs by that
// reflection's Fresnel share. Without it a crossing ray would look up the sky below the horizon.
// in:  facing — unit normal on the viewer's side; toEye — unit, towards the eye; planeNormal —
//      the mean plane's unit normal, towards the air; below — the eye is under the water
// out: a unit direction on the eye's side of the plane
// precision: float32
// glslify keeps a renamed copy of a module per requirer, so the guard is for plain #includes only.
#if !defined(SHOAL_WATER_REFLECTED_RAY) || defined(GLSLIFY)
#define SHOAL_WATER_REFLECTED_RAY

vec3 shoal_waterReflectedRay(vec3 facing, vec3 toEye, vec3 planeNormal, bool below) {
  vec3 r = 2.0 * dot(facing, toEye) * facing - toEye;
  float away = dot(r, planeNormal) * (below ? -1.0 : 1.0);
  return away < 0.0 ? r - 2.0 * dot(r, planeNormal) * planeNormal : r;
}

#endif
#pragma glslify: export(shoal_waterReflectedRay)
