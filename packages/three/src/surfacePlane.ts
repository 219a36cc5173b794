import { Vector3, type Matrix3, type Matrix4, type Plane } from 'three';

const _origin = new Vector3();
const _alongX = new Vector3();
const _alongZ = new Vector3();
const _normal = new Vector3();

/**
 * The world plane of a water surface whose local plane is y = 0 (a PlaneGeometry rotated onto xz),
 * from its world matrix: any rotation, scale or translation. Writes the plane (unit normal, the
 * local +y side in front) and the plane's orthonormal frame as the columns of `frame`: along the
 * local x axis, the normal, along the local z axis. The frame's x is made orthogonal to the normal
 * (a parent's shear can tilt it), so distances measured in it are world distances.
 */
export function surfacePlane(matrixWorld: Matrix4, plane: Plane, frame: Matrix3): void {
  _origin.setFromMatrixPosition(matrixWorld);
  _alongX.setFromMatrixColumn(matrixWorld, 0);
  _alongZ.setFromMatrixColumn(matrixWorld, 2);
  // the normal of the surface spanned by the local x and z axes, towards local +y (z × x = y)
  _normal.crossVectors(_alongZ, _alongX).normalize();
  if (!(_normal.lengthSq() > 0.5)) throw new RangeError('WaterSystem: the surface has collapsed (a zero scale in its world matrix): no plane to reflect in');
  plane.setFromNormalAndCoplanarPoint(_normal, _origin);
  _alongX.addScaledVector(_normal, -_alongX.dot(_normal)).normalize();
  _alongZ.crossVectors(_alongX, _normal);
  frame.set(_alongX.x, _normal.x, _alongZ.x, _alongX.y, _normal.y, _alongZ.y, _alongX.z, _normal.z, _alongZ.z);
}
