import { Box2, Matrix4, Vector2, Vector3, Vector4, type Camera, type PerspectiveCamera } from 'three';

// Scratch for the clipped polygon: a quad cut by one plane has at most 5 corners.
const _inside = [new Vector3(), new Vector3(), new Vector3(), new Vector3(), new Vector3(), new Vector3()];
const _view = [new Vector3(), new Vector3(), new Vector3(), new Vector3()];
const _clip = new Vector4();
const _world = new Vector3();
const _ndc = new Vector2();
const _box = new Box2();
const _window = new Matrix4();
const _one: ReflectedSurface[] = [];

/** The water a reflection is for: its four world corners in order, and how far (texture units) its ripples move a lookup. */
export interface ReflectedSurface {
  corners: readonly Vector3[];
  margin: number;
}

/**
 * Where the visible part of a planar quad (its four world corners, in order around it) lands in a
 * view whose clip space `viewProjection` gives — the mirror's, for the reflection the water
 * samples: the quad is cut at `camera`'s near plane (what lies behind the eye is not seen), then
 * projected; the NDC bounds go to `out`, clamped to [−1, 1]. A point of the water plane is its own
 * mirror image at the same depth, so the part the camera sees is the part the mirror must draw.
 * Returns false when none of the quad lies in front of the near plane.
 */
export function visibleRegion(corners: readonly Vector3[], camera: Camera, viewProjection: Matrix4, out: Box2): boolean {
  const near = (camera as PerspectiveCamera).isPerspectiveCamera ? (camera as PerspectiveCamera).near : 0;
  for (let i = 0; i < 4; i++) _view[i]!.copy(corners[i]!).applyMatrix4(camera.matrixWorldInverse);
  // Sutherland–Hodgman against z ≤ −near (view space looks down −z)
  let count = 0;
  for (let i = 0; i < 4; i++) {
    const a = _view[i]!;
    const b = _view[(i + 1) % 4]!;
    const aIn = a.z <= -near;
    const bIn = b.z <= -near;
    if (aIn) _inside[count++]!.copy(a);
    if (aIn !== bIn) _inside[count++]!.lerpVectors(a, b, (-near - a.z) / (b.z - a.z));
  }
  if (count === 0) return false;
  out.makeEmpty();
  for (let i = 0; i < count; i++) {
    _world.copy(_inside[i]!).applyMatrix4(camera.matrixWorld);
    _clip.set(_world.x, _world.y, _world.z, 1).applyMatrix4(viewProjection);
    const w = Math.max(_clip.w, 1e-9);
    out.expandByPoint(_ndc.set(_clip.x / w, _clip.y / w));
  }
  out.min.clampScalar(-1, 1);
  out.max.clampScalar(-1, 1);
  return true;
}

/**
 * The pixels of a width × height reflection target (x, y from the bottom, width, height) that the
 * visible surfaces can sample: the bounds of each one's visible region in the mirror's view,
 * widened by its ripples' reach and a texel for filtering; the whole target when none is visible.
 * Several surfaces: coplanar waters sharing one reflection.
 */
export function reflectionRegion(camera: Camera, surfaces: ReflectedSurface | readonly ReflectedSurface[], viewProjection: Matrix4, width: number, height: number, out: Vector4): Vector4 {
  let x0 = width;
  let y0 = height;
  let x1 = 0;
  let y1 = 0;
  const list = 'corners' in surfaces ? ((_one[0] = surfaces), _one) : surfaces;
  for (const surface of list) {
    if (!visibleRegion(surface.corners, camera, viewProjection, _box)) continue;
    // NDC → texture units, widened by the ripples' reach, then to whole texels with one more for filtering
    x0 = Math.min(x0, Math.max(0, Math.floor(((_box.min.x + 1) / 2 - surface.margin) * width) - 1));
    x1 = Math.max(x1, Math.min(width, Math.ceil(((_box.max.x + 1) / 2 + surface.margin) * width) + 1));
    y0 = Math.min(y0, Math.max(0, Math.floor(((_box.min.y + 1) / 2 - surface.margin) * height) - 1));
    y1 = Math.max(y1, Math.min(height, Math.ceil(((_box.max.y + 1) / 2 + surface.margin) * height) + 1));
  }
  if (x1 <= x0 || y1 <= y0) return out.set(0, 0, width, height);
  return out.set(x0, y0, x1 - x0, y1 - y0);
}

/**
 * Narrows `camera`'s projection to a region of its target (x, y from the bottom, in pixels of a
 * width × height target): the region's part of NDC maps onto the whole viewport, so drawn through
 * a viewport of that region the image lands on the texels the whole view would give them, and
 * lookups keep the whole view's clip space.
 */
export function narrowProjection(camera: Camera, region: Vector4, width: number, height: number): void {
  const a = (2 * region.x) / width - 1;
  const b = (2 * (region.x + region.z)) / width - 1;
  const c = (2 * region.y) / height - 1;
  const d = (2 * (region.y + region.w)) / height - 1;
  // x' = (2x − (a + b) w) / (b − a), y' likewise: [a, b] × [c, d] of NDC onto the whole viewport
  _window.set(2 / (b - a), 0, 0, -(a + b) / (b - a), 0, 2 / (d - c), 0, -(c + d) / (d - c), 0, 0, 1, 0, 0, 0, 0, 1);
  camera.projectionMatrix.premultiply(_window);
  camera.projectionMatrixInverse.copy(camera.projectionMatrix).invert();
}
