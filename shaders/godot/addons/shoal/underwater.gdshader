// Shoal's underwater view for Godot 4: what an eye under the water meets directly, not through the
// surface — the lake bed, the scene's objects, the sky beside the water — seen through the water
// its line of sight crosses (water/path-below.glsl), by the Beer–Lambert law the water absorbs its
// own colour by from below (water/absorption.glsl, absorbed.glsl): three.js's underwater pass.
// ShoalWater draws it on a quad over the whole view while the camera is under the water and
// absorption is set, before the water (render_priority), from the same screen texture.
shader_type spatial;
render_mode unshaded, cull_disabled, depth_test_disabled, depth_draw_never, fog_disabled;

#include "res://addons/shoal/lighting.gdshaderinc"
#include "res://addons/shoal/water.gdshaderinc"
#include "res://addons/shoal/scene_depth.gdshaderinc"

// ShoalWater's absorption and water colour, and its plane: (unit normal, offset) in world space,
// the water where dot(normal, p) + offset < 0
uniform vec3 absorption = vec3(0.0);
uniform vec3 water_color : source_color = vec3(0.0);
uniform vec4 water_plane = vec4(0.0, 1.0, 0.0, 0.0);

uniform sampler2D screen_texture : hint_screen_texture, filter_nearest, repeat_disable;
uniform sampler2D depth_texture : hint_depth_texture, filter_nearest, repeat_disable;

void vertex() {
  // a quad of side 2: the whole of clip space, at a depth inside every renderer's range
  POSITION = vec4(VERTEX.xy, 0.5, 1.0);
}

void fragment() {
  // (Compatibility hands an unshaded shader sRGB-encoded colours and shows its output as it is:
  // see water.gdshader)
  bool encoded = OUTPUT_IS_SRGB;
  vec3 seen = texture(screen_texture, SCREEN_UV).rgb;
  if (encoded) seen = shoal_srgbToLinear(seen);
  vec3 end = shoal_godotSceneView(depth_texture, SCREEN_UV, INV_PROJECTION_MATRIX);
  bool endless = !shoal_godotHoldsScene(depth_texture, SCREEN_UV);
  // the plane in view space; the line of sight starts at the eye (an orthographic view's at its plane)
  vec3 camera_world = INV_VIEW_MATRIX[3].xyz;
  vec4 plane_view = vec4(mat3(VIEW_MATRIX) * water_plane.xyz, dot(water_plane.xyz, camera_world) + water_plane.w);
  vec3 start = PROJECTION_MATRIX[3][3] == 1.0 ? vec3(end.xy, 0.0) : vec3(0.0);
  float path = shoal_waterPathBelow(start, end, endless, plane_view);
  vec3 water = encoded ? shoal_srgbToLinear(water_color) : water_color;
  vec3 shaded = shoal_waterAbsorbed(seen, water, shoal_waterTransmittance(absorption, path, 0.0));
  ALBEDO = encoded ? shoal_linearToSrgb(shaded) : shaded;
}
