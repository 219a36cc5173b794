// shoal_terrainColor — grass, mud and sand by height and noise (Novén 2017, section 7).
// Mud below the shore line, grass above it, the boundary blended over ±blend and moved by the
// noise so it is not a contour line; where the noise is high, sand is mixed in.
// in:  height — terrain height; shoreHeight — where mud turns to grass; blend > 0 — half-width of
//      that transition; noise — a noise value in [-1,1]; grass, mud, sand — linear colours
// out: linear colour
// precision: float32, no cancellation
// glslify keeps a renamed copy of a module per requirer, so the guard is for plain #includes only.
#if !defined(SHOAL_TERRAIN_COLOR) || defined(GLSLIFY)
#define SHOAL_TERRAIN_COLOR

float shoal_terrainGrassWeight(float height, float shoreHeight, float blend, float noise) {
  return smoothstep(shoreHeight - blend, shoreHeight + blend, height + blend * noise);
}

vec3 shoal_terrainColor(float height, float shoreHeight, float blend, float noise,
                        vec3 grass, vec3 mud, vec3 sand) {
  vec3 ground = mix(mud, grass, shoal_terrainGrassWeight(height, shoreHeight, blend, noise));
  // Sand only where the noise is in its upper ~third, so it forms patches rather than a tint.
  return mix(ground, sand, smoothstep(0.35, 0.9, noise));
}

#endif
#pragma glslify: export(shoal_terrainColor)
