// Terrain: a flat grid displaced by shoal_terrainHeight (Novén 2017, eq 9 with noise on amplitude
// and spreads); the normal is the heightfield's exact one, from the analytic gradient.
#include <common>
#include <logdepthbuf_pars_vertex>
#include <clipping_planes_pars_vertex>
#include <shoal_terrain>

uniform vec2 center;
uniform vec2 sigma;
uniform float amplitude;
uniform float base;
uniform float noiseStrength;
uniform float noiseScale;
uniform float seed;

varying vec3 vShoalWorld;
varying vec3 vShoalNormal;

void main() {
  // The grid lies in the xz plane (y up); the chunk's 2D ground coordinate is (x, z).
  vec4 world = modelMatrix * vec4(position, 1.0);
  vec3 h = shoal_terrainHeight(world.xz, center, sigma, amplitude, base, noiseStrength, noiseScale, seed);
  world.y += h.x;
  vShoalWorld = world.xyz;
  // the surface y = h(x, z) has the normal (−∂h/∂x, 1, −∂h/∂z)
  vShoalNormal = normalize(vec3(-h.y, 1.0, -h.z));
  vec4 mvPosition = viewMatrix * world;
  gl_Position = projectionMatrix * mvPosition;
  #include <logdepthbuf_vertex>
  #include <clipping_planes_vertex>
}
