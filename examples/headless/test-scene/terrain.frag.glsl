// Test-scene terrain colour: grass/mud/sand by height and noise, Phong-lit (eqs 14–15).
#include <shoal_noise>
#include <shoal_terrain>
#include <shoal_lighting>

uniform vec3 uSunDirection;
uniform float uShoreHeight;
varying vec3 vWorld;
varying vec3 vNormal;

void main() {
  float n = shoal_snoise(vec3(vWorld.xz * 0.15, 3.0));
  vec3 albedo = shoal_terrainColor(vWorld.y, uShoreHeight, 0.6, n,
                                   vec3(0.16, 0.36, 0.08), vec3(0.24, 0.17, 0.10), vec3(0.76, 0.68, 0.48));
  vec3 V = normalize(cameraPosition - vWorld);
  vec3 lit = shoal_phong(normalize(vNormal), uSunDirection, V, albedo, albedo, vec3(0.04), 16.0,
                         vec3(0.35, 0.4, 0.5), vec3(1.0, 0.96, 0.88), vec3(1.0));
  gl_FragColor = vec4(lit, 1.0);
}
