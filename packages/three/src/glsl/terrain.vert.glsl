// Terrain: a flat grid displaced by shoal_terrainHeight (Novén 2017, eq 9 with noise on amplitude
// and spreads); the normal is the heightfield's exact one, from the analytic gradient. The shape
// is defined in the terrain's own frame (move the mesh, and the valley moves with it), which also
// keeps float32 inputs small however far from the world origin the terrain stands. A static
// terrain fetches its heights, baked once, instead of three noise evaluations per vertex per pass.
// three's shadow chunks give the fragment shader its shadow coordinates (receiveShadow).
#include <common>
#include <logdepthbuf_pars_vertex>
#include <clipping_planes_pars_vertex>
#include <fog_pars_vertex>
#include <shoal_terrain_displacement>
#include <shadowmap_pars_vertex>

varying vec3 vShoalLocal;       // displaced position in the terrain's frame
varying float vShoalHeight;     // world height, for the shore line
varying vec3 vShoalViewPosition;
varying vec3 vShoalViewNormal;
varying vec3 vShoalViewAxisX;   // the terrain's x and z axes in view space, for the fine bump
varying vec3 vShoalViewAxisZ;
#ifdef SHOAL_CAUSTICS
uniform vec3 causticsOrigin;    // the water surface's origin (world)
varying vec3 vShoalFromWater;   // this point's world offset from it
#endif

void main() {
  // The grid lies in the xz plane (y up); the chunk's 2D ground coordinate is (x, z).
  vec3 h = shoal_terrainAtVertex(position.xz);
  vec3 displaced = vec3(position.x, position.y + h.x, position.z);
  vShoalLocal = displaced;
  vec4 worldPosition = modelMatrix * vec4(displaced, 1.0); // (and transformedNormal, below) the names three's shadowmap_vertex reads
  vShoalHeight = worldPosition.y;
#ifdef SHOAL_CAUSTICS
  vShoalFromWater = worldPosition.xyz - causticsOrigin;
#endif
  // the surface y = h(x, z) has the normal (−∂h/∂x, 1, −∂h/∂z)
  vec3 transformedNormal = normalMatrix * vec3(-h.y, 1.0, -h.z);
  vShoalViewNormal = normalize(transformedNormal);
  vShoalViewAxisX = mat3(modelViewMatrix) * vec3(1.0, 0.0, 0.0);
  vShoalViewAxisZ = mat3(modelViewMatrix) * vec3(0.0, 0.0, 1.0);
  vec4 mvPosition = modelViewMatrix * vec4(displaced, 1.0);
  vShoalViewPosition = mvPosition.xyz;
  gl_Position = projectionMatrix * mvPosition;
  #include <shadowmap_vertex>
  #include <logdepthbuf_vertex>
  #include <clipping_planes_vertex>
  #include <fog_vertex>
}
