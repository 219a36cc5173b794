// Terrain heights baked once (TerrainHeightBake): the terrain's own grid drawn as points, one per
// vertex, each landing on its texel (column = vertex index mod the grid's columns); the height and
// gradient are computed exactly as terrain.vert.glsl computes them per frame, in a vertex shader
// with the same inputs, so what the terrain later fetches is the same float32 value.
#include <shoal_terrain_displacement>

uniform int shoalGridColumns;
uniform vec2 shoalGridTexel; // 1 / the target's size

flat out highp vec3 vShoalBakedHeight;

void main() {
  vShoalBakedHeight = shoal_terrainAtVertex(position.xz); // SHOAL_TERRAIN_BAKED is never defined here
  ivec2 cell = ivec2(gl_VertexID % shoalGridColumns, gl_VertexID / shoalGridColumns);
  gl_Position = vec4((vec2(cell) + 0.5) * shoalGridTexel * 2.0 - 1.0, 0.0, 1.0);
  gl_PointSize = 1.0;
}
