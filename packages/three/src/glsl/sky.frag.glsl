// Sky dome colour: shoal_skyColor, the same function the water uses for reflected sky.
#include <shoal_lighting>

uniform vec3 horizon;
uniform vec3 zenith;
uniform vec3 sunDirection;
uniform vec3 sunColor;
varying vec3 vShoalDirection;

void main() {
  gl_FragColor = vec4(shoal_skyColor(normalize(vShoalDirection), normalize(sunDirection), horizon, zenith, sunColor), 1.0);
  #include <tonemapping_fragment>
  #include <colorspace_fragment>
}
