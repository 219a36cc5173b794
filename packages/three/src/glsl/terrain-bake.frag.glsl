// Terrain heights baked once: writes the vertex's (height, ∂h/∂x, ∂h/∂z) to its texel.
flat in highp vec3 vShoalBakedHeight;

void main() {
  gl_FragColor = vec4(vShoalBakedHeight, 1.0);
}
