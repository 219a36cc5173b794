import { Color, Plane, type WebGLRenderTarget, type Camera, type Object3D, type Scene, type WebGLRenderer } from 'three';
import { waterClipPlane } from '../mirrorCamera.js';
import { createPassTarget, sizePassTarget, useEightBit } from './passTarget.js';
import type { RendererState } from './RendererState.js';


/**
 * The paper's refraction ('separate'): the scene beyond the water plane, from the camera itself,
 * clipped at the plane, into its own target. From above, nothing beyond the surface is sky: the
 * background and the environment's sky are hidden and the target clears to the water colour, so a
 * distorted lookup that reaches a clipped-away bank finds water, not sky. Restores the scene's
 * background, the sky's visibility and the clear colour it changed; run it between
 * RendererState.enterPasses and leavePasses.
 */
export class RefractionPass {
  readonly target: WebGLRenderTarget;
  clipBias = 0.01;
  private readonly clipPlane = new Plane();
  private readonly planes: Plane[] = [];
  private readonly clearColor = new Color();
  /** Whether the target holds GPU memory now (it is freed while another refraction source is used). */
  private allocated = false;

  constructor(name = 'ShoalWater.refraction') {
    this.target = createPassTarget(name);
  }

  setSize(width: number, height: number): void {
    sizePassTarget(this.target, width, height);
  }

  useEightBit(): void {
    useEightBit(this.target);
  }

  /** Renders what lies beyond `plane` as seen by `camera` (in front of the plane when cameraInFront). */
  render(renderer: WebGLRenderer, scene: Scene, camera: Camera, plane: Plane, cameraInFront: boolean, waterColor: Color, sky: Object3D | null, state: RendererState): void {
    waterClipPlane(plane, !cameraInFront, this.clipBias, this.clipPlane);
    this.planes.length = 0;
    for (const userPlane of state.userClippingPlanes) this.planes.push(userPlane);
    this.planes.push(this.clipPlane);
    const background = scene.background;
    const skyVisible = sky?.visible ?? false;
    renderer.getClearColor(this.clearColor);
    const clearAlpha = renderer.getClearAlpha();
    try {
      renderer.clippingPlanes = this.planes;
      if (cameraInFront) {
        scene.background = null;
        if (sky) sky.visible = false;
        renderer.setClearColor(waterColor, 1);
      }
      renderer.setRenderTarget(this.target);
      renderer.render(scene, camera);
      this.allocated = true;
    } finally {
      scene.background = background;
      if (sky) sky.visible = skyVisible;
      renderer.setClearColor(this.clearColor, clearAlpha);
      renderer.clippingPlanes = state.userClippingPlanes as Plane[];
    }
  }

  /** Frees the target's GPU memory while another refraction source is in use (three re-creates it on the next render). */
  release(): void {
    if (!this.allocated) return;
    this.target.dispose();
    this.allocated = false;
  }

  dispose(): void {
    this.target.dispose();
    this.allocated = false;
  }
}
