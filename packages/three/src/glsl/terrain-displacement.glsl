// The terrain's displacement (Novén 2017, eq 9 with noise on amplitude and spreads), shared by every
// program that draws its grid: the terrain, its shadow depth and distance materials, and the bake
// that computes the heights once. With SHOAL_TERRAIN_BAKED a vertex fetches its baked heights
// instead: one texel per vertex, by vertex index. Included as #include <shoal_terrain_displacement>
// (shaderSource.ts resolves it).
#include <shoal_terrain>

uniform vec2 center;
uniform vec2 sigma;
uniform float amplitude;
uniform float base;
uniform float noiseStrength;
uniform float noiseScale;
uniform float seed;
#ifdef SHOAL_TERRAIN_BAKED
uniform highp sampler2D shoalHeights;
uniform int shoalGridColumns;
#endif

// (height, ∂h/∂x, ∂h/∂z) at this grid vertex, whose ground position (its x and z) is `ground`
vec3 shoal_terrainAtVertex(vec2 ground) {
#ifdef SHOAL_TERRAIN_BAKED
  return texelFetch(shoalHeights, ivec2(gl_VertexID % shoalGridColumns, gl_VertexID / shoalGridColumns), 0).xyz;
#else
  return shoal_terrainHeight(ground, center, sigma, amplitude, base, noiseStrength, noiseScale, seed);
#endif
}
