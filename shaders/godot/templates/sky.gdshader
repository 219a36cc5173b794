// Shoal's analytic sky for Godot 4 (a sky shader for a WorldEnvironment's Sky): the same
// horizon-to-zenith gradient, sun disc and glow as three.js's Sky (shoal_skyColor,
// shaders/lighting/sky.glsl), so a lake looks alike in both engines. Keep its colours and sun
// direction equal to the water's, which reflects the same sky where no mirror texture is given.
shader_type sky;
#include "res://addons/shoal/lighting.gdshaderinc"

uniform vec3 sky_horizon : source_color = {{skyHorizon}};
uniform vec3 sky_zenith : source_color = {{skyZenith}};
uniform vec3 sun_direction = {{sunDirection}};
uniform vec3 sun_color : source_color = {{sunColor}};

void sky() {
#if CURRENT_RENDERER == RENDERER_COMPATIBILITY
  // Compatibility hands over the colours encoded and shows COLOR as it is: mix in linear light,
  // as Forward+, Mobile and three.js do, and encode the result
  COLOR = shoal_linearToSrgb(shoal_skyColor(EYEDIR, normalize(sun_direction), shoal_srgbToLinear(sky_horizon),
                                            shoal_srgbToLinear(sky_zenith), shoal_srgbToLinear(sun_color)));
#else
  COLOR = shoal_skyColor(EYEDIR, normalize(sun_direction), sky_horizon, sky_zenith, sun_color);
#endif
}
