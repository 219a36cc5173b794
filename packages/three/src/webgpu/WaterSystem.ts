// WaterSystem for three's WebGPURenderer (its WebGPU backend or its WebGL2 fallback): the same
// options, errors, update(dt) and dispose() as the WebGL WaterSystem, and the same shading
// (WaterNodeMaterial). Its passes are three's own nodes, which know WebGPU's clip space (depth
// 0..1, render targets' y) and run inside the renderer's frame:
// - the reflection is the scene drawn from the camera mirrored in the water's plane, near plane
//   made oblique at the plane (Lengyel 2005), at resolutionScale of the drawing buffer — the
//   paper's projective reflection (Novén 2017, section 5): by Shoal's own mirrored camera
//   (MirrorReflectionNode, the default: the WebGL pass's culling, narrowed frustum and layers), or
//   by three's reflector(), twice — one faces up and one down, since a reflector draws nothing for
//   a camera behind its plane — so that seen from under the water the surface mirrors the scene
//   below it, as the WebGL pass does;
// - the refraction is the opaque pass's image (viewportTexture: a copy of what was drawn before
//   the water; 'reuse', the default), or what lies beyond the plane drawn into a target of its own
//   with an oblique near plane (RefractionNode; 'separate').
import { Box3, Layers, Matrix3, Mesh, Object3D, PlaneGeometry, Plane, RenderTarget, Vector2, Vector3, Vector4, WebGPUCoordinateSystem, type Camera, type Color, type NodeFrame, type Renderer, type Scene } from 'three/webgpu';
import { reflector, select, viewportUV } from 'three/tsl';
import { checkChoice, checkNumber, checkOptionsObject } from '../options.js';
import { isDrawnIn } from '../drawnIn.js';
import { checkRendererKind } from '../rendererCheck.js';
import { placeSurface, surfaceCorners, surfacePlane, withinSquare } from '../surfacePlane.js';
import type { WaterEnvironment } from '../WaterEnvironment.js';
import { checkReflectionGrids, resolveWaterSystemOptions, type ReflectionMethod, type RefractionMode, type WaterSystemOptions } from '../waterSystemOptions.js';
import { isAnalyticBackground, ScenePassPolicy, type PassDecision, type PassPolicy, type PassQuery } from '../passes/PassPolicy.js';
import { SceneSignature } from '../passes/SceneSignature.js';
import { UnchangedView } from '../passes/UnchangedView.js';
import type { ReflectionUpdate } from '../passes/ReflectionPass.js';
import type { ReflectedSurface } from '../passes/visibleRegion.js';
import { coplanarWaters, type CoplanarWater } from './CoplanarWaters.js';
import { MirrorReflectionNode } from './MirrorReflectionNode.js';
import { waterPasses } from './passDepth.js';
import { viewRectangle, viewSize } from './viewSize.js';
import { RefractionNode } from './RefractionNode.js';
import { EyeHeldView } from './EyeHeldView.js';
import { UnderwaterView } from './UnderwaterView.js';
import { WaterNodeMaterial } from './WaterNodeMaterial.js';
import { resolveWaterMaterialOptions } from '../waterMaterialOptions.js';

const OWNER = 'WaterSystem';
const _size = new Vector2();
const _eye = new Vector3();
const _view = new Vector4();
const isWaterSurface = (object: Object3D): boolean => object.userData.shoalWater === true;

/** The option values the WebGPU path does not have yet, each with what to use instead. */
const NOT_ON_WEBGPU: Array<[keyof WaterSystemOptions, unknown, string]> = [
  ['clipMode', 'clipPlane', "clipMode 'clipPlane' is not available on WebGPURenderer: its reflection clips with an oblique near plane ('oblique', the default)"],
];

type ReflectorNode = ReturnType<typeof reflector>;

/** How the WebGPU water draws its planar reflection: Shoal's own mirrored camera, or three's reflector() node. */
export type ReflectionPassKind = 'mirror' | 'reflector';

/** The WebGL WaterSystem's options, and one of the WebGPU path's own. */
export interface WebGPUWaterSystemOptions extends WaterSystemOptions {
  /**
   * 'mirror' (the default): Shoal's own mirrored camera (MirrorReflectionNode), which draws what
   * the WebGL pass draws — the camera's side of the plane, objects wholly beyond it left out, only
   * the texels the visible water samples, `reflectionLayers`. 'reflector': three's reflector()
   * node, one facing up and one down (it has no layers, culling or clip bias of its own; three
   * draws it once per animation frame and camera). The bench measures both (docs/bench).
   */
  reflectionPass?: ReflectionPassKind;
}

/**
 * A water surface for WebGPURenderer that renders its own reflection and refraction: add it to a
 * scene and render as usual. Import it from `@shoal/three/webgpu`.
 */
export class WaterSystem extends Object3D implements CoplanarWater {
  readonly material: WaterNodeMaterial;
  readonly surface: Mesh<PlaneGeometry, WaterNodeMaterial>;
  /** How the reflection is drawn (fixed at construction). */
  readonly reflectionPass: ReflectionPassKind;
  /** With reflectionPass 'mirror': the reflection's node (its `tightFrustum`, its `last` pass). */
  readonly mirror: MirrorReflectionNode | null;
  /**
   * With reflectionPass 'reflector': three's reflector nodes, for a camera above the water (its
   * `target` lies in the surface, facing up) and below it (facing down).
   */
  readonly reflectors: { readonly above: ReflectorNode; readonly below: ReflectorNode } | null;
  readonly size: number;
  /** The measured profile quality 'auto' chose, or null. */
  readonly qualityProfile: string | null;
  /** Decides which passes each frame needs (as the WebGL water's); replace it to decide otherwise. */
  passPolicy: PassPolicy;
  /** What the last render of the water did (see the WebGL WaterSystem's): whether it sampled a reflection, the separate refraction, or the opaque pass's image, whether its absorption had its path (`absorbed`: from below always, from above where the depth of what the refraction shows was readable) and its soft shoreline the depth it fades by (`softShore`, from above), and whether what the eye under the water meets directly was absorbed (`underwater`: with absorption, the eye below the plane and within the square, no override material, where the opaque pass's copy could be had); and whether, with reflectionUpdate 'onChange', the copies of the opaque pass this render sampled were taken in an earlier one (`opaqueCopyKept`: nothing they show, nor the renderer's settings for them, had changed since). */
  readonly lastFrame = { reflection: false, refraction: false, reusedOpaque: false, reflectionDrawn: false, reflectionDrawCalls: 0, reflectionCulled: 0, reflectionTexels: 0, screenSpaceReflection: false, reflectionShared: false, absorbed: false, softShore: false, underwater: false, opaqueCopyKept: false };
  /** What the eye under the water meets directly, absorbed: one triangle drawn just before the surface. */
  private readonly underwater: UnderwaterView;

  private readonly plane = new Plane();
  /** The plane this frame's decision and passes use. */
  private readonly framePlane = new Plane();
  private readonly worldPlaneNow = new Plane();
  private readonly placeholders = [new RenderTarget(1, 1), new RenderTarget(1, 1)] as const;
  private readonly planeFrame = new Matrix3();
  private refractionMode: RefractionMode;
  private refractionNode: RefractionNode | null = null;
  /** The pass's lookup straight behind each point, as the node was made (its sample() replaces the node's uvNode with the rippled one). */
  private refractionStraightUV: unknown = null;
  private bias: number;
  private updateMode: ReflectionUpdate;
  private readonly signature = new SceneSignature();
  /** What the reflection's image was last drawn for: camera, side, drawing-buffer size, target region (camera -1: draw anew). */
  private readonly drawnFor = { camera: -1, above: true, width: 0, height: 0, region: new Vector4() };
  /** With reflectionUpdate 'onChange': whether the view the opaque pass's copies were taken of is unchanged (they are then kept). */
  private readonly opaqueView = new UnchangedView();
  /** The render (NodeFrame.renderId) and camera the copies were last decided for, and what was decided: both copies ask, once. */
  private readonly copiesFor = { frame: null as NodeFrame | null, render: -1, camera: -1, kept: false };
  /** What the copies' view leaves out: this water's own parts, drawn after the copies are taken. */
  private readonly drawnAfterCopy = (object: Object3D): boolean => object === this.surface || object === this.underwater.mesh;
  private readonly mirrorLayers = new Layers();
  /** Whether the mirror thins users' large plane grids (reflectionGrids 'auto'). */
  private thinGrids = true;
  /** The surface's world corners and its ripples' reach, for the mirror's narrowed frustum. */
  private readonly reflected: ReflectedSurface & { corners: Vector3[] } = { corners: [new Vector3(), new Vector3(), new Vector3(), new Vector3()], margin: 0 };
  /** The surfaces its mirror serves this render: its own and coplanar waters' sharing it. */
  private readonly served: ReflectedSurface[] = [];
  /** Its entry among the live waters (CoplanarWaters). */
  private readonly coplanarRef: WeakRef<CoplanarWater>;
  private readonly decision: PassDecision = { inView: false, reflection: false, refraction: false };
  /**
   * The animation frame (NodeFrame.frameId) and camera the decision was made for: both passes ask,
   * once (not per render: a pass's own nested render counts as a render).
   */
  private readonly decidedFor = { frame: -1, camera: -1 };
  private readonly query: PassQuery;
  private readonly surfaceBounds = new Box3();
  private reflectionScale = 0.5;

  constructor(options: WebGPUWaterSystemOptions = {}) {
    const { reflectionPass = 'mirror', ...shared } = checkOptionsObject(OWNER, options) as WebGPUWaterSystemOptions;
    const pass = checkChoice(OWNER, 'reflectionPass', reflectionPass, ['mirror', 'reflector'] as const);
    const o = resolveWaterSystemOptions(shared);
    // three's reflector has no clip bias or layers of its own: asking for them there is an error, not a silent no-op
    if (pass === 'reflector') {
      const lacks = { clipBias: 'clip bias', reflectionLayers: 'layers', reflectionGrids: 'stand-ins' } as const;
      for (const key of Object.keys(lacks) as Array<keyof typeof lacks>) {
        if ((shared as Record<string, unknown>)[key] !== undefined) throw new RangeError(`${OWNER}: ${key} needs reflectionPass 'mirror' (the default): three's reflector() has no ${lacks[key]} of its own`);
      }
    }
    for (const [key, value, message] of NOT_ON_WEBGPU) {
      if ((shared as Record<string, unknown>)[key] === value || (o as unknown as Record<string, unknown>)[key] === value) throw new RangeError(`${OWNER}: ${message}`);
    }
    // (the material is built without it, then given it once the refraction is set: its shading is composed once, with that refraction's depth)
    const shoreline = resolveWaterMaterialOptions(o.material).shorelineWidth;
    super();
    this.size = o.size;
    this.position.y = o.level;
    this.qualityProfile = o.qualityProfile;
    this.material = new WaterNodeMaterial({ ...o.material, shorelineWidth: 0 });
    this.material.screenSpaceReflection = o.reflectionMethod === 'screenSpace';
    this.material.keepsOpaqueCopy = (frame) => this.keepsOpaqueCopy(frame);
    this.reflectionScale = o.resolutionScale;
    this.mirrorLayers.mask = o.reflectionLayers;
    this.thinGrids = o.reflectionGrids;
    this.bias = o.clipBias;
    this.updateMode = o.reflectionUpdate;
    this.reflectionPass = pass;
    if (pass === 'mirror') {
      this.mirror = this.createMirror();
      this.reflectors = null;
      const mirror = this.mirror;
      this.material.setReflection({ uvNode: mirror.uvNode, sample: (uv) => {
        mirror.uvNode = uv as never;
        return mirror;
      }, depthAt: (uv) => mirror.drawnDepth.sample(uv as never), depthUnproject: mirror.depthUnproject, depthBound: mirror.depthBound });
    } else {
      this.mirror = null;
      // each with a placeholder image of its own: three binds texture nodes by their texture, and the
      // shared default would make the two one binding (the side not drawn would hide the other)
      const up = reflector({ resolutionScale: o.resolutionScale, bounces: false, defaultTexture: this.placeholders[0].texture } as never);
      const down = reflector({ resolutionScale: o.resolutionScale, bounces: false, defaultTexture: this.placeholders[1].texture } as never);
      this.reflectors = { above: up, below: down };
      // three's reflector mirrors in its target's xy plane (normal +z): turned to face up (and down) in the surface
      up.target.rotateX(-Math.PI / 2);
      down.target.rotateX(Math.PI / 2);
      // looked up in the view's coordinates (three's default is the whole target's): its target holds
      // the camera's view whatever its size, so a split screen's part finds its reflection too
      this.material.setReflection({ uvNode: viewportUV.flipX(), sample: (uv, below) => {
        up.uvNode = uv as never;
        down.uvNode = uv as never;
        return select(below as never, down, up);
      } });
      this.gateReflection(up, true);
      this.gateReflection(down, false);
    }
    const policy = new ScenePassPolicy();
    policy.skipEmptyPasses = o.skipEmptyPasses;
    this.passPolicy = policy;
    const environment = this.material.environment;
    this.query = {
      scene: null as unknown as Scene,
      camera: null as unknown as Camera,
      plane: this.framePlane,
      cameraInFront: true,
      surfaceBounds: this.surfaceBounds,
      ignores: (object) => object.userData.shoalWater === true || object === environment.sky,
      skyIsAnalytic: true,
    };
    this.refractionMode = o.refraction;
    this.useRefraction(o.refraction);
    if (shoreline > 0) this.material.shorelineWidth = shoreline;

    this.surface = new Mesh(new PlaneGeometry(this.size, this.size).rotateX(-Math.PI / 2), this.material);
    this.surface.name = 'ShoalWater.surface';
    // drawn after the other opaque objects, so the copy of the opaque pass holds what is behind it
    this.surface.renderOrder = 1e6;
    this.surface.userData.shoalWater = true;
    if (this.reflectors) this.surface.add(this.reflectors.above.target, this.reflectors.below.target);
    this.surface.onBeforeRender = (renderer, _scene, camera) => this.beforeSurfaceRender(renderer as unknown as Renderer, camera);
    this.surface.onAfterRender = () => {
      this.material.noteCopies();
      // every copy of the opaque pass this render sampled was one taken earlier (outside the water's passes)
      if (!waterPasses.inside()) this.lastFrame.opaqueCopyKept = this.material.opaqueCopyKeptNow && !this.material.opaqueCopyTakenNow;
    };
    // drawn after the other opaque objects and just before the surface, in every view (the eye
    // under the water may see none of the surface), while the water absorbs and holds the eye;
    // added before the surface, for a renderer that does not sort
    this.underwater = new UnderwaterView(this.material);
    const triangle = this.underwater.mesh;
    triangle.renderOrder = this.surface.renderOrder - 0.5;
    triangle.layers = this.surface.layers;
    triangle.userData.shoalWater = true;
    triangle.onBeforeRender = (renderer, scene, camera) => this.beforeUnderwaterRender(renderer as unknown as Renderer, scene as Scene, camera);
    triangle.onAfterRender = () => {
      this.material.noteCopies();
      // (prepared for no draw but the next: a shadow pass or a raycast finds it empty)
      this.underwater.skip();
    };
    const holder = new EyeHeldView(triangle, (camera) => this.decideUnderwater(camera));
    holder.layers = this.surface.layers;
    this.add(holder, this.surface);
    this.coplanarRef = coplanarWaters.add(this);
  }

  /** Its plane in the world now (CoplanarWater). */
  worldPlane(): Plane {
    surfacePlane(this.surface.matrixWorld, this.worldPlaneNow, this.planeFrame);
    return this.worldPlaneNow;
  }

  /** What its mirror's image depends on beside the camera and the plane, or '' where it shares none (CoplanarWater). */
  shareKey(): string {
    if (!this.mirror || this.updateMode !== 'always' || this.material.screenSpaceReflection) return '';
    // (an absorbing water samples the mirror's depth too: only one that keeps it serves it)
    return `${this.reflectionScale}|${this.bias}|${this.mirrorLayers.mask}|${this.mirror.tightFrustum}|${this.thinGrids}|${this.material.absorbs}`;
  }

  /** Whether it is drawn in `scene`: in it, and visible with every ancestor (CoplanarWater). */
  drawsIn(scene: Scene): boolean {
    return isDrawnIn(this, scene);
  }

  /** Its world corners and its ripples' reach (CoplanarWater). */
  reflectedSurface(): ReflectedSurface {
    surfaceCorners(this.surface.matrixWorld, this.size, this.reflected.corners);
    this.reflected.margin = this.material.uniforms.rippleStrength.value;
    return this.reflected;
  }

  /** The sun and sky the water reflects and glints with (shared when one was given). */
  get environment(): WaterEnvironment {
    return this.material.environment;
  }

  /** The reflection's resolution, a share (0, 1] of the drawing buffer's. */
  get resolutionScale(): number {
    return this.reflectionScale;
  }
  set resolutionScale(scale: number) {
    this.reflectionScale = checkNumber(OWNER, 'resolutionScale', scale, { min: 0, minExclusive: true, max: 1 });
    if (this.reflectors) for (const node of [this.reflectors.above, this.reflectors.below]) (node.reflector as unknown as { resolutionScale: number }).resolutionScale = this.reflectionScale;
  }

  /** Offset of the clip planes into the clipped side, ≥ 0 world units: hides seams at the waterline (three's reflector has none). */
  get clipBias(): number {
    return this.bias;
  }
  set clipBias(bias: number) {
    const checked = checkNumber(OWNER, 'clipBias', bias, { min: 0, max: 1e3 });
    if (this.reflectors && checked !== this.bias) throw new RangeError(`${OWNER}: clipBias needs reflectionPass 'mirror' (the default): three's reflector() has no clip bias of its own`);
    this.bias = checked;
  }

  /**
   * The layers the reflection draws, with the camera's own (all by default): enable or disable
   * layers on it. With reflectionPass 'reflector' it throws: three's reflector draws the camera's
   * layers, and changes here would be lost without a word.
   */
  get reflectionLayers(): Layers {
    if (this.reflectors) throw new RangeError(`${OWNER}: reflectionLayers needs reflectionPass 'mirror' (the default): three's reflector() has no layers of its own`);
    return this.mirrorLayers;
  }

  /**
   * 'auto': users' large plane grids are drawn by coarser copies in the mirror from above (see the
   * option); null: whole. With reflectionPass 'reflector' it throws, as reflectionLayers does.
   */
  get reflectionGrids(): 'auto' | null {
    if (this.reflectors) throw new RangeError(`${OWNER}: reflectionGrids needs reflectionPass 'mirror' (the default): three's reflector() has no stand-ins of its own`);
    return this.thinGrids ? 'auto' : null;
  }
  set reflectionGrids(value: 'auto' | null) {
    if (this.reflectors) throw new RangeError(`${OWNER}: reflectionGrids needs reflectionPass 'mirror' (the default): three's reflector() has no stand-ins of its own`);
    const on = checkReflectionGrids(OWNER, value);
    if (on === this.thinGrids) return;
    this.thinGrids = on;
    if (!on) this.mirror?.releaseGridStandIns();
    // what the mirror draws changed: 'onChange' draws it again
    this.invalidate();
  }

  /**
   * What the water refracts: 'reuse' (the default) the copy of the opaque pass drawn before it;
   * 'separate' the scene beyond the plane drawn into a target of its own (the paper's method).
   */
  get refraction(): RefractionMode {
    return this.refractionMode;
  }
  set refraction(mode: RefractionMode) {
    const next = checkChoice(OWNER, 'refraction', mode, ['separate', 'reuse'] as const);
    if (next === this.refractionMode) return;
    this.refractionMode = next;
    this.useRefraction(next);
  }

  /**
   * 'planar' (the paper's): the scene is drawn again from the mirrored camera. 'screenSpace': the
   * reflection is found in the opaque pass's image by a ray march against its depth (the WebGL
   * water's chunk, translated) — no second drawing of the scene — and the sky is reflected where
   * it finds nothing on screen. Frames it cannot serve draw the planar pass: the camera below the
   * water, a sky the shader cannot draw, a transparent object on the camera's side, a
   * logarithmic or reversed depth buffer (`lastFrame.screenSpaceReflection` says which ran).
   */
  get reflectionMethod(): ReflectionMethod {
    return this.material.screenSpaceReflection ? 'screenSpace' : 'planar';
  }
  set reflectionMethod(method: ReflectionMethod) {
    this.material.screenSpaceReflection = checkChoice(OWNER, 'reflectionMethod', method, ['planar', 'screenSpace'] as const) === 'screenSpace';
  }

  /**
   * When the reflection is drawn: 'always' (the default) every frame; 'onChange' only when the
   * camera, the drawing buffer or anything the scene shows changed (SceneSignature, as the WebGL
   * pass), or after invalidate() — the ripples' clock alone never needs a new image. The copies of
   * the opaque pass ('reuse', the screen-space reflection) are kept likewise, while nothing they
   * show nor the renderer's settings for them changed (lastFrame.opaqueCopyKept). Values it cannot
   * see (a node material's own TSL uniforms among them) need invalidate().
   */
  get reflectionUpdate(): ReflectionUpdate {
    return this.updateMode;
  }
  set reflectionUpdate(update: ReflectionUpdate) {
    this.updateMode = checkChoice(OWNER, 'reflectionUpdate', update, ['always', 'onChange'] as const);
    this.invalidate();
  }

  /** With the default pass policy: whether passes that add nothing are skipped. */
  get skipEmptyPasses(): boolean {
    return this.passPolicy instanceof ScenePassPolicy ? this.passPolicy.skipEmptyPasses : false;
  }
  set skipEmptyPasses(skip: boolean) {
    if (typeof skip !== 'boolean') throw new TypeError(`${OWNER}: skipEmptyPasses must be a boolean, got ${String(skip)}`);
    if (!(this.passPolicy instanceof ScenePassPolicy)) throw new TypeError(`${OWNER}: skipEmptyPasses belongs to the default pass policy; this one was replaced`);
    this.passPolicy.skipEmptyPasses = skip;
  }

  /** How the passes keep only the camera's side: always the oblique near plane here ('clipPlane' needs clipping planes WebGPURenderer lacks). */
  get clipMode(): 'oblique' {
    return 'oblique';
  }
  set clipMode(mode: 'oblique') {
    if (checkChoice(OWNER, 'clipMode', mode, ['oblique', 'clipPlane'] as const) !== 'oblique') throw new RangeError(`${OWNER}: ${NOT_ON_WEBGPU[0]![2]}`);
  }

  /**
   * This frame's pass decision (the policy asked once per animation frame and camera, by whichever
   * pass runs first; three runs the passes once a frame too), with the uniforms that follow from it: the reflection's and the refraction's
   * sources, and the sky a skipped reflection shades instead (the environment's, or a plain
   * background colour).
   */
  private decide(frame: NodeFrame): PassDecision {
    const { renderer, scene, camera, frameId } = frame as unknown as { renderer: Renderer; scene: Scene; camera: Camera; frameId: number };
    const decided = this.decidedFor;
    if (decided.frame === frameId && decided.camera === camera.id) return this.decision;
    decided.frame = frameId;
    decided.camera = camera.id;
    surfacePlane(this.surface.matrixWorld, this.framePlane, this.planeFrame);
    const geometry = this.surface.geometry;
    if (!geometry.boundingBox) geometry.computeBoundingBox();
    this.surfaceBounds.copy(geometry.boundingBox!).applyMatrix4(this.surface.matrixWorld);
    const query = this.query;
    query.scene = scene;
    query.camera = camera;
    query.cameraInFront = this.framePlane.distanceToPoint(_eye.setFromMatrixPosition(camera.matrixWorld)) >= 0;
    const skyInScene = this.skyIn(scene);
    query.skyIsAnalytic = skyInScene || isAnalyticBackground(scene.background);
    query.opaqueCopyInUse = this.refractionMode === 'reuse' || this.material.screenSpaceReflection;
    this.decision.transparentNear = this.decision.transparentBeyond = undefined;
    try {
      this.passPolicy.decide(query, this.decision);
    } finally {
      query.scene = null as unknown as Scene;
      query.camera = null as unknown as Camera;
    }
    const uniforms = this.material.uniforms;
    const reflect = this.decision.reflection;
    // the screen-space reflection where the frame allows it (as the WebGL water decides), else the mirror
    const depthPlain = !renderer.logarithmicDepthBuffer && renderer.reversedDepthBuffer !== true;
    const onScreen = reflect && this.material.screenSpaceReflection && query.cameraInFront && query.skyIsAnalytic && this.decision.transparentNear !== true && depthPlain;
    uniforms.reflectionSource.value = onScreen ? 2 : reflect ? 1 : 0;
    this.lastFrame.screenSpaceReflection = onScreen;
    // 'reuse' where the copy of the opaque pass serves; else this frame draws the separate pass
    // (a target of the app's: three's own frame-buffer target for the canvas copies well)
    const current = renderer.getRenderTarget() as { isPostProcessingRenderTarget?: boolean } | null;
    const fallbackTarget = (renderer.backend as { isWebGLBackend?: boolean }).isWebGLBackend === true && current !== null && current.isPostProcessingRenderTarget !== true;
    const reuse = this.refractionMode === 'reuse' && this.decision.transparentBeyond !== true && !fallbackTarget;
    const refracting = this.decision.refraction;
    uniforms.refractionSource.value = refracting ? 1 : 0;
    uniforms.refractionFromPass.value = refracting && !reuse ? 1 : 0;
    const flat = !skyInScene && scene.background !== null && (scene.background as Color).isColor === true;
    uniforms.skyFlat.value = flat ? 1 : 0;
    if (flat) uniforms.skyFlatColor.value.copy(scene.background as Color);
    // the absorption's path from above, and the soft shoreline's water depth, end at the depth of
    // what the refraction shows (none to be had from a logarithmic or reversed depth buffer: the
    // constant opacity and a hard line there, as on WebGL)
    const depthBound = (this.material.absorbs || this.material.softensShore) && refracting && query.cameraInFront && depthPlain;
    uniforms.behindDepthBound.value = depthBound ? 1 : 0;
    this.lastFrame.absorbed = this.material.absorbs && (depthBound || !query.cameraInFront);
    this.lastFrame.softShore = this.material.softensShore && depthBound;
    this.lastFrame.reflection = reflect;
    this.lastFrame.refraction = refracting && !reuse;
    this.lastFrame.reusedOpaque = refracting && reuse;
    this.lastFrame.reflectionDrawn = false;
    this.lastFrame.reflectionDrawCalls = this.lastFrame.reflectionCulled = this.lastFrame.reflectionTexels = 0;
    this.lastFrame.reflectionShared = false;
    return this.decision;
  }

  /** Whether the environment's sky is drawn in this scene. */
  private skyIn(scene: Scene): boolean {
    for (let object: Object3D | null = this.environment.sky; object; object = object.parent) if (object === scene) return true;
    return false;
  }

  /** With reflectionUpdate 'onChange': the next frame draws the reflection anew (for a change it cannot see). */
  invalidate(): void {
    this.drawnFor.camera = -1;
    this.opaqueView.reset();
  }

  /**
   * Whether this render samples the copies of the opaque pass taken in an earlier one: with
   * 'onChange', where nothing they show changed (UnchangedView, as the WebGL water decides; written
   * every render, so the next compares with this one). Each copy asks; decided once per render.
   */
  private keepsOpaqueCopy(frame: NodeFrame): boolean {
    // (inside a water pass: that pass's own render, which copies as three would)
    if (waterPasses.inside()) return false;
    const { renderer, scene, camera, renderId } = frame as unknown as { renderer: Renderer; scene: Scene; camera: Camera; renderId: number };
    const decided = this.copiesFor;
    if (decided.frame === frame && decided.render === renderId && decided.camera === camera.id) return decided.kept;
    decided.frame = frame;
    decided.render = renderId;
    decided.camera = camera.id;
    let kept = false;
    if (this.updateMode === 'onChange') kept = !this.opaqueView.changed(renderer, scene, camera, this.worldPlane(), viewRectangle(renderer, _view), this.drawnAfterCopy);
    else this.opaqueView.reset();
    // a change makes every copy taken before it stale
    if (!kept) this.material.copyGeneration++;
    decided.kept = kept;
    return kept;
  }

  /**
   * Whether this render draws the reflection anew, for the pass on the `above` side: the camera is
   * on that side, the pass policy wants a reflection, and with 'onChange' the image would differ
   * (`region`: the part of the target it would draw, or null). Notes it in lastFrame.
   */
  private reflectionWanted(frame: NodeFrame, above: boolean, region: Vector4 | null, hasImage: boolean): boolean {
    const decision = this.decide(frame);
    if (!decision.reflection || this.lastFrame.screenSpaceReflection || this.query.cameraInFront !== above) return false;
    const { renderer, scene, camera } = frame as unknown as { renderer: Renderer; scene: Scene; camera: Camera };
    viewSize(renderer, 1, _size);
    const drawn = this.drawnFor;
    if (this.updateMode === 'onChange') {
      // the signature is written every frame, so the next frame compares with this one
      const changed = this.signature.changed(scene, camera, this.framePlane, isWaterSurface);
      const same = drawn.camera === camera.id && drawn.above === above && drawn.width === _size.x && drawn.height === _size.y && (region === null || drawn.region.equals(region));
      if (!changed && hasImage && same) return false;
    } else {
      this.signature.reset();
    }
    drawn.camera = camera.id;
    drawn.above = above;
    drawn.width = _size.x;
    drawn.height = _size.y;
    if (region) drawn.region.copy(region);
    this.lastFrame.reflectionDrawn = true;
    return true;
  }

  /** three's reflector draws in its updateBefore: here only when reflectionWanted says so. */
  private gateReflection(node: ReflectorNode, above: boolean): void {
    const base = node.reflector as unknown as { updateBefore(frame: NodeFrame): unknown; hasOutput: boolean };
    const draw = base.updateBefore.bind(base);
    base.updateBefore = (frame: NodeFrame): unknown => {
      if (waterPasses.inside()) return undefined;
      if (!this.reflectionWanted(frame, above, null, base.hasOutput)) return undefined;
      waterPasses.enter();
      try {
        return draw(frame);
      } finally {
        waterPasses.leave();
      }
    };
  }

  /** Shoal's own mirrored reflection, reading the water's plane, scale, bias, layers and policies as it draws. */
  private createMirror(): MirrorReflectionNode {
    const water = this;
    let drawnOnce = false;
    const mirror: MirrorReflectionNode = new MirrorReflectionNode({
      // the plane from this frame's world matrix (the pass may run before the surface's onBeforeRender)
      get plane() {
        surfacePlane(water.surface.matrixWorld, water.framePlane, water.planeFrame);
        return water.framePlane;
      },
      get resolutionScale() {
        return water.reflectionScale;
      },
      get clipBias() {
        return water.bias;
      },
      layers: this.mirrorLayers,
      get thinGrids() {
        return water.thinGrids;
      },
      get keepsDepth() {
        return water.material.absorbs;
      },
      reflected: (scene, camera) => coplanarWaters.servedSurfaces(this, scene, camera, this.served),
      ignores: (object) => this.query.ignores(object),
      hideInPlane: (scene) => coplanarWaters.hide(this, scene),
      showInPlane: () => coplanarWaters.show(),
      wanted: (frame, cameraInFront, region) => {
        // a coplanar water alike may have drawn this render's mirror already: its image serves
        const decision = this.decide(frame);
        const { renderer, camera } = frame as unknown as { renderer: Renderer; camera: Camera };
        if (decision.reflection && !this.lastFrame.screenSpaceReflection && this.query.cameraInFront === cameraInFront) {
          const shared = coplanarWaters.find(renderer, this, camera);
          if (shared) {
            this.lastFrame.reflectionShared = true;
            return shared;
          }
        }
        const wanted = this.reflectionWanted(frame, cameraInFront, mirror.tightFrustum ? region : null, drawnOnce);
        drawnOnce ||= wanted;
        return wanted;
      },
      reported: (report, renderer, camera, drawn) => {
        const last = this.lastFrame;
        last.reflectionDrawCalls = report.drawCalls;
        last.reflectionCulled = report.culled;
        last.reflectionTexels = report.texels;
        coplanarWaters.publish(renderer, this.coplanarRef, camera, drawn);
      },
    });
    return mirror;
  }

  /**
   * The refraction's graph: the separate pass always (with 'reuse' it serves the frames the copy
   * of the opaque pass cannot: a transparent object beyond the surface, which three draws after the
   * water; a render target on the WebGL2 fallback, whose copy three r187 leaves empty), the copy
   * too with 'reuse'. The pass draws only in the frames that sample it.
   */
  private useRefraction(mode: RefractionMode): void {
    if (!this.refractionNode) {
      const water = this;
      this.refractionNode = new RefractionNode({
        // the plane from this frame's world matrix (the pass may run before the surface's onBeforeRender)
        get plane() {
          surfacePlane(water.surface.matrixWorld, water.framePlane, water.planeFrame);
          return water.framePlane;
        },
        get waterColor() {
          return water.material.uniforms.waterColor.value;
        },
        get sky() {
          return water.environment.sky;
        },
        get resolutionScale() {
          return water.reflectionScale;
        },
        get clipBias() {
          return water.bias;
        },
        needed: (frame) => {
          this.decide(frame);
          return this.lastFrame.refraction;
        },
        get needsDepth() {
          return water.material.absorbs || water.material.softensShore;
        },
        ignores: (object) => this.query.ignores(object),
        hideInPlane: (scene) => coplanarWaters.hide(this, scene),
        showInPlane: () => coplanarWaters.show(),
      });
    }
    const node = this.refractionNode;
    // (a switch of refraction after the first compose hands over the straight lookup again, not the rippled one)
    this.refractionStraightUV ??= node.uvNode;
    this.material.setRefraction({ uvNode: this.refractionStraightUV, sample: (uv) => {
      node.uvNode = uv as never;
      return node;
    }, depthAt: (uv) => node.drawnDepth.sample(uv as never), colorAt: (uv) => node.drawnColor.sample(uv as never), projectionInverse: node.projectionInverse }, mode === 'reuse');
  }

  /** Height of the water plane's origin in world space (as the WebGL WaterSystem's); setting it sets position.y. */
  get level(): number {
    this.updateWorldMatrix(true, false);
    return this.matrixWorld.elements[13]!;
  }
  set level(y: number) {
    this.position.y = checkNumber(OWNER, 'level', y, { min: -1e7, max: 1e7 });
  }

  /** Advances the ripples by `deltaSeconds` (their clock runs round ripplePeriod). */
  update(deltaSeconds: number): void {
    checkNumber(OWNER, 'update(deltaSeconds)', deltaSeconds, { min: 0, max: 1e6 });
    const uniforms = this.material.uniforms;
    uniforms.time.value = (uniforms.time.value + deltaSeconds) % uniforms.ripplePeriod.value;
  }

  /** Frees every GPU resource this system created (its reflection's targets, geometry and material). */
  override dispose(): void {
    coplanarWaters.remove(this.coplanarRef);
    this.mirror?.dispose();
    this.reflectors?.above.dispose();
    this.reflectors?.below.dispose();
    for (const placeholder of this.placeholders) placeholder.dispose();
    this.refractionNode?.dispose();
    this.surface.geometry.dispose();
    this.underwater.dispose();
    this.material.dispose();
    this.removeFromParent();
  }

  /**
   * Before the underwater view's triangle is drawn: with the eye under the water, it draws the
   * copy of the opaque pass back absorbed (three copies there, and the surface refracts the same
   * copy); otherwise, inside a water pass, or where the copy cannot be had (a logarithmic or
   * reversed depth buffer, an app's target on the WebGL2 fallback), nothing.
   */
  private beforeUnderwaterRender(renderer: Renderer, scene: Scene, camera: Camera): void {
    checkRendererKind(renderer, true);
    this.underwater.skip();
    if (waterPasses.inside() || scene.overrideMaterial) return;
    if (renderer.logarithmicDepthBuffer || renderer.reversedDepthBuffer === true) return;
    const current = renderer.getRenderTarget() as { isPostProcessingRenderTarget?: boolean } | null;
    if ((renderer.backend as { isWebGLBackend?: boolean }).isWebGLBackend === true && current !== null && current.isPostProcessingRenderTarget !== true) return;
    this.underwater.prepare(camera, this.worldPlane(), renderer.coordinateSystem === WebGPUCoordinateSystem);
    this.lastFrame.underwater = true;
  }

  /**
   * Decides, with each render's camera and before three gathers what it draws, whether the
   * underwater view's triangle is shown (so an eye above the water never builds its pipeline),
   * and clears lastFrame.underwater outside the water's passes: shown where the water absorbs,
   * the render is the frame's own (no water pass, no override material) and the eye is in this
   * water — below its plane and within its square.
   */
  private decideUnderwater(camera: Camera): boolean {
    if (waterPasses.inside()) return false;
    // (each render of the scene outside the water's passes, an override render too, is a "last
    // render" of the water, as on WebGL, whose surface says so)
    this.lastFrame.underwater = false;
    this.lastFrame.opaqueCopyKept = false;
    this.material.opaqueCopyKeptNow = this.material.opaqueCopyTakenNow = false;
    let root: Object3D = this;
    while (root.parent !== null) root = root.parent;
    if ((root as Partial<Scene>).overrideMaterial) return false;
    if (!this.material.absorbs || !this.material.visible) return false;
    _eye.setFromMatrixPosition(camera.matrixWorld);
    return this.worldPlane().distanceToPoint(_eye) < 0 && withinSquare(this.surface.matrixWorld, this.size, _eye);
  }

  private beforeSurfaceRender(renderer: Renderer, camera: Camera): void {
    checkRendererKind(renderer, true);
    // each draw of the surface outside the passes decides anew (its passes run after this): the
    // same camera may move between two renders of one animation frame
    if (!waterPasses.inside()) this.decidedFor.frame = -1;
    const uniforms = this.material.uniforms;
    placeSurface(this.surface.matrixWorld, camera, uniforms.rippleScale.value, this.plane, uniforms.shoalPlaneFrame.value as Matrix3, uniforms.eyeOffset.value, uniforms.rippleOrigin.value);
    const orthographic = (camera as { isOrthographicCamera?: boolean }).isOrthographicCamera === true;
    uniforms.orthographic.value = orthographic ? 1 : 0;
    const m = camera.matrixWorld.elements;
    uniforms.viewDirection.value.set(m[8]!, m[9]!, m[10]!).normalize();
    // the lookups are in the view's coordinates (its part of a split screen, or of an app's target)
    viewSize(renderer, 1, _size);
    const [width, height] = [_size.x, _size.y];
    const refractionScale = this.lastFrame.refraction ? this.reflectionScale : 1;
    uniforms.refractionTexel.value.set(1 / Math.max(1, Math.round(width * refractionScale)), 1 / Math.max(1, Math.round(height * refractionScale)));
    uniforms.behindGathers.value = this.lastFrame.refraction && refractionScale < 1 ? 1 : 0;
    uniforms.behindClipped.value = this.lastFrame.refraction ? 1 : 0;
    // a depth sample to NDC z: WebGPU's clip depth is [0, 1], OpenGL's (the WebGL2 fallback) [−1, 1]
    const zeroToOne = renderer.coordinateSystem === WebGPUCoordinateSystem;
    uniforms.behindNdcFromDepth.value.set(zeroToOne ? 1 : 2, zeroToOne ? 0 : -1);
    uniforms.cameraProjectionInverse.value.copy(camera.projectionMatrix).invert();
    if (this.material.screenSpaceReflection) {
      uniforms.screenTexel.value.set(1 / width, 1 / height);
      uniforms.screenNdcFromDepth.value.set(zeroToOne ? 1 : 2, zeroToOne ? 0 : -1);
      const far = (camera as Camera & { far?: number }).far;
      uniforms.screenRayReach.value = typeof far === 'number' && far > 0 ? far : 1e4;
    }
    uniforms.reflectionTexel.value.set(1 / Math.max(1, Math.round(width * this.reflectionScale)), 1 / Math.max(1, Math.round(height * this.reflectionScale)));
  }
}
