import { Vector2, Vector3, Vector4, type Box2, type Camera, type Matrix4, type PerspectiveCamera } from 'three';

// Scratch for the clipped polygon: a quad cut by one plane has at most 5 corners.
const _inside = [new Vector3(), new Vector3(), new Vector3(), new Vector3(), new Vector3(), new Vector3()];
const _view = [new Vector3(), new Vector3(), new Vector3(), new Vector3()];
const _clip = new Vector4();
const _world = new Vector3();
const _ndc = new Vector2();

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
