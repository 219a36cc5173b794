import { Color, Vector4, type Plane, type WebGLRenderer, type WebGLRenderTarget } from 'three';

/**
 * Everything a water pass may change on a renderer, saved before the passes and put back after
 * them, so the frame around them goes on as if they had not run (three's Reflector/Refractor do
 * the same). One per WaterSystem, reused every frame: nothing is allocated.
 */
export class RendererState {
  private target: WebGLRenderTarget | null = null;
  private activeCubeFace = 0;
  private activeMipmapLevel = 0;
  private readonly viewport = new Vector4();
  private readonly scissor = new Vector4();
  private scissorTest = false;
  private readonly clearColor = new Color();
  private clearAlpha = 1;
  private autoClear = true;
  private xrEnabled = false;
  private shadowAutoUpdate = true;
  private infoAutoReset = true;
  private clippingPlanes: Plane[] = [];

  /** Saves the renderer's state, then sets what a nested pass needs. */
  enterPasses(renderer: WebGLRenderer): void {
    this.target = renderer.getRenderTarget();
    this.activeCubeFace = renderer.getActiveCubeFace();
    this.activeMipmapLevel = renderer.getActiveMipmapLevel();
    renderer.getViewport(this.viewport);
    renderer.getScissor(this.scissor);
    this.scissorTest = renderer.getScissorTest();
    renderer.getClearColor(this.clearColor);
    this.clearAlpha = renderer.getClearAlpha();
    this.autoClear = renderer.autoClear;
    this.xrEnabled = renderer.xr.enabled;
    this.shadowAutoUpdate = renderer.shadowMap.autoUpdate;
    this.infoAutoReset = renderer.info.autoReset;
    this.clippingPlanes = renderer.clippingPlanes;
    renderer.autoClear = true; // each pass clears its own target, whatever the caller does with the canvas
    renderer.xr.enabled = false; // the mirrored camera is not an XR camera
    renderer.shadowMap.autoUpdate = false; // shadows were rendered for this frame already
    renderer.info.autoReset = false; // keep counting this frame's calls through the passes
  }

  /** The user's clipping planes as they were when the passes began. */
  get userClippingPlanes(): readonly Plane[] {
    return this.clippingPlanes;
  }

  /** Puts back everything enterPasses saved; the render target last, so its own viewport applies. */
  leavePasses(renderer: WebGLRenderer): void {
    renderer.autoClear = this.autoClear;
    renderer.xr.enabled = this.xrEnabled;
    renderer.shadowMap.autoUpdate = this.shadowAutoUpdate;
    renderer.info.autoReset = this.infoAutoReset;
    renderer.clippingPlanes = this.clippingPlanes;
    renderer.setClearColor(this.clearColor, this.clearAlpha);
    renderer.setViewport(this.viewport);
    renderer.setScissor(this.scissor);
    renderer.setScissorTest(this.scissorTest);
    renderer.setRenderTarget(this.target, this.activeCubeFace, this.activeMipmapLevel);
    this.target = null; // hold no reference to the user's target between frames
  }
}
