import type { Camera, WebGLRenderer } from 'three';

/**
 * A pass's own copy of each camera it renders for, per renderer × camera: made once (a clone of
 * the camera alone — its children, a light or a gun, have no place in a pass), then re-placed
 * every frame by the pass. Weakly held: a camera or renderer that goes away takes its copies along.
 */
export class CameraCopies {
  private readonly byRenderer = new WeakMap<WebGLRenderer, WeakMap<Camera, Camera>>();

  of(renderer: WebGLRenderer, camera: Camera): Camera {
    let byCamera = this.byRenderer.get(renderer);
    if (!byCamera) {
      byCamera = new WeakMap();
      this.byRenderer.set(renderer, byCamera);
    }
    let copy = byCamera.get(camera);
    if (!copy) {
      copy = (camera.clone as (recursive?: boolean) => Camera).call(camera, false);
      byCamera.set(camera, copy);
    }
    return copy;
  }
}
