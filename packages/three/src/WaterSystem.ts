import { Box3, Color, Frustum, Matrix3, Matrix4, Mesh, type Layers, Object3D, Plane, PlaneGeometry, Vector2, Vector3, Vector4, type Camera, type Scene, type WebGLRenderer, type WebGLRenderTarget } from 'three';
import { checkChoice, checkNumber } from './options.js';
import { isDrawnIn } from './drawnIn.js';
import { OpaqueCopy } from './passes/OpaqueCopy.js';
import { UnchangedView } from './passes/UnchangedView.js';
import { beginPass, endPass, insidePasses } from './passes/passGuard.js';
import { isAnalyticBackground, ScenePassPolicy, type PassDecision, type PassPolicy, type PassQuery } from './passes/PassPolicy.js';
import { ReflectionPass, type ClipMode, type ReflectedSurface, type ReflectionUpdate } from './passes/ReflectionPass.js';
import { reflectionShare, type ReflectionSharer } from './passes/ReflectionShare.js';
import { RefractionPass } from './passes/RefractionPass.js';
import { RendererState } from './passes/RendererState.js';
import { UnderwaterPass, type UnderwaterInputs } from './passes/UnderwaterPass.js';
import { viewTargetSize } from './passes/renderTargetSize.js';
import { placeSurface, surfaceCorners, surfacePlane, withinSquare } from './surfacePlane.js';
import type { WaterEnvironment } from './WaterEnvironment.js';
import { WaterMaterial } from './WaterMaterial.js';
import { checkReflectionGrids, resolveWaterSystemOptions, type ReflectionMethod, type RefractionMode, type WaterSystemOptions } from './waterSystemOptions.js';
import { checkRendererKind } from './rendererCheck.js';

export type { ClipMode, ReflectionUpdate } from './passes/ReflectionPass.js';
export type { ReflectionMethod, RefractionMode, WaterSystemOptions } from './waterSystemOptions.js';

const OWNER = 'WaterSystem';
const _eye = new Vector3();
const _frame = new Matrix3();
const _frustum = new Frustum();
const _viewProjection = new Matrix4();
const _bounds = new Box3();
const _underwaterPlane = new Plane();

/**
 * A water surface that renders its own reflection and refraction: add it to a scene and render as
 * usual. When the surface is drawn, its onBeforeRender runs the passes the frame needs (decided
 * by `passPolicy`): the {@link ReflectionPass} (the scene mirrored in the water's plane) and,
 * for what lies beyond the surface, the {@link RefractionPass} ('separate') or the
 * {@link OpaqueCopy} of what was drawn before the water ('reuse'). The surface's material,
 * {@link WaterMaterial}, shades with the one composite every engine calls (shoal_waterShade).
 */
export class WaterSystem extends Object3D implements ReflectionSharer {
  readonly material: WaterMaterial;
  readonly surface: Mesh<PlaneGeometry, WaterMaterial>;
  readonly reflection: ReflectionPass;
  readonly refractionPass: RefractionPass;
  readonly opaqueCopy = new OpaqueCopy();
  readonly size: number;
  resolutionScale: number;
  refraction: RefractionMode;
  /** Decides which passes each frame needs; replace it to decide otherwise. */
  passPolicy: PassPolicy;
  /** The measured profile quality 'auto' chose, or null. */
  readonly qualityProfile: string | null;
  /**
   * What the last render of the water did (for tests, benchmarks and debugging; a frame that
   * renders the scene more than once, as three's transmission pre-pass does, reports its last):
   * whether it needed a reflection (`reflection`: by the pass, or found on screen) and which
   * refraction source it used; whether the reflection pass drew anew (with reflectionUpdate
   * 'onChange' it may keep its image), with how many draw calls over how many texels of its target
   * (the visible water's region), and how many objects each pass left out itself as wholly beyond
   * the plane; and whether the reflection was found in the opaque pass's image instead
   * (`screenSpaceReflection`: reflectionMethod 'screenSpace', no pass drawn), or sampled from a
   * coplanar water's pass drawn earlier in the same frame (`reflectionShared`: none of its own);
   * and whether the material's absorption had its path this frame (`absorbed`: from below always
   * — and there what the mirror shows is absorbed over its own distance where its depth could be
   * had, not from a logarithmic or reversed depth buffer — and
   * from above where the refraction's depth could be had — not from a logarithmic or reversed
   * depth buffer, nor from headless-gl's canvas); and whether the material's 'traced' lookups had
   * the depths they follow the rays to (`traced`: from above, the reflection pass's and the
   * refraction's; not with the screen-space reflection, which marches the flat mirror ray; where
   * not, the lookups were the paper's offsets; from below, for a perspective camera and a water
   * not wholly opaque, the depth of what stands above the water, the opaque copy's or the
   * separate refraction's, which Snell's window's bent ray is marched to); and whether the
   * material's soft shoreline had the depth it fades by (`softShore`: from above, where the refraction's depth could be had); and
   * whether what the eye under the water meets directly was absorbed through the water
   * (`underwater`: with absorption, the eye in this water — below its plane, within its square —
   * where the opaque pass's colour and depth could be copied: not from a multisampled target, a
   * logarithmic or reversed depth buffer, a canvas with a custom tone mapping, nor headless-gl's
   * canvas; not in a render with scene.overrideMaterial); and whether, with reflectionUpdate
   * 'onChange', the copy of the opaque pass the surface sampled was one taken in an earlier frame
   * (`opaqueCopyKept`: nothing it shows, nor the renderer's settings for it, had changed since).
   */
  readonly lastFrame = { reflection: false, refraction: false, reusedOpaque: false, reflectionDrawn: false, reflectionDrawCalls: 0, reflectionCulled: 0, refractionCulled: 0, reflectionTexels: 0, screenSpaceReflection: false, reflectionShared: false, absorbed: false, traced: false, softShore: false, underwater: false, opaqueCopyKept: false };

  private readonly state = new RendererState();
  /** What the eye under the water meets directly, absorbed (drawn just before the surface). */
  private readonly underwater = new UnderwaterPass();
  /** Whether the underwater view's triangle is shown (its `visible`, which also needs absorption). */
  private underwaterShown = true;
  /** The surface's and the view's visibility a pass hid (showSurface), to give back after it. */
  private hiddenForPasses: [boolean, boolean] | null = null;
  /** What the underwater pass absorbs with (one object, filled each frame it draws; the material's own uniform values). */
  private readonly underwaterInputs: UnderwaterInputs;
  /**
   * The renderer whose opaque pass the underwater pass copied in this render, before drawing over
   * it (the triangle draws just before the surface in every render while the water absorbs, so it
   * is this render's until the surface takes it).
   */
  private underwaterCopyFor: WebGLRenderer | null = null;
  /** With reflectionUpdate 'onChange': whether the view the opaque copy was taken of is unchanged (the copy is then kept). */
  private readonly opaqueView = new UnchangedView();
  /** What the opaque copy's view leaves out: this water's own parts, drawn after the copy is taken. */
  private readonly drawnAfterCopy = (object: Object3D): boolean => object === this.surface || object === this.underwater.mesh;
  private readonly plane = new Plane();
  private readonly surfaceBounds = new Box3();
  private readonly targetSize = new Vector2();
  /** The viewport being drawn, in pixels, measured before any pass (a pass's setRenderTarget changes three's). */
  private readonly frameViewport = new Vector4();
  private readonly decision: PassDecision = { inView: false, reflection: false, refraction: false };
  private readonly query: PassQuery;
  /** The surface's world corners and the ripples' reach, for the reflection's tightened frustum. */
  private readonly reflected: ReflectedSurface & { corners: Vector3[] } = { corners: [new Vector3(), new Vector3(), new Vector3(), new Vector3()], margin: 0 };
  private targetTypeChecked = false;
  /** The surfaces this water's reflection serves (its own, and coplanar waters' that share it). */
  private readonly servedSurfaces: ReflectedSurface[] = [];
  /** The other waters in this one's plane, hidden during its passes (they lie in the plane). */
  private readonly coplanarWaters: ReflectionSharer[] = [];
  /** The pass whose target this frame's reflection is sampled from: this water's, or a coplanar one's. */
  private reflectionSource: ReflectionPass;

  constructor(options: WaterSystemOptions = {}) {
    const o = resolveWaterSystemOptions(options);
    super();
    this.size = o.size;
    this.position.y = o.level;
    this.resolutionScale = o.resolutionScale;
    this.refraction = o.refraction;
    this.qualityProfile = o.qualityProfile;
    this.material = new WaterMaterial(o.material);
    this.underwaterInputs = { absorption: this.material.uniforms.absorption.value, waterColor: this.material.uniforms.waterColor.value, encoded: false, toneMapping: null };
    this.reflection = new ReflectionPass();
    this.reflection.clipMode = o.clipMode;
    this.reflection.clipBias = o.clipBias;
    this.reflection.update = o.reflectionUpdate;
    this.reflection.layers.mask = o.reflectionLayers;
    this.reflection.thinGrids = o.reflectionGrids;
    this.reflectionSource = this.reflection;
    this.material.screenSpaceReflection = o.reflectionMethod === 'screenSpace';
    this.refractionPass = new RefractionPass();
    this.refractionPass.clipBias = o.clipBias;
    const policy = new ScenePassPolicy();
    policy.skipEmptyPasses = o.skipEmptyPasses;
    this.passPolicy = policy;

    this.surface = new Mesh(new PlaneGeometry(this.size, this.size).rotateX(-Math.PI / 2), this.material);
    this.surface.name = 'ShoalWater.surface';
    // Drawn after the other opaque objects, so 'reuse' can copy what is behind it.
    this.surface.renderOrder = 1e6;
    // Other water systems leave this surface out of their pass decisions.
    this.surface.userData.shoalWater = true;
    this.surface.onBeforeRender = (renderer, scene, camera) => this.beforeSurfaceRender(renderer, scene, camera);
    // Drawn after the other opaque objects and just before the surface (added before it too, for a
    // renderer that does not sort), in every view (the eye under the water may see none of the
    // surface), while the water absorbs; hidden with it. It draws nothing itself (the pass draws
    // from its onBeforeRender), and is never picked.
    const triangle = this.underwater.mesh;
    triangle.renderOrder = this.surface.renderOrder - 0.5;
    triangle.layers = this.surface.layers;
    triangle.userData.shoalWater = true;
    triangle.raycast = () => {};
    Object.defineProperty(triangle, 'visible', { get: () => this.underwaterShown && this.material.absorbs, set: (visible: boolean) => { this.underwaterShown = visible; } });
    triangle.onBeforeRender = (renderer, scene, camera) => this.beforeUnderwaterRender(renderer, scene, camera);
    this.add(triangle);
    this.add(this.surface);
    reflectionShare.join(this);
    const environment = this.environment;
    this.query = {
      scene: null as unknown as Scene,
      camera: null as unknown as Camera,
      plane: this.plane,
      cameraInFront: true,
      surfaceBounds: this.surfaceBounds,
      ignores: (object) => object.userData.shoalWater === true || object === environment.sky,
      skyIsAnalytic: true,
    };
  }

  /** The sun and sky the water reflects and glints with (shared when one was given). */
  get environment(): WaterEnvironment {
    return this.material.environment;
  }

  /** The reflection's target (the mirrored view). */
  get reflectionTarget(): WebGLRenderTarget {
    return this.reflection.target;
  }

  /** The separate refraction pass's target. */
  get refractionTarget(): WebGLRenderTarget {
    return this.refractionPass.target;
  }

  get clipMode(): ClipMode {
    return this.reflection.clipMode;
  }
  set clipMode(mode: ClipMode) {
    this.reflection.clipMode = checkChoice(OWNER, 'clipMode', mode, ['oblique', 'clipPlane'] as const);
  }

  get clipBias(): number {
    return this.reflection.clipBias;
  }
  set clipBias(bias: number) {
    this.reflection.clipBias = this.refractionPass.clipBias = checkNumber(OWNER, 'clipBias', bias, { min: 0, max: 1e3 });
  }

  /**
   * 'always': the reflection is rendered every frame; 'onChange': only when what it shows changed,
   * and the copy of the opaque pass ('reuse', the screen-space reflection) is kept while the view
   * it was taken of is unchanged (lastFrame.opaqueCopyKept).
   */
  get reflectionUpdate(): ReflectionUpdate {
    return this.reflection.update;
  }
  set reflectionUpdate(update: ReflectionUpdate) {
    this.reflection.update = checkChoice(OWNER, 'reflectionUpdate', update, ['always', 'onChange'] as const);
  }

  /**
   * 'planar' (the paper's): the scene is drawn again from the mirrored camera. 'screenSpace': the
   * reflection is found in the opaque pass's image by a ray march against its depth — no second
   * drawing of the scene — and the sky is reflected where it finds nothing on screen. It needs what
   * 'reuse' refraction needs (see OpaqueCopy.canReuse), a depth buffer it can copy (neither
   * logarithmic nor reversed), an analytic sky and the camera above the water; frames without
   * them use the planar pass.
   */
  get reflectionMethod(): ReflectionMethod {
    return this.material.screenSpaceReflection ? 'screenSpace' : 'planar';
  }
  set reflectionMethod(method: ReflectionMethod) {
    this.material.screenSpaceReflection = checkChoice(OWNER, 'reflectionMethod', method, ['planar', 'screenSpace'] as const) === 'screenSpace';
  }

  /** The layers the reflection draws, with the camera's own (all by default): enable or disable layers on it. */
  get reflectionLayers(): Layers {
    return this.reflection.layers;
  }

  /** 'auto': users' large plane grids are drawn by coarser copies in the mirror from above (the option's doc); null: whole. */
  get reflectionGrids(): 'auto' | null {
    return this.reflection.thinGrids ? 'auto' : null;
  }
  set reflectionGrids(value: 'auto' | null) {
    this.reflection.thinGrids = checkReflectionGrids(OWNER, value);
  }

  /**
   * With reflectionUpdate 'onChange': the next frame renders the reflection anew and copies the
   * opaque pass again (for a change they cannot see).
   */
  invalidate(): void {
    this.reflection.invalidate();
    this.opaqueView.reset();
  }

  /** With the default pass policy: whether passes that add nothing are skipped. */
  get skipEmptyPasses(): boolean {
    return this.passPolicy instanceof ScenePassPolicy ? this.passPolicy.skipEmptyPasses : false;
  }
  set skipEmptyPasses(skip: boolean) {
    if (!(this.passPolicy instanceof ScenePassPolicy)) throw new TypeError('WaterSystem: skipEmptyPasses belongs to the default pass policy; this one was replaced');
    this.passPolicy.skipEmptyPasses = skip;
  }

  /** Height of the water plane's origin in world space. */
  get level(): number {
    this.updateWorldMatrix(true, false);
    return this.matrixWorld.elements[13]!;
  }

  /**
   * Advances the ripple clock by deltaSeconds (finite, ≥ 0). The clock is kept modulo the
   * ripple period in double precision, so the shader's float32 time never loses resolution.
   */
  update(deltaSeconds: number): void {
    checkNumber(OWNER, 'update(deltaSeconds)', deltaSeconds, { min: 0, max: 1e6 });
    const uniforms = this.material.uniforms;
    uniforms.time.value = (uniforms.time.value + deltaSeconds) % uniforms.ripplePeriod.value;
  }

  /** Frees every GPU resource this system created. */
  override dispose(): void {
    reflectionShare.withdraw(this);
    this.reflection.dispose();
    this.refractionPass.dispose();
    this.opaqueCopy.dispose();
    this.underwater.dispose();
    this.surface.geometry.dispose();
    this.material.dispose();
    this.removeFromParent();
  }

  private beforeSurfaceRender(renderer: WebGLRenderer, scene: Scene, camera: Camera): void {
    checkRendererKind(renderer, false);
    this.placeForCamera(camera);
    const skyInScene = this.skyInScene(scene);
    this.describeSky(scene, skyInScene);
    if (insidePasses(renderer)) return; // inside a water pass (this one's or another's): draw with what we have
    const copiedUnderwater = this.underwaterCopyFor === renderer && this.material.absorbs;
    this.underwaterCopyFor = null;
    const decision = this.decide(scene, camera, skyInScene);
    const last = this.lastFrame;
    last.reflectionDrawn = false;
    if (!copiedUnderwater) last.underwater = false;
    last.opaqueCopyKept = false;
    last.reflectionDrawCalls = last.reflectionCulled = last.refractionCulled = last.reflectionTexels = 0;
    if (!decision.inView) {
      last.reflection = last.refraction = last.reusedOpaque = last.screenSpaceReflection = last.absorbed = last.traced = last.softShore = false;
      return;
    }
    const current = renderer.getRenderTarget();
    renderer.getCurrentViewport(this.frameViewport);
    const inFront = this.query.cameraInFront;
    // with 'onChange', the copy of the opaque pass this water holds is kept while nothing it shows changed (written every frame)
    const unchanged = this.reflection.update === 'onChange' ? !this.opaqueView.changed(renderer, scene, camera, this.plane, this.frameViewport, this.drawnAfterCopy) : (this.opaqueView.reset(), false);
    const keepsColour = unchanged && !copiedUnderwater && this.opaqueCopy.texture !== null;
    const keepsDepth = keepsColour && this.opaqueCopy.depthTexture !== null;
    // the opaque pass's copy lacks transparent objects (three draws them after the water): where one
    // would show in it, this frame draws the pass that has it
    const reuse = decision.refraction && this.refraction === 'reuse' && OpaqueCopy.canReuse(renderer, current) && decision.transparentBeyond !== true;
    const separate = decision.refraction && !reuse;
    // the opaque pass's colour and depth, before any pass binds a target of its own
    const onScreen = decision.reflection && decision.transparentNear !== true && this.canFindReflectionOnScreen(renderer, current) && (keepsDepth || this.opaqueCopy.copyWithDepth(renderer, current, this.frameViewport));
    const planar = decision.reflection && !onScreen;
    // a coplanar water drawn earlier this frame may have rendered this reflection already (ReflectionShare)
    const shared = planar ? reflectionShare.find(renderer, camera, this.plane, this) : null;
    this.reflectionSource = shared ?? this.reflection;
    if ((planar && !shared) || separate) {
      const framesBefore = renderer.info.render.frame;
      this.checkTargetType(renderer);
      // measured before any pass binds a target of its own
      viewTargetSize(renderer, this.resolutionScale, this.targetSize);
      this.state.enterPasses(renderer);
      beginPass(renderer);
      // this water and every other in its plane lie in the plane: none shows in its passes
      reflectionShare.coplanarWith(this, this.reflectedSurface(), this.plane, scene, camera, this.coplanarWaters, this.servedSurfaces);
      this.showSurface(false);
      for (const water of this.coplanarWaters) water.showSurface(false);
      try {
        if (planar && !shared) {
          this.reflection.setSize(this.targetSize.x, this.targetSize.y);
          // the traced lookups follow the reflected ray to the depth the mirror drew, and from below the
          // absorption takes what it shows over its distance (decided without the eye's side, so
          // crossing the surface does not make the target anew)
          this.reflection.keepsDepth = (this.material.lookups === 'traced' || this.material.absorbs) && WaterSystem.depthReadable(renderer);
          // drawn once for every coplanar water alike that draws this frame: over all their regions
          this.reflection.render(renderer, scene, camera, this.plane, inFront, this.state, this.query.ignores, this.servedSurfaces);
          last.reflectionDrawn = this.reflection.last.drawn;
          last.reflectionDrawCalls = this.reflection.last.drawCalls;
          last.reflectionCulled = this.reflection.last.culled;
          last.reflectionTexels = last.reflectionDrawn ? this.reflection.last.region.z * this.reflection.last.region.w : 0;
        }
        if (separate) {
          this.refractionPass.setSize(this.targetSize.x, this.targetSize.y);
          // the absorption's path, and the traced refracted ray, end at the depth of what the pass draws
          this.refractionPass.keepsDepth = this.needsBehindDepth(renderer, camera);
          this.refractionPass.render(renderer, scene, camera, this.plane, inFront, this.material.uniforms.waterColor.value, this.environment.sky, this.state, this.query.ignores);
          last.refractionCulled = this.refractionPass.last.culled;
        }
      } finally {
        this.showSurface(true);
        for (const water of this.coplanarWaters) water.showSurface(true);
        endPass(renderer);
        this.state.leavePasses(renderer, camera);
      }
      // what coplanar waters published this frame stays this frame's across these passes' renders
      reflectionShare.carry(renderer, framesBefore, renderer.info.render.frame);
      if (planar && !shared) reflectionShare.publish(renderer, camera, this.plane, this, this.reflection);
    }
    // the absorption and the traced lookups need the depth of what the copy shows (where it cannot be had, the copy alone);
    // under the water, the underwater pass took the copy before it drew over the frame
    const needsDepth = this.needsBehindDepth(renderer, camera);
    if (copiedUnderwater) { /* kept: the frame now holds what that pass drew */ }
    else if (reuse && !onScreen && !(needsDepth ? keepsDepth : keepsColour) && !(needsDepth && this.opaqueCopy.copyWithDepth(renderer, current, this.frameViewport))) this.opaqueCopy.copy(renderer, current, this.frameViewport);
    else if (!reuse && !onScreen) this.opaqueCopy.release();
    last.opaqueCopyKept = (reuse || onScreen) && !copiedUnderwater && (onScreen || needsDepth ? keepsDepth : keepsColour);
    if (!separate) this.refractionPass.release();
    if (onScreen || shared) this.reflection.release();
    if (planar) this.reflectionSource.lookupMatrix(this.surface.matrixWorld, this.material.uniforms.shoalReflectionMatrix.value);
    this.bindSources(renderer, current, camera, planar, onScreen, reuse, separate);
    last.reflection = decision.reflection;
    last.refraction = separate;
    last.reusedOpaque = reuse;
    last.screenSpaceReflection = onScreen;
    last.reflectionShared = shared !== null;
  }

  /**
   * Before the underwater pass's triangle is drawn (after the opaque objects, before the surface):
   * with the eye under the water, the opaque pass's colour and depth are copied (the surface's
   * refraction samples the same copy), and the triangle draws them back absorbed; otherwise it
   * draws nothing.
   */
  private beforeUnderwaterRender(renderer: WebGLRenderer, scene: Scene, camera: Camera): void {
    checkRendererKind(renderer, false);
    // inside a water pass (this one's hides it; another's), or a render of the scene with one
    // material for all (a normal or depth pre-pass): nothing, and this render's copy stays the surface's
    if (insidePasses(renderer) || scene.overrideMaterial !== null) return;
    this.underwaterCopyFor = null;
    this.lastFrame.underwater = false;
    const current = renderer.getRenderTarget();
    if (!this.holdsEye(camera) || !WaterSystem.depthReadable(renderer) || !OpaqueCopy.canReuse(renderer, current)) return;
    renderer.getCurrentViewport(this.frameViewport);
    if (!this.opaqueCopy.copyWithDepth(renderer, current, this.frameViewport)) return;
    // the copy now holds this view's image: one kept for another camera's view ('onChange') is gone
    this.opaqueView.reset();
    this.underwaterCopyFor = renderer;
    const inputs = this.underwaterInputs;
    inputs.encoded = OpaqueCopy.isEncoded(renderer, current);
    inputs.toneMapping = OpaqueCopy.isToneMapped(renderer, current) ? renderer.toneMapping : null;
    this.underwater.draw(renderer, scene, camera, _underwaterPlane, this.opaqueCopy.texture!, this.opaqueCopy.depthTexture!, inputs);
    this.lastFrame.underwater = true;
  }

  /**
   * Whether the eye is in this water: below its plane, within its square (a water elsewhere,
   * above a camera beside it, is not the one it looks through); the plane is left in _underwaterPlane.
   */
  private holdsEye(camera: Camera): boolean {
    _eye.setFromMatrixPosition(camera.matrixWorld);
    return this.worldPlane(_underwaterPlane).distanceToPoint(_eye) < 0 && withinSquare(this.surface.matrixWorld, this.size, _eye);
  }

  /**
   * Whether this frame's refraction needs the depth of what it shows (from above: the absorption's
   * path, the traced refracted ray, the soft shoreline's water depth; from below: the traced ray
   * leaving through Snell's window, for a perspective camera): not from a logarithmic or reversed
   * depth buffer, which holds no depth the shader undoes (the constant opacity, the offset lookup
   * there).
   */
  private needsBehindDepth(renderer: WebGLRenderer, camera: Camera): boolean {
    if (!WaterSystem.depthReadable(renderer)) return false;
    if (this.query.cameraInFront) return this.material.absorbs || this.material.lookups === 'traced' || this.material.softensShore;
    // (an orthographic camera's image holds no direction to bend through the window, and an
    // opaque water transmits nothing through it: no march)
    return this.material.lookups === 'traced' && !(camera as Camera & { isOrthographicCamera?: boolean }).isOrthographicCamera && this.material.uniforms.waterOpacity.value < 1;
  }

  /** Whether this frame's reflection keeps its depth for the traced lookups (readable as the refraction's is). */
  private tracesWithDepth(renderer: WebGLRenderer): boolean {
    return this.material.lookups === 'traced' && this.query.cameraInFront && WaterSystem.depthReadable(renderer);
  }

  /** A logarithmic or reversed depth buffer holds no depth the shader undoes. */
  private static depthReadable(renderer: WebGLRenderer): boolean {
    const capabilities = renderer.capabilities as { logarithmicDepthBuffer: boolean; reversedDepthBuffer?: boolean };
    return !capabilities.logarithmicDepthBuffer && capabilities.reversedDepthBuffer !== true;
  }

  /**
   * Whether this frame's reflection may be found in the opaque pass's image: asked for, the eye
   * above the water (the march follows the mirror ray upward), the opaque pass copyable as 'reuse'
   * copies it, its depth stored plainly (a logarithmic or reversed buffer is not), and a sky the
   * shader can draw where the march finds nothing.
   */
  private canFindReflectionOnScreen(renderer: WebGLRenderer, current: WebGLRenderTarget | null): boolean {
    const capabilities = renderer.capabilities as { logarithmicDepthBuffer: boolean; reversedDepthBuffer?: boolean };
    return this.material.screenSpaceReflection && this.query.cameraInFront && this.query.skyIsAnalytic && OpaqueCopy.canReuse(renderer, current)
      && !capabilities.logarithmicDepthBuffer && capabilities.reversedDepthBuffer !== true;
  }

  /** Its plane in the world now (ReflectionSharer). */
  worldPlane(target: Plane): Plane {
    surfacePlane(this.surface.matrixWorld, target, _frame);
    return target;
  }

  /**
   * ReflectionSharer: a coplanar water's passes hide this one's surface (and its underwater view)
   * for their renders, then give back what they hid: a surface or view the app had hidden stays hidden.
   */
  showSurface(visible: boolean): void {
    if (!visible) {
      this.hiddenForPasses ??= [this.surface.visible, this.underwaterShown];
      this.surface.visible = this.underwaterShown = false;
    } else if (this.hiddenForPasses) {
      [this.surface.visible, this.underwaterShown] = this.hiddenForPasses;
      this.hiddenForPasses = null;
    }
  }

  /** What a water must have alike to sample this one's reflection target (ReflectionSharer). */
  shareKey(): string {
    const r = this.reflection;
    // (a traced water needs the pass's depth and its whole image: it shares only with another that
    // traces; an absorbing one needs the depth too, from below)
    return `${this.resolutionScale}|${r.clipMode}|${r.clipBias}|${r.layers.mask}|${r.tightFrustum}|${r.update}|${this.material.lookups}|${r.thinGrids}|${this.material.absorbs}`;
  }

  /** Whether it is drawn in `scene`: in it, and visible with every ancestor (ReflectionSharer). */
  drawsIn(scene: Scene): boolean {
    return isDrawnIn(this, scene);
  }

  /** Its surface, where `camera` sees it in `scene` (in it, visible, in the view), for a coplanar water's shared reflection (ReflectionSharer). */
  sharedSurface(scene: Scene, camera: Camera): ReflectedSurface | null {
    if (!this.drawsIn(scene)) return null;
    const geometry = this.surface.geometry;
    if (!geometry.boundingBox) geometry.computeBoundingBox();
    _viewProjection.multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse);
    if (!_frustum.setFromProjectionMatrix(_viewProjection).intersectsBox(_bounds.copy(geometry.boundingBox!).applyMatrix4(this.surface.matrixWorld))) return null;
    return this.reflectedSurface();
  }

  /** The surface's world corners, in order around it, and how far its ripples move a lookup. */
  private reflectedSurface(): ReflectedSurface {
    surfaceCorners(this.surface.matrixWorld, this.size, this.reflected.corners);
    // a traced lookup moves by the facets' tilt, not by rippleStrength: the whole target can be sampled
    this.reflected.margin = this.material.lookups === 'traced' ? 1 : this.material.uniforms.rippleStrength.value;
    return this.reflected;
  }

  /** The passes this frame needs (the plane was placed by placeForCamera). */
  private decide(scene: Scene, camera: Camera, skyInScene: boolean): PassDecision {
    const geometry = this.surface.geometry;
    if (!geometry.boundingBox) geometry.computeBoundingBox();
    this.surfaceBounds.copy(geometry.boundingBox!).applyMatrix4(this.surface.matrixWorld);
    const query = this.query;
    query.scene = scene;
    query.camera = camera;
    query.cameraInFront = this.plane.distanceToPoint(_eye.setFromMatrixPosition(camera.matrixWorld)) >= 0;
    query.skyIsAnalytic = skyInScene || isAnalyticBackground(scene.background);
    query.opaqueCopyInUse = this.refraction === 'reuse' || this.material.screenSpaceReflection;
    // a policy that does not look for transparent objects leaves these unset: none
    this.decision.transparentNear = this.decision.transparentBeyond = undefined;
    try {
      return this.passPolicy.decide(query, this.decision);
    } finally {
      query.scene = null as unknown as Scene; // hold no reference to the user's scene between frames
      query.camera = null as unknown as Camera;
    }
  }

  private bindSources(renderer: WebGLRenderer, current: WebGLRenderTarget | null, camera: Camera, planar: boolean, onScreen: boolean, reuse: boolean, separate: boolean): void {
    const uniforms = this.material.uniforms;
    // a copy of a tone-mapped canvas is undone in the shader (its curve a define, set while it is in use)
    const toneMapped = (reuse || onScreen) && OpaqueCopy.isToneMapped(renderer, current);
    uniforms.copyToneMapped.value = toneMapped ? 1 : 0;
    if (toneMapped) this.material.inverseToneMapping = renderer.toneMapping;
    uniforms.reflectionSource.value = onScreen ? (OpaqueCopy.isEncoded(renderer, current) ? 3 : 2) : planar ? 1 : 0;
    const mirror = this.reflectionSource;
    uniforms.reflectionMap.value = planar ? mirror.target.texture : null;
    if (planar) uniforms.reflectionTexel.value.set(1 / mirror.target.width, 1 / mirror.target.height);
    uniforms.cameraProjection.value.copy(camera.projectionMatrix);
    uniforms.screenColorMap.value = onScreen ? this.opaqueCopy.texture : null;
    uniforms.screenDepthMap.value = onScreen ? this.opaqueCopy.depthTexture : null;
    if (onScreen) {
      const size = this.opaqueCopy.size;
      uniforms.screenTexel.value.set(1 / size.x, 1 / size.y);
      const far = (camera as Camera & { far?: number }).far;
      uniforms.screenRayReach.value = typeof far === 'number' && far > 0 ? far : 1e4;
    }
    // the depth the absorption's path and the traced refracted ray end at: the copy's (drawn by
    // this camera, where it has one), or the separate pass's (drawn through its own, oblique, projection)
    const depth = !this.needsBehindDepth(renderer, camera) ? null : reuse ? this.opaqueCopy.depthTexture : separate ? this.refractionPass.target.depthTexture : null;
    uniforms.behindDepthMap.value = depth;
    uniforms.behindDepthBound.value = depth ? 1 : 0;
    // (the camera's projection inverted here: an app may write projectionMatrix without its inverse)
    if (depth && reuse) uniforms.behindProjectionInverse.value.copy(camera.projectionMatrix).invert();
    else if (depth) uniforms.behindProjectionInverse.value.copy(this.refractionPass.projectionInverse);
    this.lastFrame.absorbed = this.material.absorbs && (depth !== null || !this.query.cameraInFront);
    this.lastFrame.softShore = this.material.softensShore && depth !== null && this.query.cameraInFront;
    uniforms.behindGathers.value = separate && this.resolutionScale < 1 ? 1 : 0;
    uniforms.behindClipped.value = separate ? 1 : 0;
    // the traced reflection, and from below the absorbed one: the mirror's depth (a coplanar water's
    // shared pass has it only if that water traces or absorbs too)
    const absorbsMirror = this.material.absorbs && !this.query.cameraInFront && WaterSystem.depthReadable(renderer);
    const mirrorDepth = planar && (this.tracesWithDepth(renderer) || absorbsMirror) ? mirror.target.depthTexture : null;
    uniforms.reflectionDepthMap.value = mirrorDepth;
    uniforms.reflectionDepthBound.value = mirrorDepth ? 1 : 0;
    if (mirrorDepth) {
      // world offsets from the surface origin, as eyeOffset (formed here in double precision)
      const origin = this.surface.matrixWorld.elements;
      uniforms.reflectionUnproject.value.makeTranslation(-origin[12]!, -origin[13]!, -origin[14]!).multiply(mirror.depthUnproject);
      uniforms.reflectionDirections.value.copy(mirror.viewProjection);
    }
    // the copy's depth is the camera's own: a reflected ray the mirror cannot follow is marched
    // there — unless the mirror leaves out layers the camera draws (reflectionLayers), which the
    // copy would bring back
    const mirrorDraws = this.reflection.layers.mask & camera.layers.mask;
    uniforms.behindIsOpaque.value = depth && reuse && mirrorDraws === camera.layers.mask ? 1 : 0;
    const far = (camera as Camera & { far?: number }).far;
    uniforms.tracedRayReach.value = typeof far === 'number' && far > 0 ? far : 1e4;
    this.lastFrame.traced = this.material.lookups === 'traced' && (this.query.cameraInFront ? !onScreen && (!planar || mirrorDepth !== null) && (!(reuse || separate) || depth !== null) : depth !== null);
    if (reuse) {
      const size = this.opaqueCopy.size;
      uniforms.refractionMap.value = this.opaqueCopy.texture;
      uniforms.refractionSource.value = OpaqueCopy.isEncoded(renderer, current) ? 2 : 1;
      uniforms.refractionTexel.value.set(1 / size.x, 1 / size.y);
    } else if (separate) {
      uniforms.refractionMap.value = this.refractionPass.target.texture;
      uniforms.refractionSource.value = 1;
      uniforms.refractionTexel.value.set(1 / this.refractionPass.target.width, 1 / this.refractionPass.target.height);
    } else {
      uniforms.refractionMap.value = null;
      uniforms.refractionSource.value = 0;
    }
  }

  private checkTargetType(renderer: WebGLRenderer): void {
    if (this.targetTypeChecked) return;
    this.targetTypeChecked = true;
    const halfFloat = renderer.extensions.has('EXT_color_buffer_float') || renderer.extensions.has('EXT_color_buffer_half_float');
    if (!halfFloat) {
      this.reflection.useEightBit();
      this.refractionPass.useEightBit();
    }
  }

  /**
   * Per camera, in double precision: the camera relative to the surface origin, and that origin
   * in the plane's own axes reduced modulo the ripples' period (867 noise units repeat exactly,
   * see docs/stability.md), so the shader only ever sees small numbers, however far from the
   * world origin the water is.
   */
  private placeForCamera(camera: Camera): void {
    const uniforms = this.material.uniforms;
    placeSurface(this.surface.matrixWorld, camera, uniforms.rippleScale.value, this.plane, uniforms.shoalPlaneFrame.value, uniforms.eyeOffset.value, uniforms.rippleOrigin.value);
  }

  /** Whether the environment's sky is drawn in this scene. */
  private skyInScene(scene: Scene): boolean {
    let object: Object3D | null = this.environment.sky;
    while (object) {
      if (object === scene) return true;
      object = object.parent;
    }
    return false;
  }

  /** Reflected sky where nothing is rendered: the environment's sky, or a plain background colour. */
  private describeSky(scene: Scene, skyInScene: boolean): void {
    const uniforms = this.material.uniforms;
    const flat = !skyInScene && scene.background !== null && (scene.background as Color).isColor === true;
    uniforms.skyFlat.value = flat ? 1 : 0;
    if (flat) uniforms.skyFlatColor.value.copy(scene.background as Color);
  }
}

