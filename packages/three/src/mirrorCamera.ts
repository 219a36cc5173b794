// The virtual cameras of planar reflection (Belyaev 2003; Novén 2017, section 5 and Figure 4) and
// Lengyel's oblique near-plane clipping ("Oblique View Frustum Depth Projection and Clipping",
// Journal of Game Development 1(2), 2005): the near plane is moved onto the water plane, so the
// mirrored view keeps only what is on the reflected side, without clip-plane shader variants.
import { Matrix4, Plane, Vector3, Vector4, WebGPUCoordinateSystem, type Camera, type PerspectiveCamera } from 'three';

const _position = new Vector3();
const _target = new Vector3();
const _forward = new Vector3();
const _up = new Vector3();
const _plane = new Plane();
const _clip = new Vector4();
const _corner = new Vector4();
const _inverse = new Matrix4();
const _eye = new Vector3();

/** The mirror image of a point in `plane`: p − 2 (n·p + c) n. */
export function reflectPoint(plane: Plane, point: Vector3): Vector3 {
  return point.addScaledVector(plane.normal, -2 * plane.distanceToPoint(point));
}

/** The mirror image of a direction in `plane`: v − 2 (n·v) n. */
export function reflectDirection(plane: Plane, direction: Vector3): Vector3 {
  return direction.addScaledVector(plane.normal, -2 * plane.normal.dot(direction));
}

/**
 * Places `mirror` as the reflection of `camera` in `plane` (unit normal, any orientation): the
 * position, the look target and the up vector all reflected; the projection copied. The image it
 * renders is mirrored left-right (lookAt builds a right-handed frame), which the projective lookup
 * through the mirror's own matrices undoes.
 */
export function reflectCamera(camera: Camera, plane: Plane, mirror: Camera): void {
  _position.setFromMatrixPosition(camera.matrixWorld);
  camera.getWorldDirection(_forward);
  _up.setFromMatrixColumn(camera.matrixWorld, 1).normalize();
  _target.copy(_position).add(_forward);
  mirror.position.copy(reflectPoint(plane, _position));
  mirror.up.copy(reflectDirection(plane, _up));
  mirror.lookAt(reflectPoint(plane, _target));
  mirror.updateMatrixWorld(true);
  mirror.projectionMatrix.copy(camera.projectionMatrix);
  mirror.projectionMatrixInverse.copy(camera.projectionMatrixInverse);
  copyDrawingProperties(camera, mirror);
}

/**
 * What three reads from a camera beside its matrices, copied to a pass's own view of it: the
 * layers, near and far (a logarithmic depth buffer is scaled by far) and the reversed-depth flag
 * (a view without it would have its projection rebuilt by three on its first draw, an oblique near
 * plane and all).
 */
export function copyDrawingProperties(camera: Camera, view: Camera): void {
  view.layers.mask = camera.layers.mask;
  const from = camera as Camera & { near?: number; far?: number };
  const to = view as Camera & { near?: number; far?: number; _reversedDepth?: boolean };
  if (typeof from.near === 'number') to.near = from.near;
  if (typeof from.far === 'number') to.far = from.far;
  to._reversedDepth = camera.reversedDepth === true;
}

/**
 * The plane that keeps what lies on `plane`'s front side (keepFront) or its back, down to `bias`
 * beyond it, as a THREE.Plane (points at positive distance are kept, as three's clipping planes
 * expect).
 */
export function waterClipPlane(plane: Plane, keepFront: boolean, bias: number, target: Plane): Plane {
  if (keepFront) return target.set(plane.normal, plane.constant + bias);
  target.normal.copy(plane.normal).negate();
  target.constant = bias - plane.constant;
  return target;
}

/**
 * Whether an oblique near plane on `plane` can clip for `camera`: an eye on the plane, or nearer to
 * it than its near plane, leaves the oblique projection no depth range (it collapses); such frames
 * clip with a clip plane instead.
 */
export function obliqueClipFits(camera: Camera, plane: Plane): boolean {
  const near = (camera as PerspectiveCamera).isPerspectiveCamera ? (camera as PerspectiveCamera).near : 1e-3;
  return Math.abs(plane.distanceToPoint(_eye.setFromMatrixPosition(camera.matrixWorld))) > near;
}

/**
 * Replaces the near plane of `camera`'s projection by `worldPlane` (whose kept side faces away
 * from the camera). Lengyel 2005: with C the plane in view space and q the view-space corner of
 * the frustum opposite it, the third row is rebuilt so the near plane is C and q stays on the far
 * plane. OpenGL depth (z/w from −1 at near to 1 at far): q = P⁻¹(sgn Cx, sgn Cy, 1, 1) and the
 * third row becomes 2C/(C·q) − row 4. three's reversed depth (z/w from 1 at near to 0 at far, kept
 * where w − z ≥ 0): q = P⁻¹(sgn Cx, sgn Cy, 0, 1) and the third row becomes row 4 − C/(C·q).
 * WebGPU's depth (a camera in WebGPUCoordinateSystem: z/w from 0 at near to 1 at far):
 * q = P⁻¹(sgn Cx, sgn Cy, 1, 1) and the third row becomes C/(C·q).
 * Works for perspective and orthographic projections; x and y of the projection are unchanged,
 * so projective texture lookups may use either matrix.
 */
export function applyObliqueNearPlane(camera: Camera, worldPlane: Plane): void {
  _plane.copy(worldPlane).applyMatrix4(camera.matrixWorldInverse);
  _clip.set(_plane.normal.x, _plane.normal.y, _plane.normal.z, _plane.constant);
  const e = camera.projectionMatrix.elements;
  _inverse.copy(camera.projectionMatrix).invert();
  if (camera.reversedDepth === true) {
    _corner.set(Math.sign(_clip.x), Math.sign(_clip.y), 0, 1).applyMatrix4(_inverse);
    const scale = 1 / _clip.dot(_corner);
    e[2] = e[3]! - _clip.x * scale;
    e[6] = e[7]! - _clip.y * scale;
    e[10] = e[11]! - _clip.z * scale;
    e[14] = e[15]! - _clip.w * scale;
  } else if (camera.coordinateSystem === WebGPUCoordinateSystem) {
    _corner.set(Math.sign(_clip.x), Math.sign(_clip.y), 1, 1).applyMatrix4(_inverse);
    const scale = 1 / _clip.dot(_corner);
    e[2] = _clip.x * scale;
    e[6] = _clip.y * scale;
    e[10] = _clip.z * scale;
    e[14] = _clip.w * scale;
  } else {
    _corner.set(Math.sign(_clip.x), Math.sign(_clip.y), 1, 1).applyMatrix4(_inverse);
    const scale = 2 / _clip.dot(_corner);
    e[2] = _clip.x * scale - e[3]!;
    e[6] = _clip.y * scale - e[7]!;
    e[10] = _clip.z * scale - e[11]!;
    e[14] = _clip.w * scale - e[15]!;
  }
  camera.projectionMatrixInverse.copy(camera.projectionMatrix).invert();
}
