import { Matrix4, Vector3, type Matrix3, type Plane } from 'three';

const _origin = new Vector3();
const _alongX = new Vector3();
const _alongZ = new Vector3();
const _normal = new Vector3();
const _local = new Vector3();
const _toLocal = new Matrix4();

/**
 * The world plane of a water surface whose local plane is y = 0 (a PlaneGeometry rotated onto xz),
 * from its world matrix: any rotation, scale (mirroring included) or translation, a parent's shear
 * too. Writes the plane (unit normal towards where local +y maps: the front) and the plane's
 * orthonormal frame as the columns of `frame`: along the local x axis, the normal, and their cross
 * product (along the local z axis unless a shear tilts it), so distances measured in it are world distances.
 */
export function surfacePlane(matrixWorld: Matrix4, plane: Plane, frame: Matrix3): void {
  _origin.setFromMatrixPosition(matrixWorld);
  _alongX.setFromMatrixColumn(matrixWorld, 0);
  _alongZ.setFromMatrixColumn(matrixWorld, 2);
  // the normal of the surface spanned by the local x and z axes (z × x = y), turned towards where
  // local +y maps: a mirroring transform (negative determinant) flips z × x but not the front
  _normal.crossVectors(_alongZ, _alongX).normalize();
  if (!(_normal.lengthSq() > 0.5)) throw new RangeError('WaterSystem: the surface has collapsed (a zero scale in its world matrix): no plane to reflect in');
  if (matrixWorld.determinant() < 0) _normal.negate();
  plane.setFromNormalAndCoplanarPoint(_normal, _origin);
  _alongX.normalize(); // already orthogonal to the normal (a cross product with it)
  _alongZ.crossVectors(_alongX, _normal);
  frame.set(_alongX.x, _normal.x, _alongZ.x, _alongX.y, _normal.y, _alongZ.y, _alongX.z, _normal.z, _alongZ.z);
}

/** The four world corners, in order around it, of a square water surface of side `size` (local plane y = 0). */
export function surfaceCorners(matrixWorld: Matrix4, size: number, corners: readonly Vector3[]): void {
  const half = size / 2;
  corners[0]!.set(-half, 0, -half).applyMatrix4(matrixWorld);
  corners[1]!.set(half, 0, -half).applyMatrix4(matrixWorld);
  corners[2]!.set(half, 0, half).applyMatrix4(matrixWorld);
  corners[3]!.set(-half, 0, half).applyMatrix4(matrixWorld);
}

/** Simplex noise repeats exactly over 867 units along each axis (3 · 289: the hash's ring). */
const NOISE_PERIOD = 867;

/**
 * The water's per-camera placement, the same for both renderers' materials: its plane and frame
 * (surfacePlane), the camera's offset from the surface origin (formed here in double precision),
 * and the surface origin in the plane's (x, z) reduced modulo the ripples' period, so float32
 * positions stay small wherever the water is.
 */
export function placeSurface(matrixWorld: Matrix4, camera: { matrixWorld: Matrix4 }, rippleScale: number, plane: Plane, frame: Matrix3,
                             eyeOffset: Vector3, rippleOrigin: { set(x: number, y: number): unknown }): void {
  surfacePlane(matrixWorld, plane, frame);
  const e = matrixWorld.elements;
  const m = camera.matrixWorld.elements;
  eyeOffset.set(m[12]! - e[12]!, m[13]! - e[13]!, m[14]! - e[14]!);
  const f = frame.elements;
  const u = e[12]! * f[0]! + e[13]! * f[1]! + e[14]! * f[2]!;
  const v = e[12]! * f[6]! + e[13]! * f[7]! + e[14]! * f[8]!;
  const period = NOISE_PERIOD / rippleScale;
  rippleOrigin.set(u - Math.floor(u / period) * period, v - Math.floor(v / period) * period);
}

/**
 * Whether the world point lies within the surface's square, seen along its normal: its local x
 * and z within ±size/2 (an eye there, below the plane, is in this water; a water elsewhere,
 * above an eye beside it, is not the one it looks through).
 */
export function withinSquare(matrixWorld: Matrix4, size: number, point: Vector3): boolean {
  _local.copy(point).applyMatrix4(_toLocal.copy(matrixWorld).invert());
  return Math.abs(_local.x) <= size / 2 && Math.abs(_local.z) <= size / 2;
}
