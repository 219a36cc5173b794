import { Color, Matrix4, Plane, type Camera, type Object3D, type Scene, type WebGLRenderer } from 'three';
import { applyObliqueNearPlane, copyDrawingProperties, obliqueClipFits, waterClipPlane } from '../mirrorCamera.js';
import { CameraCopies } from './cameraCopies.js';
import type { RendererState } from './RendererState.js';
import { SideCull } from './SideCull.js';
import { TargetPass } from './TargetPass.js';


/**
 * The paper's refraction ('separate'): the scene beyond the water plane, from the camera's place,
 * clipped at the plane by an oblique near plane (Lengyel 2005, as three's Refractor does; x and y
 * of the projection are the camera's, so the lookup is the camera's own), or by a clip plane when
 * the eye is too near the water for one, into its own target. From above, nothing beyond the surface is sky: the
 * background and the environment's sky are hidden and the target clears to the water colour, so a
 * distorted lookup that reaches a clipped-away bank finds water, not sky. Restores the scene's
 * background, the sky's visibility and the clear colour it changed; run it between
 * RendererState.enterPasses and leavePasses.
 */
/** Puts `view` where `camera` is in the world, with its projection (the view has no parent). */
function placeAs(camera: Camera, view: Camera): void {
  camera.matrixWorld.decompose(view.position, view.quaternion, view.scale);
  view.updateMatrixWorld(true);
  view.projectionMatrix.copy(camera.projectionMatrix);
  view.projectionMatrixInverse.copy(camera.projectionMatrixInverse);
  copyDrawingProperties(camera, view);
}

export class RefractionPass extends TargetPass {
  clipBias = 0.01;
  /** How many objects wholly on the camera's side of the plane the last render() hid itself (clipping with a plane; the oblique near plane's frustum test leaves them out uncounted). */
  readonly last = { culled: 0 };
  private readonly cull = new SideCull();
  private readonly clipPlane = new Plane();
  private readonly cameras = new CameraCopies();
  private readonly clearColor = new Color();
  /** Whether the target holds GPU memory now (it is freed while another refraction source is used). */
  private allocated = false;
  /** The inverse of the projection the last render drew with (oblique where it was): what undoes its depth. */
  readonly projectionInverse = new Matrix4();

  protected override remade(): void {
    this.allocated = false;
  }

  constructor(name = 'ShoalWater.refraction') {
    super(name);
  }

  /**
   * Renders what lies beyond `plane` as seen by `camera` (in front of the plane when cameraInFront);
   * objects wholly on the camera's side are left out before any draw call (`ignores`: never touched).
   */
  render(renderer: WebGLRenderer, scene: Scene, camera: Camera, plane: Plane, cameraInFront: boolean, waterColor: Color, sky: Object3D | null, state: RendererState,
         ignores: ((object: Object3D) => boolean) | null = null): void {
    waterClipPlane(plane, !cameraInFront, this.clipBias, this.clipPlane);
    const view = this.cameras.of(renderer, camera);
    placeAs(camera, view);
    const oblique = obliqueClipFits(camera, plane);
    const background = scene.background;
    const skyVisible = sky?.visible ?? false;
    renderer.getClearColor(this.clearColor);
    const clearAlpha = renderer.getClearAlpha();
    try {
      if (oblique) applyObliqueNearPlane(view, this.clipPlane);
      else state.clipAlso(renderer, this.clipPlane);
      if (cameraInFront) {
        scene.background = null;
        if (sky) sky.visible = false;
        renderer.setClearColor(waterColor, 1);
      }
      // the oblique near plane's frustum test leaves out what lies wholly on the camera's side; a clip plane does not cull
      this.last.culled = oblique ? 0 : this.cull.hide(scene, plane, !cameraInFront, this.clipBias, ignores);
      renderer.setRenderTarget(this.target);
      renderer.render(scene, view);
      this.projectionInverse.copy(view.projectionMatrixInverse);
      this.allocated = true;
    } finally {
      this.cull.restore();
      scene.background = background;
      if (sky) sky.visible = skyVisible;
      renderer.setClearColor(this.clearColor, clearAlpha);
      state.clipAsUser(renderer);
    }
  }

  /** Frees the target's GPU memory while another refraction source is in use (three re-creates it on the next render). */
  release(): void {
    if (!this.allocated) return;
    this.target.dispose();
    this.allocated = false;
  }

  override dispose(): void {
    // (three frees a target's depth texture with it)
    super.dispose();
    this.allocated = false;
  }
}
