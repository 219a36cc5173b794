// The underwater pass's one triangle over the whole view (its corners at clip (−1, −1), (3, −1),
// (−1, 3)): no camera, no model matrix.
varying vec2 vShoalUv;

void main() {
  vShoalUv = position.xy * 0.5 + 0.5;
  gl_Position = vec4(position.xy, 0.0, 1.0);
}
