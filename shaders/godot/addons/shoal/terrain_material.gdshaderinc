// Shoal terrain for Godot 4 (spatial): the body terrain.gdshader and terrain_caustics.gdshader
// share (Novén 2017, section 7). A subdivided PlaneMesh displaced by the Gaussian of eq 9 with noise
// on its amplitude and spreads, its exact normal from the analytic gradient, coloured
// grass/mud/sand by height and noise, with a fine bump (eqs 10–13). Lit by Godot's own lights (and
// shadows) with the paper's Phong (eqs 14–15), as three.js's terrain is, so a lake looks alike in
// both engines. One number — seed or noise_strength — changes the look. With
// SHOAL_TERRAIN_CAUSTICS defined first, the directional lights under a ShoalWater are focused by
// its ripples (caustics/caustics.glsl): ShoalTerrain sets the caustics_ uniforms from its
// caustics_water each frame.
#ifdef SHOAL_TERRAIN_CAUSTICS
// the caustics' ripples have the water's octave count (ShoalTerrain follows ShoalWater.octaves);
// the terrain's own colour noise keeps SHOAL_FBM_OCTAVES
uniform int caustics_octaves : hint_range(1, 6) = 3;
#define SHOAL_FBM_FILTERED_OCTAVES caustics_octaves
#endif
#include "res://addons/shoal/noise.gdshaderinc"
#include "res://addons/shoal/lighting.gdshaderinc"
#include "res://addons/shoal/surface.gdshaderinc"
#include "res://addons/shoal/terrain.gdshaderinc"
#ifdef SHOAL_TERRAIN_CAUSTICS
#include "res://addons/shoal/caustics.gdshaderinc"
#endif

group_uniforms shape;
uniform float seed : hint_range(-1000.0, 1000.0, 1.0) = 1.0;
uniform float noise_strength : hint_range(0.0, 4.0, 0.01) = 0.45;
uniform float amplitude : hint_range(-50.0, 50.0, 0.1) = -7.0;
uniform vec2 sigma = vec2(26.0, 20.0);
uniform vec2 center = vec2(0.0, 0.0);
uniform float base_height : hint_range(-50.0, 50.0, 0.1) = 2.5;
uniform float noise_scale : hint_range(0.001, 1.0, 0.001) = 0.035;

group_uniforms colour;
uniform vec3 grass_color : source_color = vec3(0.302, 0.478, 0.165);
uniform vec3 mud_color : source_color = vec3(0.353, 0.271, 0.188);
uniform vec3 sand_color : source_color = vec3(0.761, 0.69, 0.502);
uniform float shore_height : hint_range(-10.0, 10.0, 0.01) = 0.6;
uniform float shore_blend : hint_range(0.01, 5.0, 0.01) = 0.6;
uniform float color_noise_scale : hint_range(0.001, 2.0, 0.001) = 0.15;
uniform float detail_strength : hint_range(0.0, 2.0, 0.01) = 0.15;
group_uniforms;

varying vec3 v_ground; // model-space x, height, z
varying vec3 v_world;

// Godot has no oblique near plane: ShoalWater sets this each frame on the materials of the nodes
// in the group "shoal_mirror_clipped" (ShoalTerrain joins it), the water plane (xyz its unit
// normal towards the active camera, w = −n·point). A camera on the other side of it — the mirror —
// then discards what lies on its own side, below the water. (0, 0, 0, 0): nothing is discarded.
uniform vec4 mirror_clip_plane = vec4(0.0);

#ifdef SHOAL_TERRAIN_CAUSTICS
// The water whose ripples focus the light, followed each frame (ShoalTerrain.caustics_water):
// 0 strength is even light, 1 the focused light.
group_uniforms caustics;
uniform float caustics_strength : hint_range(0.0, 1.0) = 0.0;
uniform mat4 caustics_world_to_water = mat4(1.0); // world → the water node's local space
uniform vec2 caustics_half_size = vec2(0.0);      // half its PlaneMesh size (local x, z)
uniform mat3 caustics_plane_frame = mat3(1.0);    // world (along x, normal, along z), as water.gdshader's
uniform vec3 caustics_plane_point = vec3(0.0);
uniform float caustics_clock = 0.0;               // its clock, seconds
uniform float caustics_ripple_period = 3600.0;
uniform float caustics_ripple_scale = 1.0;
uniform float caustics_ripple_speed = 0.0;
uniform float caustics_normal_strength = 0.0;
uniform float caustics_ior = 1.333;
group_uniforms;
// the bed point in the ripples' noise space (xy), its depth in noise cells (z; 0: not under the
// water's square) and the pixel's footprint there (w), and the ripples' slice: light() has no fwidth
varying vec4 v_caustics;
varying float v_caustics_slice;
#endif

void vertex() {
  vec3 h = shoal_terrainHeight(VERTEX.xz, center, max(sigma, vec2(1e-3)), amplitude, base_height, noise_strength, noise_scale, seed);
  VERTEX.y += h.x;
  // the surface y = h(x, z) has the normal (−∂h/∂x, 1, −∂h/∂z)
  NORMAL = normalize(vec3(-h.y, 1.0, -h.z));
  v_ground = VERTEX;
  v_world = (MODEL_MATRIX * vec4(VERTEX, 1.0)).xyz;
}

void fragment() {
  vec3 camera_world = INV_VIEW_MATRIX[3].xyz;
  if (dot(mirror_clip_plane.xyz, camera_world) + mirror_clip_plane.w < 0.0 && dot(mirror_clip_plane.xyz, v_world) + mirror_clip_plane.w < 0.0) {
    discard;
  }
  vec4 detail = shoal_fbmGrad(vec3(v_ground.xz * color_noise_scale, seed), 2.0, 0.5);
  // fbm spans ±1.75 with 3 octaves; scaled so sand forms occasional patches
  ALBEDO = shoal_terrainColor(v_ground.y, shore_height, shore_blend, 0.45 * detail.x, grass_color, mud_color, sand_color);
  // fine bump: g = −∇(detail_strength · fbm), taken to view space with the normal
  vec3 gradient = detail_strength * color_noise_scale * vec3(detail.y, 0.0, detail.z);
  vec3 view_gradient = (VIEW_MATRIX * MODEL_MATRIX * vec4(gradient, 0.0)).xyz;
  NORMAL = shoal_perturbNormal(NORMAL, -view_gradient);
  // no specular reflection of the environment: the terrain's only specular is Phong's, below
  SPECULAR = 0.0;
  ROUGHNESS = 1.0;
#ifdef SHOAL_TERRAIN_CAUSTICS
  // as water.gdshader forms the water's q, so the light is focused by the ripples it draws
  vec3 local = (caustics_world_to_water * vec4(v_world, 1.0)).xyz;
  float depth = dot(caustics_plane_point - v_world, caustics_plane_frame[1]);
  bool under = depth > 0.0 && abs(local.x) <= caustics_half_size.x && abs(local.z) <= caustics_half_size.y;
  vec2 clock = shoal_rippleClock(caustics_clock, caustics_ripple_speed, caustics_ripple_period);
  vec2 ground = vec2(dot(v_world, caustics_plane_frame[0]), dot(v_world, caustics_plane_frame[2]));
  v_caustics = vec4(ground * caustics_ripple_scale + vec2(clock.x, 0.0), under ? depth * caustics_ripple_scale : 0.0,
                    length(fwidth(ground)) * caustics_ripple_scale);
  v_caustics_slice = clock.y;
#endif
}

// Phong per light (eqs 14–15), the constants three.js's terrain uses: diffuse, and a faint
// specular k_s = 0.03 with α = 24. Godot multiplies DIFFUSE_LIGHT by ALBEDO and adds the
// environment's ambient light × ALBEDO itself (eq 14's k_a i_a with k_a = k_d); LIGHT_COLOR
// carries a factor π for physically based models, divided out here.
const float shoal_terrainSpecular = 0.03;
const float shoal_terrainShininess = 24.0;

void light() {
  vec3 intensity = ATTENUATION * LIGHT_COLOR / PI;
#ifdef SHOAL_TERRAIN_CAUSTICS
  // the sun's light on the bed as the ripples above focus it (1 under flat water), as three.js's
  // terrain.setCaustics: directional lights only
  if (LIGHT_IS_DIRECTIONAL && caustics_strength > 0.0 && v_caustics.z > 0.0) {
    vec3 sun = normalize((INV_VIEW_MATRIX * vec4(LIGHT, 0.0)).xyz) * caustics_plane_frame;
    float focused = shoal_caustics(v_caustics.xy, v_caustics_slice, caustics_normal_strength * caustics_ripple_scale, v_caustics.w,
                                   v_caustics.z, sun, caustics_ior);
    intensity *= mix(1.0, focused, caustics_strength);
  }
#endif
  DIFFUSE_LIGHT += shoal_phong(NORMAL, LIGHT, VIEW, vec3(0.0), vec3(1.0), vec3(0.0), 1.0, vec3(0.0), intensity, vec3(0.0));
  SPECULAR_LIGHT += shoal_phong(NORMAL, LIGHT, VIEW, vec3(0.0), vec3(0.0), vec3(shoal_terrainSpecular), shoal_terrainShininess,
                                vec3(0.0), vec3(0.0), intensity);
}
