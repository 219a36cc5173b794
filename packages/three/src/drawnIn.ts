import type { Object3D, Scene } from 'three';

/** Whether `object` is drawn when `scene` is rendered: in it, and visible with every ancestor. */
export function isDrawnIn(object: Object3D, scene: Scene): boolean {
  let root: Object3D = object;
  for (let o: Object3D | null = object; o; o = o.parent) {
    if (!o.visible) return false;
    root = o;
  }
  return root === scene;
}
