// What an eye under the water meets directly, not through the surface (the lake bed, the user's
// objects, the sky beside the water's square): the opaque pass's copy, each pixel seen through the
// water its line of sight crosses (water/path-below.glsl), by the same Beer–Lambert law the
// surface's own colour is absorbed by from below (water/absorption.glsl, absorbed.glsl).
#include <common>
#include <shoal_lighting>
#include <shoal_water>
#include <shoal_inverse_tone_mapping>

uniform sampler2D colorMap;
uniform sampler2D depthMap;
uniform mat4 projectionInverse;
// the water's plane in view space: (unit normal, offset), the water below it
uniform vec4 planeView;
uniform vec3 absorption;
uniform vec3 waterColor;
// 1: the copy holds sRGB-encoded colours (a copy of the canvas), decoded first
uniform float copyEncoded;
// 1: it holds tone-mapped colours (a tone-mapped canvas), undone after decoding
uniform float copyToneMapped;
varying vec2 vShoalUv;

void main() {
  vec4 copied = texture2D(colorMap, vShoalUv);
  vec3 seen = copied.rgb;
  if (copyEncoded > 0.5) seen = shoal_srgbToLinear(seen);
  if (copyToneMapped > 0.5) seen = shoal_inverseToneMapping(seen);
  float depth = texture2D(depthMap, vShoalUv).x;
  vec3 end = shoal_viewFromDepth(vShoalUv, depth, vec2(2.0, -1.0), projectionInverse);
  // the line of sight starts at the eye (an orthographic view's at the camera's plane)
  vec3 start = isOrthographic ? vec3(end.xy, 0.0) : vec3(0.0);
  float path = shoal_waterPathBelow(start, end, depth >= 1.0, planeView);
  gl_FragColor = vec4(shoal_waterAbsorbed(seen, waterColor, shoal_waterTransmittance(absorption, path, 0.0)), copied.a);
  #include <tonemapping_fragment>
  #include <colorspace_fragment>
}
