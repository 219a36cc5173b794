// Shoal water for Godot 4 (spatial): Novén 2017's procedural water. Refraction reads the opaque
// scene Godot already rendered (hint_screen_texture: no extra pass), absorbed by the depth of
// water behind the surface (hint_depth_texture); ripples (eqs 7–8) distort both lookups through
// an edge-safe helper; normals come from the noise gradient (eqs 10–13); Fresnel is exact
// (eqs 2–4) or Schlick (eqs 5–6, corrected from below); the sun glint is Phong (eqs 14–15).
// Reflection: a planar-reflection viewport's texture if you assign one, else an analytic sky.
// Put it on a PlaneMesh (two triangles are enough: the detail is in the shader).
shader_type spatial;
render_mode unshaded, cull_disabled, depth_draw_always;

#include "res://addons/shoal/noise.gdshaderinc"
#include "res://addons/shoal/surface.gdshaderinc"
#include "res://addons/shoal/optics.gdshaderinc"
#include "res://addons/shoal/lighting.gdshaderinc"
#include "res://addons/shoal/water.gdshaderinc"

group_uniforms ripples;
uniform float ripple_scale : hint_range(0.01, 4.0, 0.01) = 0.35;
uniform float ripple_speed : hint_range(0.0, 4.0, 0.01) = 0.4;
uniform float ripple_strength : hint_range(0.0, 0.1, 0.001) = 0.012;
uniform float normal_strength : hint_range(0.0, 2.0, 0.01) = 0.12;
// Godot's TIME wraps at 3600 s: the ripples' clock loops (water/ripple-clock), repeating exactly
// this many times an hour, so the wrap is invisible.
uniform int ripple_cycles_per_hour : hint_range(1, 60) = 1;

group_uniforms optics;
uniform bool fresnel_exact = false;
uniform float ior : hint_range(1.0, 2.5, 0.001) = 1.333;
uniform vec3 water_color : source_color = vec3(0.106, 0.29, 0.322);
// Beer–Lambert absorption per metre of water behind the surface, towards water_color.
uniform float absorption : hint_range(0.0, 4.0, 0.01) = 0.35;

group_uniforms sun;
uniform vec3 sun_direction = vec3(0.45, 0.55, -0.7);
uniform vec3 sun_color : source_color = vec3(1.0, 0.953, 0.867);
uniform float shininess : hint_range(1.0, 2000.0, 1.0) = 200.0;
uniform float specular_strength : hint_range(0.0, 4.0, 0.01) = 1.0;

group_uniforms reflection;
// The view of a camera mirrored in the water plane, rendered by a SubViewport.
uniform bool use_reflection_texture = false;
uniform sampler2D reflection_texture : source_color, filter_linear, repeat_disable;
// A look-at mirror camera sees the world left-right mirrored: sample at (1 − x, y).
uniform bool reflection_flip_x = true;
uniform vec3 sky_horizon : source_color = vec3(0.737, 0.827, 0.902);
uniform vec3 sky_zenith : source_color = vec3(0.247, 0.435, 0.69);
group_uniforms;

uniform sampler2D screen_texture : hint_screen_texture, filter_linear_mipmap, repeat_disable;
uniform sampler2D depth_texture : hint_depth_texture, filter_nearest, repeat_disable;

varying vec3 v_world;

void vertex() {
  v_world = (MODEL_MATRIX * vec4(VERTEX, 1.0)).xyz;
}

// View-space depth (positive distance) of the opaque scene at a screen position.
float shoal_godotSceneDistance(vec2 screen_uv, mat4 inv_projection) {
  float depth = texture(depth_texture, screen_uv).x;
#if CURRENT_RENDERER == RENDERER_COMPATIBILITY
  vec3 ndc = vec3(screen_uv * 2.0 - 1.0, depth * 2.0 - 1.0);
#else
  vec3 ndc = vec3(screen_uv * 2.0 - 1.0, depth);
#endif
  vec4 view = inv_projection * vec4(ndc, 1.0);
  return -view.z / view.w;
}

void fragment() {
  vec3 camera_world = INV_VIEW_MATRIX[3].xyz;
  vec3 to_eye = normalize(camera_world - v_world);
  bool below = camera_world.y < v_world.y;

  float period = 3600.0 / float(ripple_cycles_per_hour);
  vec2 clock = shoal_rippleClock(TIME, ripple_speed, period);
  vec2 q = v_world.xz * ripple_scale + vec2(clock.x, 0.0);

  // Normal of y = normal_strength · fbm (eq 12 adds g⊥: pass −∇h), faded where ripples are
  // finer than a pixel so they do not sparkle.
  vec4 ripple = shoal_fbmGrad(vec3(q, clock.y), 2.0, 0.5);
  float footprint = length(fwidth(v_world.xz)) * ripple_scale * exp2(float(SHOAL_FBM_OCTAVES - 1));
  float antialias = 1.0 / (1.0 + 16.0 * footprint * footprint);
  vec3 gradient = antialias * normal_strength * ripple_scale * vec3(ripple.y, 0.0, ripple.z);
  vec3 normal = shoal_perturbNormal(vec3(0.0, 1.0, 0.0), -gradient);
  // a strong bump can tilt the normal away from the viewer: keep it on the viewer's side
  vec3 facing = shoal_faceViewer(below ? -normal : normal, to_eye, 1e-3);

  float cos_theta = abs(dot(facing, to_eye));
  float n1 = below ? ior : 1.0;
  float n2 = below ? 1.0 : ior;
  float reflectance = fresnel_exact ? shoal_fresnelExact(cos_theta, n1, n2) : shoal_fresnelSchlick(cos_theta, n1, n2);

  vec2 offset = shoal_rippleOffsetAt(q, clock.y, ripple_strength);
  float margin = max(ripple_strength, 1e-4);
  vec2 texel = 1.0 / VIEWPORT_SIZE;

  vec3 reflected;
  if (use_reflection_texture) {
    vec2 uv = reflection_flip_x ? vec2(1.0 - SCREEN_UV.x, SCREEN_UV.y) : SCREEN_UV;
    reflected = texture(reflection_texture, shoal_edgeSafeUV(uv, offset, texel, margin)).rgb;
  } else {
    reflected = shoal_skyColor(reflect(-to_eye, facing), normalize(sun_direction), sky_horizon, sky_zenith, sun_color);
  }

  // Refraction: the opaque scene behind the surface, absorbed over the water's thickness there.
  vec2 refract_uv = shoal_edgeSafeUV(SCREEN_UV, offset, texel, margin);
  vec3 behind = texture(screen_texture, refract_uv).rgb;
  float thickness = max(shoal_godotSceneDistance(refract_uv, INV_PROJECTION_MATRIX) + VERTEX.z, 0.0);
  vec3 refracted = mix(water_color, behind, exp(-absorption * thickness));

  vec3 glint = below ? vec3(0.0) : shoal_phong(facing, normalize(sun_direction), to_eye, vec3(0.0), vec3(0.0), vec3(specular_strength), shininess, vec3(0.0), vec3(0.0), sun_color);
  ALBEDO = mix(refracted, reflected, reflectance) + glint;
}
