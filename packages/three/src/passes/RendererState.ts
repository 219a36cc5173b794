import { Color, Scene, Vector4, type Camera, type Plane, type WebGLRenderer, type WebGLRenderTarget } from 'three';
import { ViewBoxes } from './ViewBoxes.js';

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
  private readonly boxes = new ViewBoxes();
  private scissorTest = false;
  private readonly clearColor = new Color();
  private clearAlpha = 1;
  private autoClear = true;
  private xrEnabled = false;
  private shadowAutoUpdate = true;
  private infoAutoReset = true;
  private clippingPlanes: Plane[] = [];
  /** The user's planes and one of the water's, handed to the renderer (kept between frames: no allocation). */
  private readonly withWaterPlane: Plane[] = [];
  private waterPlaneUsed = false;
  private readonly empty = new Scene();

  /** Saves the renderer's state, then sets what a nested pass needs. */
  enterPasses(renderer: WebGLRenderer): void {
    this.target = renderer.getRenderTarget();
    this.activeCubeFace = renderer.getActiveCubeFace();
    this.activeMipmapLevel = renderer.getActiveMipmapLevel();
    renderer.getViewport(this.viewport);
    renderer.getScissor(this.scissor);
    this.boxes.save(renderer);
    this.scissorTest = renderer.getScissorTest();
    renderer.getClearColor(this.clearColor);
    this.clearAlpha = renderer.getClearAlpha();
    this.autoClear = renderer.autoClear;
    this.xrEnabled = renderer.xr.enabled;
    this.shadowAutoUpdate = renderer.shadowMap.autoUpdate;
    this.infoAutoReset = renderer.info.autoReset;
    this.clippingPlanes = renderer.clippingPlanes;
    renderer.autoClear = true; // each pass clears its own target, whatever the caller does with the canvas
    // three r163 (the lowest supported) clears only what the write masks let through; the last material drawn
    // (one with depthWrite or colorWrite off, as the underwater pass's) may have left them off;
    // every material sets them again when drawn
    renderer.state.buffers.depth.setMask(true);
    renderer.state.buffers.color.setMask(true);
    renderer.xr.enabled = false; // the mirrored camera is not an XR camera
    renderer.shadowMap.autoUpdate = false; // shadows were rendered for this frame already
    renderer.info.autoReset = false; // keep counting this frame's calls through the passes
  }

  /** For the next render: the user's clipping planes and `plane` (a clip-plane pass; the user's still clip). */
  clipAlso(renderer: WebGLRenderer, plane: Plane): void {
    this.withWaterPlane.length = 0;
    for (const userPlane of this.clippingPlanes) this.withWaterPlane.push(userPlane);
    this.withWaterPlane.push(plane);
    renderer.clippingPlanes = this.withWaterPlane;
    this.waterPlaneUsed = true;
  }

  /** Back to the user's own clipping planes (their array, untouched). */
  clipAsUser(renderer: WebGLRenderer): void {
    renderer.clippingPlanes = this.clippingPlanes;
  }

  /**
   * Puts back everything enterPasses saved; the render target last, so its own viewport applies.
   * `camera` is the frame's: where a pass clipped with a plane of its own, three's clipping state
   * for the rest of the frame still holds that pass's planes (a nested render ends by re-projecting
   * renderer.clippingPlanes as they are then, and keeps its plane count), so an empty render with
   * the user's planes, which clears nothing, puts the frame's clipping back.
   */
  leavePasses(renderer: WebGLRenderer, camera: Camera): void {
    renderer.clippingPlanes = this.clippingPlanes;
    renderer.setClearColor(this.clearColor, this.clearAlpha);
    renderer.setViewport(this.viewport);
    renderer.setScissor(this.scissor);
    renderer.setScissorTest(this.scissorTest);
    renderer.setRenderTarget(this.target, this.activeCubeFace, this.activeMipmapLevel);
    if (this.waterPlaneUsed) {
      renderer.autoClear = false;
      renderer.render(this.empty, camera);
      this.waterPlaneUsed = false;
    }
    // setRenderTarget set the whole viewport: the boxes as they were, for what the frame draws next
    this.boxes.restore(renderer);
    renderer.autoClear = this.autoClear;
    renderer.xr.enabled = this.xrEnabled;
    renderer.shadowMap.autoUpdate = this.shadowAutoUpdate;
    renderer.info.autoReset = this.infoAutoReset;
    this.target = null; // hold no reference to the user's target between frames
  }
}
