// Shoal water for Godot 4 (spatial): Novén 2017's procedural water. The shading itself is
// shoal_waterShade (shaders/water/shade.glsl), the composite three.js calls too; this shader
// gathers Godot's inputs for it. Refraction reads the opaque scene Godot already rendered
// (hint_screen_texture: no extra pass), seen through water_opacity and, when absorption > 0,
// absorbed over the light's path in water (hint_depth_texture: from the surface to what the
// refraction shows; from below, from the surface to the eye), as three.js's; ripples (eqs 7–8)
// distort both lookups through an edge-safe helper; normals come from the noise gradient
// (eqs 10–13), filtered to the pixel. Reflection: a planar-reflection viewport's texture if you assign one, else an
// analytic sky. Put it on a PlaneMesh (two triangles are enough: the detail is in the shader);
// rotate or scale the node as you like, the water follows its plane.
shader_type spatial;
render_mode unshaded, cull_disabled, depth_draw_always;

// Octaves of the ripple normals' noise, 1–6 (ShoalWater.octaves sets it): the filtered fbm's loop
// runs to this uniform, so a change needs no new shader (three.js compiles one per count).
uniform int ripple_octaves : hint_range(1, 6) = {{octaves}};
#define SHOAL_FBM_FILTERED_OCTAVES ripple_octaves
#include "res://addons/shoal/lighting.gdshaderinc"
#include "res://addons/shoal/surface.gdshaderinc"
#include "res://addons/shoal/water.gdshaderinc"
#include "res://addons/shoal/scene_depth.gdshaderinc"
#include "res://addons/shoal/mirror_reach.gdshaderinc"

group_uniforms ripples;
uniform float ripple_scale : hint_range(0.01, 4.0, 0.01) = {{rippleScale}};
uniform float ripple_speed : hint_range(0.0, 4.0, 0.01) = {{rippleSpeed}};
uniform float ripple_strength : hint_range(0.0, 0.1, 0.001) = {{rippleStrength}};
uniform float normal_strength : hint_range(0.0, 2.0, 0.01) = {{normalStrength}};
// Godot's TIME wraps at the project setting rendering/limits/time/time_rollover_secs (3600 s by
// default; set time_rollover to yours, or let ShoalWater run the clock): the ripples' clock loops
// (water/ripple-clock), repeating exactly ripple_cycles_per_hour times a rollover, so the wrap is
// invisible.
uniform float time_rollover : hint_range(1.0, 86400.0, 1.0) = 3600.0;
uniform int ripple_cycles_per_hour : hint_range(1, 60) = 1;
// Seconds, when a script runs the clock (ShoalWater does, modulo the ripples' period, so the
// project's TIME rollover setting does not matter); < 0: TIME.
uniform float clock_seconds = -1.0;

group_uniforms optics;
uniform bool fresnel_exact = {{fresnelExact}};
uniform float ior : hint_range(1.0, 2.5, 0.001) = {{ior}};
uniform vec3 water_color : source_color = {{waterColor}};
// The share of the water colour over the scene behind the surface (as three.js's waterOpacity).
uniform float water_opacity : hint_range(0.0, 1.0, 0.01) = {{waterOpacity}};
// Beer–Lambert extinction per metre of the light's path in water, per channel (red, green,
// blue), towards water_color; zero leaves water_opacity alone, as three.js's absorption does.
uniform vec3 absorption = vec3(0.0);
// the soft shoreline: the water depth (metres) over which the water fades into the bed it covers; 0: off
uniform float shoreline_width = 0.0;
// the foam's cover at the waterline, along the shoreline's band; 0: none
uniform float shore_foam = 0.0;

group_uniforms sun;
uniform vec3 sun_direction = {{sunDirection}};
uniform vec3 sun_color : source_color = {{sunColor}};
uniform float shininess : hint_range(1.0, 2000.0, 1.0) = {{shininess}};
uniform float specular_strength : hint_range(0.0, 4.0, 0.01) = {{specularStrength}};

group_uniforms reflection;
// The view of a camera mirrored in the water plane, rendered by a SubViewport.
uniform bool use_reflection_texture = false;
uniform sampler2D reflection_texture : source_color, filter_linear, repeat_disable;
// A look-at mirror camera sees the world left-right mirrored: sample at (1 − x, y).
uniform bool reflection_flip_x = true;
// Where the mirror camera's projection is known (ShoalWater sets it): the texture is sampled where
// that camera sees this point, whatever its orientation, instead of at the screen position.
uniform bool reflection_projected = false;
// The mirror's alpha holds how far what it shows lies from the surface (mirror_reach.gdshader;
// ShoalWater sets it while the eye is under an absorbing water): from below, that light crossed
// the water on its way to the surface too.
uniform bool mirror_reach_stored = false;
uniform mat4 reflection_view_projection;
uniform vec3 sky_horizon : source_color = {{skyHorizon}};
uniform vec3 sky_zenith : source_color = {{skyZenith}};
group_uniforms;

uniform sampler2D screen_texture : hint_screen_texture, filter_linear_mipmap, repeat_disable;
uniform sampler2D depth_texture : hint_depth_texture, filter_nearest, repeat_disable;

varying vec3 v_world;

// Godot's Compatibility renderer hands an unshaded shader sRGB-encoded colours — uniforms, the
// screen, the mirror's texture — and shows its output as it is (OUTPUT_IS_SRGB). The water
// decodes what it is given, shades in linear light as Forward+, Mobile and three.js do, and
// encodes the result, so it looks the same in every renderer.
vec3 shoal_godotLinear(vec3 c, bool encoded) {
  return encoded ? shoal_srgbToLinear(c) : c;
}

// The analytic sky along a direction, in linear light (the reflection without a mirror, the
// refraction outside Snell's window, the light on the foam).
vec3 shoal_godotSky(vec3 dir, bool encoded) {
  return shoal_skyColor(dir, normalize(sun_direction), shoal_godotLinear(sky_horizon, encoded),
                        shoal_godotLinear(sky_zenith, encoded), shoal_godotLinear(sun_color, encoded));
}

void vertex() {
  v_world = (MODEL_MATRIX * vec4(VERTEX, 1.0)).xyz;
}

// The opaque scene's change of depth below the plane (along `up`, view space) per pixel along
// `along` (a texel), by central differences; a side that holds nothing is left out.
float shoal_godotDepthChange(vec2 screen_uv, vec2 along, vec3 up, vec3 centre, mat4 inv_projection) {
  bool ahead = shoal_godotHoldsScene(depth_texture, screen_uv + along);
  bool behind = shoal_godotHoldsScene(depth_texture, screen_uv - along);
  vec3 a = ahead ? shoal_godotSceneView(depth_texture, screen_uv + along, inv_projection) : centre;
  vec3 b = behind ? shoal_godotSceneView(depth_texture, screen_uv - along, inv_projection) : centre;
  return abs(dot(a - b, up)) / max(float(ahead) + float(behind), 1.0);
}

void fragment() {
  // The plane's world frame (along x, normal, along z), from the node's transform; a mirroring
  // transform (negative determinant) flips z × x but not the side local +y maps to.
  vec3 along_x = normalize(MODEL_MATRIX[0].xyz);
  float mirrored = sign(determinant(mat3(MODEL_MATRIX)));
  vec3 plane_normal = mirrored * normalize(cross(MODEL_MATRIX[2].xyz, MODEL_MATRIX[0].xyz));
  mat3 plane_frame = mat3(along_x, plane_normal, cross(along_x, plane_normal));
  vec3 camera_world = INV_VIEW_MATRIX[3].xyz;
  bool encoded = OUTPUT_IS_SRGB;
  vec3 to_eye = normalize(camera_world - v_world);
  bool below = dot(camera_world - v_world, plane_normal) < 0.0;

  float period = time_rollover / float(ripple_cycles_per_hour);
  vec2 clock = shoal_rippleClock(clock_seconds >= 0.0 ? clock_seconds : TIME, ripple_speed, period);
  vec2 ground = vec2(dot(v_world, plane_frame[0]), dot(v_world, plane_frame[2]));
  vec2 q = ground * ripple_scale + vec2(clock.x, 0.0);
  // filtered to the pixel: .w is the slope variance of the octaves it cannot resolve
  float footprint = length(fwidth(ground)) * ripple_scale;
  vec4 ripple = shoal_rippleNormal(q, clock.y, normal_strength * ripple_scale, footprint);
  vec3 normal = plane_frame * ripple.xyz;
  // a strong bump can tilt the normal away from the viewer: keep it on the viewer's side
  vec3 facing = shoal_faceViewer(below ? -normal : normal, to_eye, 1e-3);

  // the distortion is the ripples' own: it fades with them where the pixel cannot resolve them
  vec2 offset = shoal_rippleOffsetAt(q, clock.y, ripple_strength * shoal_octaveWeight(footprint));
  float margin = max(ripple_strength, 1e-4);
  vec2 texel = 1.0 / VIEWPORT_SIZE;

  vec3 reflected;
  if (use_reflection_texture) {
    vec2 uv = reflection_flip_x ? vec2(1.0 - SCREEN_UV.x, SCREEN_UV.y) : SCREEN_UV;
    if (reflection_projected) {
      // texture rows run top-down: NDC y up is uv y down
      vec4 clip = reflection_view_projection * vec4(v_world, 1.0);
      uv = vec2(0.5, 0.5) + vec2(0.5, -0.5) * clip.xy / clip.w;
    }
    vec4 mirrored = texture(reflection_texture, shoal_edgeSafeUV(uv, offset, texel, margin));
    reflected = shoal_godotLinear(mirrored.rgb, encoded);
    // From below the mirror shows the water's side of the plane: absorbed over its own distance to
    // the surface; where it shows nothing, deep water for ever (as three.js's, and the reference)
    if (below && mirror_reach_stored) {
      float reach = shoal_mirrorReachRead(mirrored.a);
      vec3 deep = shoal_godotLinear(water_color, encoded);
      reflected = reach < 0.0 ? deep : shoal_waterAbsorbed(reflected, deep, shoal_waterTransmittance(absorption, reach, 0.0));
    }
  } else {
    // no mirror (the material alone, as in the editor): from below an absorbing water reflects
    // deep water, as three.js's does where it samples no reflection
    if (below && any(greaterThan(absorption, vec3(0.0)))) reflected = shoal_godotLinear(water_color, encoded);
    else reflected = shoal_godotSky(shoal_waterReflectedRay(facing, to_eye, plane_normal, below), encoded);
  }

  // Refraction: the opaque scene behind the surface. From above, through the water on the light's
  // path: from the point the depth holds there to this point of the surface (VERTEX, view space);
  // what lies nearer than the surface (a ripple's lookup landing on an object in front) has none.
  vec2 refract_uv = shoal_edgeSafeUV(SCREEN_UV, offset, texel, margin);
  // From below, Snell's window: the ray leaving the water bends away from the normal, so it is
  // looked up along its direction (water/direction-uv.glsl; SCREEN_UV runs up the screen, as its
  // uv does), the sky taken along it where the view does not hold it (as three.js's; past the
  // critical angle nothing leaves, and the reflectance is 1)
  vec3 leaving = refract(-to_eye, facing, ior);
  bool windowed = below && PROJECTION_MATRIX[3][3] != 1.0;
  vec3 along = shoal_directionUV(leaving, mat3(VIEW_MATRIX), PROJECTION_MATRIX);
  if (windowed) refract_uv = along.xy;
  vec3 behind = shoal_godotLinear(texture(screen_texture, refract_uv).rgb, encoded);
  if (windowed && along.z < 0.5 && dot(leaving, leaving) > 0.0)
    behind = shoal_godotSky(leaving, encoded);
  vec3 water = shoal_godotLinear(water_color, encoded);
  float path = 0.0;
  if (!below) {
    vec3 behind_view = shoal_godotSceneView(depth_texture, refract_uv, INV_PROJECTION_MATRIX);
    path = length(behind_view) < length(VERTEX) ? 0.0 : distance(VERTEX, behind_view);
  }
  behind = shoal_waterAbsorbed(behind, water, shoal_waterTransmittance(absorption, path, water_opacity));

  vec3 shaded = shoal_waterShade(facing, to_eye, plane_normal, below, ior, fresnel_exact, reflected, behind, 1.0,
                                 water, normalize(sun_direction), shoal_godotLinear(sun_color, encoded),
                                 specular_strength, shininess, ripple.w);
  // from below, all the surface shows reaches the eye through the water between them
  // (an orthographic camera's eye is its plane: the distance is along its axis, as three.js's)
  if (below) shaded = shoal_waterAbsorbed(shaded, water, shoal_waterTransmittance(absorption, PROJECTION_MATRIX[3][3] == 1.0 ? -VERTEX.z : length(VERTEX), 0.0));
  // The soft shoreline (as three.js's): where the bed seen straight through the surface lies less
  // than shoreline_width below it, the water fades into that bed seen without it; far away over at
  // least eight pixels' change of depth (capped at the pixel's size on the surface, a 45° bank)
  if (!below && shoreline_width > 0.0) {
    vec3 up = mat3(VIEW_MATRIX) * plane_normal;
    // that change by central differences of the depth texture (the surface's own term, dot(VERTEX,
    // up), is the same all over the plane): it varies from pixel to pixel, where fwidth's, one value
    // per 2×2 quad and here up to a fifth off its neighbour's, stepped the widened band between
    // quads (38% of the hard line's step from 40 units)
    vec3 seen = shoal_godotSceneView(depth_texture, SCREEN_UV, INV_PROJECTION_MATRIX);
    float change = shoal_godotDepthChange(SCREEN_UV, vec2(texel.x, 0.0), up, seen, INV_PROJECTION_MATRIX)
                   + shoal_godotDepthChange(SCREEN_UV, vec2(0.0, texel.y), up, seen, INV_PROJECTION_MATRIX);
    float per_pixel = min(change, length(fwidth(ground)));
    float depth = dot(VERTEX - seen, up);
    vec3 bare = shoal_godotLinear(texture(screen_texture, SCREEN_UV).rgb, encoded);
    float fade = smoothstep(0.0, max(shoreline_width, 8.0 * per_pixel), depth);
    shaded = mix(bare, shaded, fade);
    // foam in patches across the band (water/shore-foam.glsl), a white surface lit by the sun and the sky
    if (shore_foam > 0.0) {
      vec3 foam_lit = 0.85 * (shoal_godotLinear(sun_color, encoded) * max(dot(plane_normal, normalize(sun_direction)), 0.0)
                              + 0.5 * shoal_godotSky(plane_normal, encoded));
      shaded = mix(shaded, foam_lit, shoal_shoreFoam(q, clock.y, 1.0 - fade, footprint, shore_foam));
    }
  }
  ALBEDO = encoded ? shoal_linearToSrgb(shaded) : shaded;
}
