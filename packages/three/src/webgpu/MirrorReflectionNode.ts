// The planar reflection for WebGPURenderer with Shoal's own mirrored camera (Novén 2017, section
// 5; Lengyel 2005 for the oblique near plane, in WebGPU's depth range: mirrorCamera.ts): the WebGL
// ReflectionPass's behaviour on the node renderer — the camera's side of the plane only, for a
// camera above or below it; objects wholly beyond the plane left out before any draw; only the
// target's texels the visible water can sample drawn, through a frustum narrowed to them; the
// reflection's own layers; stand-ins named by userData.shoalReflectionProxy, and users' large plane
// grids thinned (GridStandIns). A texture node (as
// three's ReflectorNode is) sampled at the mirrored screen position, whose pass runs before each
// render that draws the water.
import { Camera, DepthTexture, Layers, Matrix4, Node, NodeUpdateType, Plane, RenderTarget, TextureNode, Vector2, Vector3, Vector4, type Material, type NodeBuilder, type NodeFrame, type Object3D, type Renderer, type Scene } from 'three/webgpu';
import { texture, uniform, viewportUV } from 'three/tsl';
import { applyObliqueNearPlane, obliqueClipFits, reflectCamera, waterClipPlane } from '../mirrorCamera.js';
import { ReflectionProxies } from '../passes/ReflectionProxies.js';
import { GridStandIns } from '../passes/GridStandIns.js';
import { SideCull } from '../passes/SideCull.js';
import { waterPasses } from './passDepth.js';
import { drawWaterPass } from './drawWaterPass.js';
import { PerCameraTargets } from './PerCameraTargets.js';
import { viewSize } from './viewSize.js';
import { narrowProjection, reflectionRegion, type ReflectedSurface } from '../passes/visibleRegion.js';

const _size = new Vector2();
const _eye = new Vector3();
const _viewProjection = new Matrix4();

/** What the pass needs of its water, read as it draws. */
export interface MirroredSurface {
  /** The water's plane in world space, up, this frame. */
  readonly plane: Plane;
  readonly resolutionScale: number;
  readonly clipBias: number;
  /** The layers the mirror draws, as well as the camera's own. */
  readonly layers: Layers;
  /** Whether users' large plane grids are drawn by coarser copies (GridStandIns). */
  readonly thinGrids: boolean;
  /** Whether the image keeps the depth of what it drew (from below, the absorption's path to it). */
  readonly keepsDepth: boolean;
  /** The surfaces the image must serve (its own, and coplanar waters sharing it): corners and ripples' reach, this frame. */
  reflected(scene: Scene, camera: Camera): ReflectedSurface | readonly ReflectedSurface[];
  /** Hides, until showInPlane(), the other waters in its plane (none shows in its passes). */
  hideInPlane(scene: Scene): void;
  showInPlane(): void;
  /** Objects the pass never leaves out or swaps (the water surfaces, the sky). */
  ignores(object: Object3D): boolean;
  /**
   * Whether this render draws the reflection anew (the pass policy, the update policy): `region`
   * is the part of the target it would draw, for 'onChange' to compare. A drawn mirror: the one a
   * coplanar water drew this render, to sample instead (its depth too, where it kept one).
   */
  wanted(frame: NodeFrame, cameraInFront: boolean, region: Vector4): boolean | DrawnMirror;
  /** Told what each pass that drew did, for which camera, and the mirror it drew. */
  reported(report: Readonly<MirrorPassReport>, renderer: Renderer, camera: Camera, drawn: DrawnMirror): void;
}

/** A mirror a pass drew: its target (with its depth, where it kept one) and that depth's unprojection (normalised device coordinates → world). */
export interface DrawnMirror {
  readonly target: RenderTarget;
  readonly unproject: Matrix4;
}

/** What the last pass did: drawn or not, its draw calls, the objects it left out itself, and the target's texels drawn. */
export interface MirrorPassReport {
  drawn: boolean;
  drawCalls: number;
  culled: number;
  texels: number;
}

/** Renders the mirrored scene into a target per camera (the pass half of MirrorReflectionNode; PerCameraTargets). */
class MirrorPassNode extends Node {
  private readonly perCamera = new PerCameraTargets((target) => this.output.released(target));
  readonly last: MirrorPassReport = { drawn: false, drawCalls: 0, culled: 0, texels: 0 };
  private readonly clip = new Plane();
  private readonly region = new Vector4();
  private readonly cull = new SideCull();
  private readonly proxies = new ReflectionProxies();
  /** Coarser copies of users' plane grids (WaterSystem's reflectionGrids). */
  readonly grids = new GridStandIns();
  private readonly ignores = (object: Object3D): boolean => this.surface.ignores(object);
  /** Each target with its depth's unprojection, kept with its image ('onChange' samples an image drawn frames ago); held weakly. */
  private readonly drawnMirrors = new WeakMap<RenderTarget, DrawnMirror>();

  constructor(private readonly output: MirrorReflectionNode, private readonly surface: MirroredSurface) {
    super('void');
    this.updateBeforeType = NodeUpdateType.RENDER;
  }

  override updateBefore(frame: NodeFrame): boolean | undefined {
    // drawn inside a water pass (this one's or another's): with the image it has
    if (waterPasses.inside()) return undefined;
    const { renderer, scene, camera, material } = frame as unknown as { renderer: Renderer; scene: Scene; camera: Camera; material: Material };
    const last = this.last;
    last.drawn = false;
    last.drawCalls = last.culled = last.texels = 0;
    const { plane, clipBias } = this.surface;
    const cameraInFront = plane.distanceToPoint(_eye.setFromMatrixPosition(camera.matrixWorld)) >= 0;
    viewSize(renderer, this.surface.resolutionScale, _size);
    const { x: width, y: height } = _size;

    const mirror = this.perCamera.copyOf(camera, (frame as unknown as { frameId: number }).frameId);
    // the renderer rebuilds a camera's projection when its coordinate system differs, losing the oblique row
    mirror.coordinateSystem = camera.coordinateSystem;
    reflectCamera(camera, plane, mirror);
    _viewProjection.multiplyMatrices(mirror.projectionMatrix, mirror.matrixWorldInverse);
    const region = this.region.set(0, 0, width, height);
    if (this.output.tightFrustum) reflectionRegion(camera, this.surface.reflected(scene, camera), _viewProjection, width, height, region);
    const kept = this.perCamera.targetOf(camera);
    // this camera's own image, or none: never a coplanar water's of an earlier render, whose
    // target its owner may have freed since
    if (kept) this.output.show(kept, this.drawnMirrors.get(kept)?.unproject);
    else this.output.showNothing();
    // the depth is kept where the shader can undo it (not a logarithmic or reversed buffer)
    const keepsDepth = this.surface.keepsDepth && !renderer.logarithmicDepthBuffer && (renderer as Renderer & { reversedDepthBuffer?: boolean }).reversedDepthBuffer !== true;
    let wanted = this.surface.wanted(frame, cameraInFront, region);
    // an image kept without the depth now asked for ('onChange', absorption turned on) is drawn anew
    if (wanted === false && keepsDepth && kept && !kept.depthTexture) wanted = true;
    if (wanted !== true) {
      // a coplanar water's mirror of this render (its depth with it), or this one's kept
      if (wanted !== false) this.output.show(wanted.target, wanted.unproject);
      return undefined;
    }
    const target = this.perCamera.makeTarget(camera, width, height, keepsDepth);
    if (target.width !== width || target.height !== height) target.setSize(width, height);

    mirror.layers.mask &= this.surface.layers.mask;
    waterClipPlane(plane, cameraInFront, clipBias, this.clip);
    // an eye on the plane (within its near distance) leaves the oblique projection no depth range:
    // then the objects wholly beyond the plane are left out here, and the rest drawn whole
    const oblique = obliqueClipFits(camera, plane);
    if (oblique) applyObliqueNearPlane(mirror, this.clip);
    // the depth's normalised device coordinates → world, through the whole view's projection (the
    // narrowed window below draws the same texels)
    let drawn = this.drawnMirrors.get(target);
    if (!drawn) this.drawnMirrors.set(target, (drawn = { target, unproject: new Matrix4() }));
    const unproject = drawn.unproject;
    unproject.multiplyMatrices(mirror.projectionMatrix, mirror.matrixWorldInverse).invert();
    this.output.show(target, unproject);
    const whole = region.x === 0 && region.y === 0 && region.z === width && region.w === height;
    if (!whole) {
      narrowProjection(mirror, region, width, height);
      // three's viewports count rows from the top on both of its backends; the region, from the bottom
      target.viewport.set(region.x, height - region.y - region.w, region.z, region.w);
      target.scissor.copy(target.viewport);
      target.scissorTest = true;
    }

    const drawCallsBefore = renderer.info.render.drawCalls;
    drawWaterPass(renderer, scene, mirror, target, material, this.surface, () => {
      // stand-ins serve the mirror from above only: from below it mirrors the bed, drawn whole
      // (turned off, WaterSystem.reflectionGrids has freed the copies)
      this.proxies.grids = this.surface.thinGrids ? this.grids : null;
      if (cameraInFront) this.proxies.swap(scene);
      // with the oblique near plane three's frustum test leaves out what lies wholly beyond the plane
      last.culled = oblique ? 0 : this.cull.hide(scene, plane, cameraInFront, clipBias, this.ignores);
    }, () => {
      this.cull.restore();
      this.proxies.restore();
      target.viewport.set(0, 0, width, height);
      target.scissor.set(0, 0, width, height);
      target.scissorTest = false;
    });
    last.drawn = true;
    last.drawCalls = renderer.info.render.drawCalls - drawCallsBefore;
    last.texels = region.z * region.w;
    // (the frame's camera is the mirror's after its render: the one this pass was for is passed)
    this.surface.reported(last, renderer, camera, drawn);
    return undefined;
  }

  override dispose(): void {
    this.perCamera.dispose();
    this.grids.dispose();
    super.dispose();
  }
}

/** The reflection's image as a texture node at the mirrored screen position (set `uvNode` to offset it). */
export class MirrorReflectionNode extends TextureNode {
  /**
   * Draw only the part of the target the visible water can sample — its screen rectangle widened
   * by the ripples' largest offset and a texel — through a frustum narrowed to it (default true).
   */
  tightFrustum = true;
  private readonly pass: MirrorPassNode;
  /** What it samples before its first pass has drawn. */
  private readonly placeholder: RenderTarget;
  private readonly placeholderDepth = new DepthTexture(1, 1);
  /**
   * The depth of what the image shows (where the surface keeps it: keepsDepth), as a texture node
   * whose sample(uv) may be taken more than once; the inverse of the mirror's projection × view it
   * was drawn with (oblique where it was): normalised device coordinates → world; and 1 where the
   * image sampled this render has that depth.
   */
  readonly drawnDepth: TextureNode;
  readonly depthUnproject: { value: Matrix4 };
  readonly depthBound: { value: number };

  constructor(surface: MirroredSurface) {
    const placeholder = new RenderTarget(1, 1);
    // the mirrored camera's image is mirrored left-right: a point of the plane lands at x → 1 − x
    // of the view (its part of a split screen, or of an app's target)
    super(placeholder.texture, viewportUV.flipX());
    this.placeholder = placeholder;
    this.drawnDepth = texture(this.placeholderDepth) as unknown as TextureNode;
    this.depthUnproject = uniform(new Matrix4()) as unknown as { value: Matrix4 };
    this.depthBound = uniform(0) as unknown as { value: number };
    this.pass = new MirrorPassNode(this, surface);
  }

  /** Samples a pass's target, this water's or a coplanar one's (its depth too, with the unprojection it was drawn with). */
  show(target: RenderTarget, unproject: Matrix4 | undefined): void {
    this.value = target.texture;
    const depth = target.depthTexture && unproject ? target.depthTexture : null;
    this.drawnDepth.value = depth ?? this.placeholderDepth;
    this.depthBound.value = depth ? 1 : 0;
    if (depth) this.depthUnproject.value.copy(unproject!);
  }

  /** Samples the placeholder (no image drawn for this camera yet, nor shared this render). */
  showNothing(): void {
    this.value = this.placeholder.texture;
    this.drawnDepth.value = this.placeholderDepth;
    this.depthBound.value = 0;
  }

  /** A pass's target is given up: sample the placeholder if it was this one's image. */
  released(target: RenderTarget): void {
    if (this.value === target.texture) this.value = this.placeholder.texture;
    if (this.drawnDepth.value === target.depthTexture) {
      this.drawnDepth.value = this.placeholderDepth;
      this.depthBound.value = 0;
    }
  }

  /** Frees the coarser copies of users' plane grids it has made (reflectionGrids turned off); the next pass makes what it needs. */
  releaseGridStandIns(): void {
    this.pass.grids.release();
  }

  /** What the last pass did (see MirrorPassReport). */
  get last(): Readonly<MirrorPassReport> {
    return this.pass.last;
  }

  override setup(builder: NodeBuilder) {
    this.pass.build(builder);
    return super.setup(builder);
  }

  override dispose(): void {
    this.pass.dispose();
    this.placeholder.dispose();
    this.placeholderDepth.dispose();
    super.dispose();
  }
}
