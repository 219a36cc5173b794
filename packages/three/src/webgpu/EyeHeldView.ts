import { LOD, type Camera, type Object3D } from 'three/webgpu';

/**
 * Holds a view drawn only for some cameras, and decides for each render's camera: three (WebGL
 * and WebGPU renderers alike) calls an LOD's update with the camera before it gathers the LOD's
 * children, so a view hidden there is neither drawn nor built. It has no levels: never chosen by
 * distance, and a raycast meets nothing in it. A clone (LOD.copy copies no children) holds nothing.
 */
export class EyeHeldView extends LOD {
  constructor(private readonly view?: Object3D, private readonly shows?: (camera: Camera) => boolean) {
    super();
    this.name = 'ShoalWater.underwaterHolder';
    if (view) this.add(view);
  }

  override update(camera: Camera): void {
    if (this.view && this.shows) this.view.visible = this.shows(camera);
  }
}
