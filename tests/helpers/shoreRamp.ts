// The soft shoreline's test scene, in numbers both engines' tests (and the WebGPU page) share: a
// ramp bed y = SHORE_SLOPE · x rising out of flat water at y = 0 along the shore x = 0, seen by a
// camera `distance` units out; and, from the ramp's own equation (not a depth buffer), what each
// pixel of a W × W view sees of it.
import * as THREE from 'three';

/** The bed's slope: under the water for x < 0. */
export const SHORE_SLOPE = 0.15;

/** The camera `distance` units out from the shore, looking at the origin. */
export function shoreCamera(distance: number): THREE.PerspectiveCamera {
  const camera = new THREE.PerspectiveCamera(45, 1, 0.1, 500);
  camera.position.set(-0.3 * distance, 0.4 * distance, distance);
  camera.lookAt(0, 0, 0);
  camera.updateMatrixWorld();
  return camera;
}

/** What pixel (column, row) of a `size` × `size` view (rows top-down) sees of the ramp, for a shoreline `width` wide. */
export function shoreRamp(size: number, width: number) {
  const rayOf = (camera: THREE.PerspectiveCamera, column: number, row: number): THREE.Vector3 =>
    new THREE.Vector3(((column + 0.5) / size) * 2 - 1, 1 - ((row + 0.5) / size) * 2, 0.5).unproject(camera).sub(camera.position).normalize();
  /** Where the pixel's ray meets the surface y = 0; null above the horizon or off the part compared. */
  const surfacePoint = (camera: THREE.PerspectiveCamera, column: number, row: number): THREE.Vector3 | null => {
    const d = rayOf(camera, column, row);
    if (d.y >= 0) return null;
    const p = camera.position.clone().addScaledVector(d, -camera.position.y / d.y);
    return Math.max(Math.abs(p.x), Math.abs(p.z)) < 150 ? p : null;
  };
  /** The water's depth the pixel sees through: how far below the surface its straight ray meets the ramp. */
  const depthSeen = (camera: THREE.PerspectiveCamera, column: number, row: number): number => {
    const p = surfacePoint(camera, column, row)!;
    const d = rayOf(camera, column, row);
    // p + t·d on the ramp y = SHORE_SLOPE·x, with p.y = 0
    const t = (SHORE_SLOPE * p.x) / (d.y - SHORE_SLOPE * d.x);
    return -SHORE_SLOPE * (p.x + t * d.x);
  };
  /** Whether the width spans at least nine pixels' change of depth there (else the shader widens it, which the model leaves out). */
  const fadesOverWidth = (camera: THREE.PerspectiveCamera, column: number, row: number): boolean => {
    const depth = depthSeen(camera, column, row);
    return 9 * (Math.abs(depthSeen(camera, column + 1, row) - depth) + Math.abs(depthSeen(camera, column, row + 1) - depth)) <= width;
  };
  /** Where the pixel's straight ray meets the ramp (through the water or not); null above the horizon or off the part compared. */
  const bedPoint = (camera: THREE.PerspectiveCamera, column: number, row: number): THREE.Vector3 | null => {
    const d = rayOf(camera, column, row);
    const o = camera.position;
    const t = (SHORE_SLOPE * o.x - o.y) / (d.y - SHORE_SLOPE * d.x);
    if (!(t > 0)) return null;
    const point = o.clone().addScaledVector(d, t);
    return Math.max(Math.abs(point.x), Math.abs(point.z)) < 150 ? point : null;
  };
  return { rayOf, surfacePoint, depthSeen, fadesOverWidth, bedPoint };
}
