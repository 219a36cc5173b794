import { Matrix4, Plane, type Camera, type Scene, type WebGLRenderer } from 'three';
import { applyObliqueNearPlane, obliqueClipFits, reflectCamera, waterClipPlane } from '../mirrorCamera.js';
import { CameraCopies } from './cameraCopies.js';
import type { RendererState } from './RendererState.js';
import { TargetPass } from './TargetPass.js';

export type ClipMode = 'oblique' | 'clipPlane';


/**
 * The planar reflection (Novén 2017, section 5): the scene seen by the camera mirrored in the
 * water plane, clipped at the plane, into its own target. The mirrored cameras are kept per
 * renderer × camera. Run it between RendererState.enterPasses and leavePasses.
 */
export class ReflectionPass extends TargetPass {
  /** Mirror camera's projection × view: world → the reflection's clip space (for the projective lookup). */
  readonly viewProjection = new Matrix4();
  clipMode: ClipMode = 'oblique';
  /** Offset of the clip plane into the clipped side, world units: hides seams at the waterline. */
  clipBias = 0.01;
  private readonly mirrors = new CameraCopies();
  private readonly clipPlane = new Plane();

  constructor(name = 'ShoalWater.reflection') {
    super(name);
  }

  /**
   * Renders `scene` from `camera` mirrored in `plane` (unit normal) into the target, keeping only
   * the camera's side of the plane; the user's clipping planes still clip.
   */
  render(renderer: WebGLRenderer, scene: Scene, camera: Camera, plane: Plane, cameraInFront: boolean, state: RendererState): void {
    const mirror = this.mirrors.of(renderer, camera);
    reflectCamera(camera, plane, mirror);
    waterClipPlane(plane, cameraInFront, this.clipBias, this.clipPlane);
    // An eye on (or nearer than its near plane to) the water leaves no room for an oblique near
    // plane: its depth range collapses. Clip with a plane instead for such frames.
    const oblique = this.clipMode === 'oblique' && obliqueClipFits(camera, plane);
    if (oblique) applyObliqueNearPlane(mirror, this.clipPlane);
    else state.clipAlso(renderer, this.clipPlane);
    this.viewProjection.multiplyMatrices(mirror.projectionMatrix, mirror.matrixWorldInverse);
    renderer.setRenderTarget(this.target);
    renderer.render(scene, mirror);
    state.clipAsUser(renderer);
  }

  /** The reflection's clip-space matrix for a surface: viewProjection × model. */
  lookupMatrix(model: Matrix4, target: Matrix4): Matrix4 {
    return target.multiplyMatrices(this.viewProjection, model);
  }

}
