// What Godot's depth texture (hint_depth_texture) holds, for the pack's shaders that read it
// (water.gdshader, underwater.gdshader): the view-space point of the opaque scene at a screen
// position, and whether there is one. Handwritten for Godot (its renderers' depth conventions).

// The view-space point of the opaque scene at a screen position.
vec3 shoal_godotSceneView(sampler2D depth_texture, vec2 screen_uv, mat4 inv_projection) {
  float depth = texture(depth_texture, screen_uv).x;
#if CURRENT_RENDERER == RENDERER_COMPATIBILITY
  vec3 ndc = vec3(screen_uv * 2.0 - 1.0, depth * 2.0 - 1.0);
#else
  vec3 ndc = vec3(screen_uv * 2.0 - 1.0, depth);
#endif
  vec4 view = inv_projection * vec4(ndc, 1.0);
  return view.xyz / view.w;
}

// Whether the depth texture holds the scene at a screen position: on screen, and not the far
// plane (1 on Compatibility; 0 on Forward+ and Mobile, whose depth is reversed).
bool shoal_godotHoldsScene(sampler2D depth_texture, vec2 screen_uv) {
  if (any(lessThan(screen_uv, vec2(0.0))) || any(greaterThan(screen_uv, vec2(1.0)))) return false;
  float depth = texture(depth_texture, screen_uv).x;
#if CURRENT_RENDERER == RENDERER_COMPATIBILITY
  return depth < 1.0;
#else
  return depth > 0.0;
#endif
}
