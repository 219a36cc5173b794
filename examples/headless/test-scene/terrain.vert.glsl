// Test-scene terrain: a flat grid displaced by shoal_terrainHeight (Novén 2017, eq 9 with noise).
#include <shoal_terrain>

uniform vec4 uGaussian;      // center.xy, sigma.xy
uniform vec4 uShape;         // amplitude, base, noiseStrength, noiseScale
uniform float uSeed;
varying vec3 vWorld;
varying vec3 vNormal;

void main() {
  vec2 ground = position.xy;
  vec3 h = shoal_terrainHeight(ground, uGaussian.xy, uGaussian.zw, uShape.x, uShape.y, uShape.z, uShape.w, uSeed);
  // y-up world: ground.x → x, ground.y → −z; the surface normal of y = h(x, z) is (−hx, 1, −hz).
  vWorld = vec3(ground.x, h.x, -ground.y);
  vNormal = normalize(vec3(-h.y, 1.0, h.z));
  gl_Position = projectionMatrix * viewMatrix * vec4(vWorld, 1.0);
}
