// Sky dome: a unit box around the camera, drawn at the far plane (z = w) so it never occludes
// anything and is never cut by a near or far plane — also under an oblique (reflection) projection.
varying vec3 vShoalDirection;

void main() {
  vShoalDirection = position;
  vec4 clip = projectionMatrix * vec4(mat3(viewMatrix) * position, 1.0);
  gl_Position = clip.xyww;
}
