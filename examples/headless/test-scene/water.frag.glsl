// Test-scene water: no render targets yet — reflectance (Schlick, eqs 5–6 as corrected) mixes an
// analytic sky colour over a deep-water colour, with ripple normals from the noise gradient.
#include <shoal_noise>
#include <shoal_surface>
#include <shoal_optics>
#include <shoal_lighting>

uniform vec3 uSunDirection;
uniform float uTime;
varying vec3 vWorld;

void main() {
  vec4 ripple = shoal_fbmGrad(vec3(vWorld.xz * 0.2, uTime * 0.3), 2.0, 0.5);
  vec3 N = shoal_perturbNormal(vec3(0.0, 1.0, 0.0), -0.05 * vec3(ripple.y, 0.0, ripple.z));
  vec3 V = normalize(cameraPosition - vWorld);
  float R = shoal_fresnelSchlick(abs(dot(N, V)), 1.0, 1.333);
  vec3 sky = mix(vec3(0.55, 0.7, 0.9), vec3(0.2, 0.4, 0.8), clamp(reflect(-V, N).y, 0.0, 1.0));
  vec3 deep = vec3(0.02, 0.09, 0.12);
  vec3 colour = mix(deep, sky, R) + shoal_phong(N, uSunDirection, V, vec3(0.0), vec3(0.0), vec3(1.0), 120.0, vec3(0.0), vec3(0.0), vec3(1.0));
  gl_FragColor = vec4(colour, 1.0);
}
