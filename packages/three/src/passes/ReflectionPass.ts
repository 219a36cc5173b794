import { Layers, Matrix4, Plane, Vector4, type Camera, type Object3D, type Scene, type WebGLRenderer } from 'three';
import { applyObliqueNearPlane, obliqueClipFits, reflectCamera, waterClipPlane } from '../mirrorCamera.js';
import { CameraCopies } from './cameraCopies.js';
import type { RendererState } from './RendererState.js';
import { ReflectionProxies } from './ReflectionProxies.js';
import { GridStandIns } from './GridStandIns.js';
import { SceneSignature } from './SceneSignature.js';
import { SideCull } from './SideCull.js';
import { TargetPass } from './TargetPass.js';
import { narrowProjection, reflectionRegion, type ReflectedSurface } from './visibleRegion.js';

export type ClipMode = 'oblique' | 'clipPlane';
/** 'always': the reflection is rendered every frame; 'onChange': only when what it shows changed. */
export type ReflectionUpdate = 'always' | 'onChange';

const isWaterSurface = (object: Object3D): boolean => object.userData.shoalWater === true;

export type { ReflectedSurface };

/**
 * The planar reflection (Novén 2017, section 5): the scene seen by the camera mirrored in the
 * water plane, clipped at the plane, into its own target. The mirrored cameras are kept per
 * renderer × camera. Run it between RendererState.enterPasses and leavePasses.
 */
export class ReflectionPass extends TargetPass {
  /** Mirror camera's projection × view: world → the reflection's clip space (for the projective lookup). */
  readonly viewProjection = new Matrix4();
  /**
   * The inverse of the projection × view the image's depth was drawn with (oblique where it was;
   * the tightened window leaves depth alone): normalised device coordinates → world. Kept with
   * the image, so a frame 'onChange' does not draw reads the depth it has.
   */
  readonly depthUnproject = new Matrix4();
  clipMode: ClipMode = 'oblique';
  /** Offset of the clip plane into the clipped side, world units: hides seams at the waterline. */
  clipBias = 0.01;
  /**
   * The layers the mirror draws, as well as the camera's own (all by default): leave out what a
   * rippled reflection does not need — small props, particles, decals.
   */
  readonly layers = new Layers();
  /**
   * 'always' (default): every frame. 'onChange': only when the camera, the plane or anything the
   * scene shows changed (see SceneSignature), or after invalidate(); the ripples' clock alone
   * never needs a new reflection, since it only moves the lookups.
   */
  update: ReflectionUpdate = 'always';
  /**
   * What the last render() did: drew (or kept the image it had), with how many draw calls, and how
   * many objects wholly beyond the plane it hid itself (clipping with a plane; with the oblique near
   * plane three's frustum test leaves them out, uncounted).
   */
  readonly last = { drawn: false, culled: 0, drawCalls: 0, region: new Vector4() };
  /**
   * Draw only the part of the target the visible water can sample — its screen rectangle widened
   * by the ripples' largest offset and a texel — through a frustum tightened to it (default true),
   * so what lies outside is neither drawn nor processed.
   */
  tightFrustum = true;
  /** Draw users' large plane grids by coarser copies (GridStandIns; WaterSystem's reflectionGrids). Default true; turned off, the copies are freed and the next render draws. */
  get thinGrids(): boolean {
    return this.thinning;
  }
  set thinGrids(on: boolean) {
    if (on === this.thinning) return;
    this.thinning = on;
    if (!on) this.grids.release();
    this.invalidate();
  }
  private thinning = true;
  private readonly grids = new GridStandIns();
  private readonly mirrors = new CameraCopies();
  private readonly clipPlane = new Plane();
  private readonly cull = new SideCull();
  private readonly proxies = new ReflectionProxies();
  private readonly signature = new SceneSignature();
  /** The camera (by id), target size and pixel region the image was drawn for; −1: none yet, or invalidated. */
  private drawnFor = { camera: -1, width: 0, height: 0, region: new Vector4() };
  private readonly region = new Vector4();

  constructor(name = 'ShoalWater.reflection') {
    super(name);
    this.layers.enableAll();
  }

  /**
   * Frees the target's GPU memory while the reflection comes from elsewhere (the opaque pass's
   * image, or the sky); the next render() re-creates it and draws.
   */
  release(): void {
    if (this.drawnFor.width === 0) return;
    this.target.dispose();
    this.drawnFor.width = this.drawnFor.height = 0;
    this.invalidate();
  }

  /** Frees the target and the grids' stand-ins. */
  override dispose(): void {
    super.dispose();
    this.grids.dispose();
  }

  protected override remade(): void {
    this.drawnFor.width = this.drawnFor.height = 0;
    this.invalidate();
  }

  /** The next render() draws, whatever the update policy: for changes 'onChange' cannot see. */
  invalidate(): void {
    this.drawnFor.camera = -1;
  }

  /**
   * Renders `scene` from `camera` mirrored in `plane` (unit normal) into the target, keeping only
   * the camera's side of the plane; the user's clipping planes still clip. Objects wholly on the
   * other side are left out before any draw call — by three's frustum test against the oblique
   * near plane, or, clipping with a plane, by SideCull (`ignores`: objects never to leave out). The
   * update policy watches everything but the water surfaces (userData.shoalWater): their clock
   * moves every frame and only moves the lookups.
   */
  render(renderer: WebGLRenderer, scene: Scene, camera: Camera, plane: Plane, cameraInFront: boolean, state: RendererState,
         ignores: ((object: Object3D) => boolean) | null = null, surface: ReflectedSurface | readonly ReflectedSurface[] | null = null): void {
    const mirror = this.mirrors.of(renderer, camera);
    reflectCamera(camera, plane, mirror);
    this.viewProjection.multiplyMatrices(mirror.projectionMatrix, mirror.matrixWorldInverse);
    this.pixelRegion(camera, surface, this.region);
    const drawn = this.drawnFor;
    const same = drawn.camera === camera.id && drawn.width === this.target.width && drawn.height === this.target.height && drawn.region.equals(this.region);
    if (this.update === 'onChange') {
      // the signature is written every frame, so the next frame compares with this one
      const changed = this.signature.changed(scene, camera, plane, isWaterSurface);
      if (same && !changed) {
        this.last.drawn = false;
        this.last.culled = this.last.drawCalls = 0;
        return;
      }
    } else {
      this.signature.reset();
    }
    mirror.layers.mask &= this.layers.mask;
    waterClipPlane(plane, cameraInFront, this.clipBias, this.clipPlane);
    // An eye on (or nearer than its near plane to) the water leaves no room for an oblique near
    // plane: its depth range collapses. Clip with a plane instead for such frames.
    const oblique = this.clipMode === 'oblique' && obliqueClipFits(camera, plane);
    if (oblique) applyObliqueNearPlane(mirror, this.clipPlane);
    else state.clipAlso(renderer, this.clipPlane);
    if (this.keepsDepth) this.depthUnproject.multiplyMatrices(mirror.projectionMatrix, mirror.matrixWorldInverse).invert();
    // lookups use the whole view's clip space (viewProjection, above; the oblique row leaves x and
    // y alone); the region is drawn through a window of it onto the same texels. The scissor is
    // set even for the whole target: three 0.163 otherwise drew a depth-textured target black
    // (measured: the traced sky test, tests/three/traced-lookups.test.ts)
    const r = this.region;
    const target = this.target;
    const whole = r.x === 0 && r.y === 0 && r.z === target.width && r.w === target.height;
    if (!whole) narrowProjection(mirror, r, target.width, target.height);
    target.viewport.copy(r);
    target.scissor.copy(r);
    target.scissorTest = true;
    // With the oblique near plane on the water, three's own frustum test already leaves out what
    // lies wholly beyond it; a clip plane does not cull, so those objects are hidden here.
    // objects that name a coarser stand-in for the reflection (userData.shoalReflectionProxy) swap
    // to it, in the mirror from above only: from below it mirrors the bed, drawn whole (as Godot's)
    const callsBefore = renderer.info.render.calls;
    try {
      // (inside the try: a swap or hide that throws part-way still gives back what it changed)
      this.proxies.grids = this.thinGrids ? this.grids : null;
      if (cameraInFront) this.proxies.swap(scene);
      this.last.culled = oblique ? 0 : this.cull.hide(scene, plane, cameraInFront, this.clipBias, ignores);
      renderer.setRenderTarget(this.target);
      renderer.render(scene, mirror);
    } finally {
      this.cull.restore();
      this.proxies.restore();
      state.clipAsUser(renderer);
      target.viewport.set(0, 0, target.width, target.height);
      target.scissor.set(0, 0, target.width, target.height);
      target.scissorTest = false;
    }
    // three resets its counters at each render() unless told not to
    this.last.drawCalls = renderer.info.autoReset ? renderer.info.render.calls : renderer.info.render.calls - callsBefore;
    this.last.drawn = true;
    this.last.region.copy(r);
    drawn.camera = camera.id;
    drawn.width = target.width;
    drawn.height = target.height;
    drawn.region.copy(r);
  }

  /** The target's pixels the visible surfaces can sample, or all of them (see reflectionRegion). */
  private pixelRegion(camera: Camera, surfaces: ReflectedSurface | readonly ReflectedSurface[] | null, out: Vector4): Vector4 {
    const { width, height } = this.target;
    if (!this.tightFrustum || !surfaces) return out.set(0, 0, width, height);
    return reflectionRegion(camera, surfaces, this.viewProjection, width, height, out);
  }

  /** The reflection's clip-space matrix for a surface: viewProjection × model. */
  lookupMatrix(model: Matrix4, target: Matrix4): Matrix4 {
    return target.multiplyMatrices(this.viewProjection, model);
  }

}
