// Shoal's mirror reach for Godot 4: how far what the mirror shows lies from the water's surface,
// written into the mirror image's alpha, so that from below water.gdshader can absorb what the
// mirror shows over its own path through the water (three.js reads its mirror's depth texture;
// Godot's SubViewport hands over no depth). Drawn last in the mirror's render, over its whole
// view, from the depth of what it drew: along each pixel's ray, from where it crosses the plane
// to the point the depth holds, stored as scale / (scale + reach) (mirror_reach.gdshaderinc; 0: nothing
// there). blend_mul keeps the colour (× 1) and multiplies the alpha, 1 in the opaque image, by
// it. Only the mirror's camera draws it (mirror_eye); ShoalWater shows it while the eye is under an
// absorbing water.
shader_type spatial;
render_mode unshaded, blend_mul, cull_disabled, depth_test_disabled, depth_draw_never, fog_disabled, shadows_disabled;

#include "res://addons/shoal/scene_depth.gdshaderinc"
#include "res://addons/shoal/mirror_reach.gdshaderinc"

// the water's plane: (unit normal, offset) in world space; the mirrored camera's eye
uniform vec4 water_plane = vec4(0.0, 1.0, 0.0, 0.0);
uniform vec3 mirror_eye = vec3(0.0);

uniform sampler2D depth_texture : hint_depth_texture, filter_nearest, repeat_disable;

void vertex() {
  // the whole of clip space for the mirror's camera; for any other, outside every depth range
  vec3 eye = INV_VIEW_MATRIX[3].xyz;
  bool mirror = distance(eye, mirror_eye) <= 1e-4 * max(1.0, length(mirror_eye));
  POSITION = mirror ? vec4(VERTEX.xy, 0.5, 1.0) : vec4(0.0, 0.0, 2.0, 1.0);
}

void fragment() {
  float stored = 0.0;
  if (shoal_godotHoldsScene(depth_texture, SCREEN_UV)) {
    vec3 met = shoal_godotSceneView(depth_texture, SCREEN_UV, INV_PROJECTION_MATRIX);
    // the ray from the eye (an orthographic view's from its plane) to that point, and the plane in view space
    bool orthographic = PROJECTION_MATRIX[3][3] == 1.0;
    vec3 start = orthographic ? vec3(met.xy, 0.0) : vec3(0.0);
    vec3 normal = mat3(VIEW_MATRIX) * water_plane.xyz;
    float side = dot(water_plane.xyz, INV_VIEW_MATRIX[3].xyz) + water_plane.w;
    vec3 along = met - start;
    float across = dot(normal, along);
    // the share of the way where the ray crosses the plane (the mirror's eye is on its far side)
    float crossing = abs(across) > 1e-12 ? clamp(-(side + dot(normal, start)) / across, 0.0, 1.0) : 0.0;
    stored = shoal_mirrorReachStored((1.0 - crossing) * length(along));
  }
  ALBEDO = vec3(1.0);
  ALPHA = stored;
}
