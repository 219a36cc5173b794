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

/**
 * The largest colour step between horizontally neighbouring pixels of a `size` × `size` view of the
 * ramp, rows top-down, linear values: across the shore without the fade (`hard`), and with it
 * (`soft`) across the shore and over the bed pairs where the fade changed either pixel by more than
 * `changedBy`. A hard line steps the first; a fade spread over pixels keeps the second small.
 */
export function shoreSteps(camera: THREE.PerspectiveCamera, size: number, hard: ArrayLike<number>, soft: ArrayLike<number>, changedBy = 0): { before: number; after: number } {
  const { surfacePoint, bedPoint } = shoreRamp(size, 0);
  const x = (column: number, row: number): number => surfacePoint(camera, column, row)?.x ?? NaN;
  const straddles = (column: number, row: number): boolean => x(column, row) < 0 && x(column + 1, row) >= 0;
  const changed = (column: number, row: number): boolean => [0, 1, 2].some((c) => Math.abs(soft[(row * size + column) * 4 + c]! - hard[(row * size + column) * 4 + c]!) > changedBy);
  const onBed = (column: number, row: number): boolean => bedPoint(camera, column, row) !== null && bedPoint(camera, column + 1, row) !== null;
  const largestStep = (pixels: ArrayLike<number>, pick: (column: number, row: number) => boolean): number => {
    let worst = 0;
    for (let row = 4; row < size - 4; row++) {
      for (let column = 2; column < size - 3; column++) {
        if (!pick(column, row)) continue;
        for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(pixels[(row * size + column) * 4 + c]! - pixels[(row * size + column + 1) * 4 + c]!));
      }
    }
    return worst;
  };
  return {
    before: largestStep(hard, straddles),
    after: largestStep(soft, (column, row) => straddles(column, row) || (onBed(column, row) && (changed(column, row) || changed(column + 1, row)))),
  };
}
