// The virtual cameras of planar reflection (Belyaev 2003; Novén 2017, section 5 and Figure 4) and
// Lengyel's oblique near-plane clipping ("Oblique View Frustum Depth Projection and Clipping",
// Journal of Game Development 1(2), 2005): the near plane is moved onto the water plane, so the
// mirrored view keeps only what is on the reflected side, without clip-plane shader variants.
import { Matrix4, Plane, Vector3, Vector4, type Camera } from 'three';

const _position = new Vector3();
const _forward = new Vector3();
const _up = new Vector3();
const _plane = new Plane();
const _planeNormal = new Vector3();
const _clip = new Vector4();
const _corner = new Vector4();
const _inverse = new Matrix4();

/**
 * Places `mirror` as the reflection of `camera` about the horizontal plane y = level: position,
 * look target and up vector all reflected; projection copied. The image it renders is mirrored
 * left-right (lookAt builds a right-handed frame), which the projective lookup undoes.
 */
export function reflectCamera(camera: Camera, level: number, mirror: Camera): void {
  _position.setFromMatrixPosition(camera.matrixWorld);
  camera.getWorldDirection(_forward);
  _up.setFromMatrixColumn(camera.matrixWorld, 1).normalize();
  mirror.position.set(_position.x, 2 * level - _position.y, _position.z);
  mirror.up.set(_up.x, -_up.y, _up.z);
  mirror.lookAt(_position.x + _forward.x, 2 * level - (_position.y + _forward.y), _position.z + _forward.z);
  mirror.updateMatrixWorld(true);
  mirror.projectionMatrix.copy(camera.projectionMatrix);
  mirror.projectionMatrixInverse.copy(camera.projectionMatrixInverse);
  mirror.layers.mask = camera.layers.mask;
}

/**
 * The horizontal plane that keeps y > level − bias (keepAbove) or y < level + bias, as a
 * THREE.Plane (points at positive distance are kept, as three's clipping planes expect).
 */
export function waterClipPlane(level: number, keepAbove: boolean, bias: number, target: Plane): Plane {
  return keepAbove ? target.set(_planeNormal.set(0, 1, 0), bias - level) : target.set(_planeNormal.set(0, -1, 0), level + bias);
}

/**
 * Replaces the near plane of `camera`'s projection by `worldPlane` (whose kept side faces away
 * from the camera). Lengyel 2005: with C the plane in view space and q the view-space corner of
 * the frustum opposite it, q = P⁻¹(sgn Cx, sgn Cy, 1, 1), the third row becomes 2C/(C·q) − row 4.
 * Works for perspective and orthographic projections; x and y of the projection are unchanged,
 * so projective texture lookups may use either matrix.
 */
export function applyObliqueNearPlane(camera: Camera, worldPlane: Plane): void {
  _plane.copy(worldPlane).applyMatrix4(camera.matrixWorldInverse);
  _clip.set(_plane.normal.x, _plane.normal.y, _plane.normal.z, _plane.constant);
  const e = camera.projectionMatrix.elements;
  _inverse.copy(camera.projectionMatrix).invert();
  _corner.set(Math.sign(_clip.x), Math.sign(_clip.y), 1, 1).applyMatrix4(_inverse);
  const scale = 2 / _clip.dot(_corner);
  e[2] = _clip.x * scale - e[3]!;
  e[6] = _clip.y * scale - e[7]!;
  e[10] = _clip.z * scale - e[11]!;
  e[14] = _clip.w * scale - e[15]!;
  camera.projectionMatrixInverse.copy(camera.projectionMatrix).invert();
}
