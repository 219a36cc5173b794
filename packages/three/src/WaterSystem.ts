import {
  Box3,
  Color,
  FramebufferTexture,
  Frustum,
  Matrix4,
  HalfFloatType,
  LinearFilter,
  Mesh,
  NoToneMapping,
  Object3D,
  PlaneGeometry,
  Plane,
  SRGBColorSpace,
  type PerspectiveCamera,
  UnsignedByteType,
  Vector2,
  Vector3,
  WebGLRenderTarget,
  type Camera,
  type Scene,
  type WebGLRenderer,
} from 'three';
import { applyObliqueNearPlane, reflectCamera, waterClipPlane } from './mirrorCamera.js';
import { checkBoolean, checkChoice, checkKnownKeys, checkNumber, checkOptionsObject } from './options.js';
import { chooseQualityProfile } from './quality.js';
import { WaterMaterial, WATER_MATERIAL_DEFAULTS, type WaterMaterialOptions } from './WaterMaterial.js';

export type ClipMode = 'oblique' | 'clipPlane';
export type RefractionMode = 'separate' | 'reuse';

export interface WaterSystemOptions extends WaterMaterialOptions {
  /** Side of the square water plane in world units, > 0. Default 200. */
  size?: number;
  /** Height of the water plane (y), finite. Default 0. */
  level?: number;
  /** Reflection/refraction target size as a share of the drawing buffer, in (0, 1]. Default 0.5. */
  resolutionScale?: number;
  /** How the reflection keeps only what is above the water: 'oblique' near plane (default) or 'clipPlane'. */
  clipMode?: ClipMode;
  /** Offset of the clip plane into the clipped side, ≥ 0 world units: hides seams at the waterline. Default 0.01. */
  clipBias?: number;
  /**
   * 'separate' (the paper's method): the scene below the water is rendered again into its own
   * target. 'reuse': the opaque scene drawn before the water is copied and looked up instead —
   * no second scene pass (the default; see README for when it falls back to 'separate').
   */
  refraction?: RefractionMode;
  /** Skip passes that add nothing (no geometry on that side, or only sky). Default true. */
  skipEmptyPasses?: boolean;
  /**
   * 'auto' picks, from the configurations the benchmark measured (docs/bench), the cheapest whose
   * error against the ray-traced reference is within `errorBudget`; options given explicitly
   * still win. Default 'manual'.
   */
  quality?: 'manual' | 'auto';
  /** With quality 'auto': the largest acceptable error, 1 − SSIM on the water, in [0, 1]. Default 0.2. */
  errorBudget?: number;
}

const SYSTEM_DEFAULTS = {
  size: 200,
  level: 0,
  resolutionScale: 0.5,
  clipMode: 'oblique' as ClipMode,
  clipBias: 0.01,
  // measured by the benchmark: the same error against the reference, ~1.6× cheaper (docs/bench)
  refraction: 'reuse' as RefractionMode,
  skipEmptyPasses: true,
  quality: 'manual' as 'manual' | 'auto',
  errorBudget: 0.2,
};
const KNOWN = [...Object.keys(SYSTEM_DEFAULTS), ...Object.keys(WATER_MATERIAL_DEFAULTS)];
const OWNER = 'WaterSystem';

// Module-level temporaries: nothing is allocated per frame.
const _bufferSize = new Vector2();
const _box = new Box3();
const _frustum = new Frustum();
const _viewProjection = new Matrix4();
const _cameraPosition = new Vector3();
const _plane = new Plane();
const _clearColor = new Color();
/** Simplex noise repeats exactly over 867 units along each axis (3 · 289: the hash's ring). */
const NOISE_PERIOD = 867;
/** Counts the WaterSystem passes in progress, so a water surface never starts passes inside another's. */
let passDepth = 0;

/** What one traversal of the scene found: geometry above and below the plane, and a Shoal sky. */
interface SceneSurvey {
  up: boolean;
  down: boolean;
  sky: (Object3D & { skyUniforms?: SkyUniformsLike }) | null;
}
interface SkyUniformsLike {
  horizon: { value: Color };
  zenith: { value: Color };
  sunDirection: { value: Vector3 };
}
const _survey: SceneSurvey = { up: false, down: false, sky: null };
let _surveyLevel = 0;
/** The traversal callback, made once (a closure per frame would allocate). */
function surveyObject(object: Object3D): void {
  if (object.userData.shoalSky) {
    _survey.sky ??= object;
    return;
  }
  if (object.userData.shoalWater || (_survey.up && _survey.down)) return;
  const geometry = (object as Mesh).geometry;
  if (!geometry || !((object as Mesh).isMesh || (object as { isPoints?: boolean }).isPoints || (object as { isLine?: boolean }).isLine)) return;
  if (!geometry.boundingBox) geometry.computeBoundingBox();
  _box.copy(geometry.boundingBox!).applyMatrix4(object.matrixWorld);
  if (_box.max.y > _surveyLevel) _survey.up = true;
  if (_box.min.y < _surveyLevel) _survey.down = true;
}
/** One clip plane, and none: arrays made once and handed to renderer.clippingPlanes. */
const _clipPlanes: Plane[] = [];
const _noClipPlanes: Plane[] = [];
function clipWith(plane: Plane): Plane[] {
  _clipPlanes[0] = plane;
  _clipPlanes.length = 1;
  return _clipPlanes;
}
/** What the passes change on the renderer, saved and restored without allocating. */
const _saved = { xr: false, shadowAutoUpdate: true, autoReset: true, clippingPlanes: _noClipPlanes as Plane[] };

/**
 * A water surface that renders its own reflection and refraction: add it to a scene and render as
 * usual. When the surface is in view, its onBeforeRender renders the mirrored scene (and, in
 * 'separate' mode, the scene beyond the surface) into `reflectionTarget` / `refractionTarget`.
 */
export class WaterSystem extends Object3D {
  readonly isWaterSystem = true;
  readonly material: WaterMaterial;
  readonly surface: Mesh<PlaneGeometry, WaterMaterial>;
  readonly reflectionTarget: WebGLRenderTarget;
  readonly refractionTarget: WebGLRenderTarget;
  readonly size: number;
  resolutionScale: number;
  clipMode: ClipMode;
  clipBias: number;
  refraction: RefractionMode;
  skipEmptyPasses: boolean;
  /** The measured profile quality 'auto' chose, or null. */
  readonly qualityProfile: string | null;
  /** What the last frame did: which passes ran (for tests, benchmarks and debugging). */
  readonly lastFrame = { reflection: false, refraction: false, reusedOpaque: false };

  private readonly mirrors = new WeakMap<Camera, Camera>();
  private copyTexture: FramebufferTexture | null = null;
  private targetTypeChecked = false;
  private refractionTargetAllocated = false;

  constructor(options: WaterSystemOptions = {}) {
    const given = checkOptionsObject(OWNER, options);
    checkKnownKeys(OWNER, given, KNOWN);
    super();
    const quality = checkChoice(OWNER, 'quality', given.quality === undefined ? SYSTEM_DEFAULTS.quality : given.quality, ['manual', 'auto'] as const);
    const errorBudget = checkNumber(OWNER, 'errorBudget', given.errorBudget === undefined ? SYSTEM_DEFAULTS.errorBudget : given.errorBudget, { min: 0, max: 1 });
    const profile = quality === 'auto' ? chooseQualityProfile(errorBudget) : null;
    this.qualityProfile = profile?.name ?? null;
    // the chosen profile's options, under the ones given explicitly (the caller's object is not touched)
    const chosen: Record<string, unknown> = { ...(profile?.options ?? {}), ...given };
    const o = { ...SYSTEM_DEFAULTS, ...chosen };
    this.size = checkNumber(OWNER, 'size', o.size, { min: 0, minExclusive: true, max: 1e7 });
    this.position.y = checkNumber(OWNER, 'level', o.level, { min: -1e7, max: 1e7 });
    this.resolutionScale = checkNumber(OWNER, 'resolutionScale', o.resolutionScale, { min: 0, minExclusive: true, max: 1 });
    this.clipMode = checkChoice(OWNER, 'clipMode', o.clipMode, ['oblique', 'clipPlane'] as const);
    this.clipBias = checkNumber(OWNER, 'clipBias', o.clipBias, { min: 0, max: 1e3 });
    this.refraction = checkChoice(OWNER, 'refraction', o.refraction, ['separate', 'reuse'] as const);
    this.skipEmptyPasses = checkBoolean(OWNER, 'skipEmptyPasses', o.skipEmptyPasses);
    const materialOptions: WaterMaterialOptions = {};
    for (const key of Object.keys(WATER_MATERIAL_DEFAULTS) as Array<keyof WaterMaterialOptions>) {
      if (chosen[key] !== undefined) (materialOptions as Record<string, unknown>)[key] = chosen[key];
    }
    this.material = new WaterMaterial(materialOptions);

    // Half-float keeps the HDR range of a linear scene; the type is confirmed at the first frame.
    const targetOptions = { type: HalfFloatType, minFilter: LinearFilter, magFilter: LinearFilter, depthBuffer: true, generateMipmaps: false };
    this.reflectionTarget = new WebGLRenderTarget(1, 1, targetOptions);
    this.refractionTarget = new WebGLRenderTarget(1, 1, targetOptions);
    this.reflectionTarget.texture.name = 'ShoalWater.reflection';
    this.refractionTarget.texture.name = 'ShoalWater.refraction';

    this.surface = new Mesh(new PlaneGeometry(this.size, this.size).rotateX(-Math.PI / 2), this.material);
    this.surface.name = 'ShoalWater.surface';
    // Drawn after the other opaque objects, so 'reuse' can copy what is behind it.
    this.surface.renderOrder = 1e6;
    this.surface.userData.shoalWater = true;
    this.surface.onBeforeRender = (renderer, scene, camera) => this.renderPasses(renderer, scene, camera);
    this.add(this.surface);
  }

  /** Height of the water plane in world space. */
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

  /** Renders scene with camera: the same as renderer.render(scene, camera), for explicit pipelines. */
  render(renderer: WebGLRenderer, scene: Scene, camera: Camera): void {
    renderer.render(scene, camera);
  }

  /** Frees every GPU resource this system created. */
  override dispose(): void {
    this.reflectionTarget.dispose();
    this.refractionTarget.dispose();
    this.copyTexture?.dispose();
    this.copyTexture = null;
    this.surface.geometry.dispose();
    this.material.dispose();
    this.removeFromParent();
  }

  private renderPasses(renderer: WebGLRenderer, scene: Scene, camera: Camera): void {
    const uniforms = this.material.uniforms;
    const level = this.level;
    this.placeForCamera(camera);
    const survey = this.survey(scene, level);
    this.describeSky(scene, survey);
    if (passDepth > 0) return; // inside another surface's pass: draw with what we have
    if (!this.inView(camera)) {
      // three's culling tests a bounding sphere; the flat quad itself is not in view: nothing to do.
      this.lastFrame.reflection = this.lastFrame.refraction = this.lastFrame.reusedOpaque = false;
      return;
    }
    this.checkTargetType(renderer);

    _cameraPosition.setFromMatrixPosition(camera.matrixWorld);
    const above = _cameraPosition.y >= level;
    const near = !this.skipEmptyPasses || (above ? survey.up : survey.down);
    const far = !this.skipEmptyPasses || (above ? survey.down : survey.up);
    // The reflection of sky alone is shaded analytically when the sky is known (a Shoal sky or a
    // plain background colour); anything else is rendered.
    const skyIsAnalytic = survey.sky !== null || scene.background === null || (scene.background as Color).isColor === true;
    const reflect = near || !skyIsAnalytic;
    const current = renderer.getRenderTarget();
    const reuse = this.refraction === 'reuse' && this.canReuse(renderer, current);
    this.resizeTargets(renderer, current);

    passDepth++;
    const state = this.saveState(renderer);
    try {
      this.surface.visible = false;
      if (reflect) this.renderReflection(renderer, scene, camera, level, above);
      if (far && !reuse) this.renderRefraction(renderer, scene, camera, level, above, survey.sky);
    } finally {
      this.surface.visible = true;
      this.restoreState(renderer, state, current);
      passDepth--;
    }
    if (far && reuse) this.copyOpaque(renderer, current);
    this.releaseUnused(far && reuse, far && !reuse);

    uniforms.reflectionSource.value = reflect ? 1 : 0;
    uniforms.reflectionMap.value = reflect ? this.reflectionTarget.texture : null;
    uniforms.refractionSource.value = !far ? 0 : reuse ? (this.copyIsEncoded(renderer, current) ? 2 : 1) : 1;
    uniforms.refractionMap.value = !far ? null : reuse ? this.copyTexture : this.refractionTarget.texture;
    this.lastFrame.reflection = reflect;
    this.lastFrame.refraction = far && !reuse;
    this.lastFrame.reusedOpaque = far && reuse;
  }

  private renderReflection(renderer: WebGLRenderer, scene: Scene, camera: Camera, level: number, above: boolean): void {
    let mirror = this.mirrors.get(camera);
    if (!mirror) {
      mirror = camera.clone();
      this.mirrors.set(camera, mirror);
    }
    reflectCamera(camera, level, mirror);
    // The mirror sees the camera's own side of the water.
    waterClipPlane(level, above, this.clipBias, _plane);
    // An eye on (or nearer than its near plane to) the water leaves no room for an oblique near
    // plane: its depth range collapses. Clip with a plane instead for such frames.
    const near = (camera as PerspectiveCamera).isPerspectiveCamera ? (camera as PerspectiveCamera).near : 1e-3;
    const oblique = this.clipMode === 'oblique' && Math.abs(_cameraPosition.y - level) > near;
    if (oblique) applyObliqueNearPlane(mirror, _plane);
    else renderer.clippingPlanes = clipWith(_plane);
    this.material.uniforms.shoalReflectionMatrix.value
      .multiplyMatrices(mirror.projectionMatrix, mirror.matrixWorldInverse)
      .multiply(this.surface.matrixWorld);
    renderer.setRenderTarget(this.reflectionTarget);
    renderer.clear();
    renderer.render(scene, mirror);
    renderer.clippingPlanes = _noClipPlanes;
  }

  private renderRefraction(renderer: WebGLRenderer, scene: Scene, camera: Camera, level: number, above: boolean, sky: Object3D | null): void {
    // The paper's method: the scene beyond the surface, from the same camera, clipped at the plane.
    renderer.clippingPlanes = clipWith(waterClipPlane(level, !above, this.clipBias, _plane));
    renderer.setRenderTarget(this.refractionTarget);
    // From above, nothing beyond the surface is sky: where a distorted lookup reaches a clipped-away
    // bank it should find water colour, not a sky colour bleeding in along the shore.
    const background = scene.background;
    const skyVisible = sky?.visible ?? false;
    renderer.getClearColor(_clearColor);
    const clearAlpha = renderer.getClearAlpha();
    if (above) {
      scene.background = null;
      if (sky) sky.visible = false;
      renderer.setClearColor(this.material.uniforms.waterColor.value, 1);
    }
    try {
      renderer.clear();
      renderer.render(scene, camera);
    } finally {
      scene.background = background;
      if (sky) sky.visible = skyVisible;
      renderer.setClearColor(_clearColor, clearAlpha);
      renderer.clippingPlanes = _noClipPlanes;
    }
  }

  /** Copies what has been drawn so far (every opaque object but the water) for the refraction lookup. */
  private copyOpaque(renderer: WebGLRenderer, current: WebGLRenderTarget | null): void {
    const width = current ? current.width : renderer.getDrawingBufferSize(_bufferSize).x;
    const height = current ? current.height : _bufferSize.y;
    // copyTexSubImage2D needs the copy's component type to match the framebuffer's.
    const type = current ? current.texture.type : UnsignedByteType;
    const copy = this.copyTexture;
    if (!copy || copy.image.width !== width || copy.image.height !== height || copy.type !== type) {
      copy?.dispose();
      this.copyTexture = new FramebufferTexture(width, height);
      this.copyTexture.type = type;
      this.copyTexture.name = 'ShoalWater.opaqueCopy';
      this.copyTexture.minFilter = LinearFilter;
      this.copyTexture.magFilter = LinearFilter;
    }
    renderer.copyFramebufferToTexture(this.copyTexture!);
    this.material.uniforms.refractionTexel.value.set(1 / width, 1 / height);
  }

  /** Frees the refraction resource the current mode does not use (after a switch of mode). */
  private releaseUnused(copyInUse: boolean, targetInUse: boolean): void {
    if (!copyInUse && this.copyTexture) {
      this.copyTexture.dispose();
      this.copyTexture = null;
    }
    if (targetInUse) this.refractionTargetAllocated = true;
    else if (this.refractionTargetAllocated) {
      this.refractionTarget.dispose(); // GPU memory only: three recreates it if it is drawn into again
      this.refractionTargetAllocated = false;
    }
  }

  /**
   * 'reuse' copies the framebuffer being drawn: impossible from a multisampled target, and on the
   * canvas the copy holds output colours — sRGB can be decoded, tone mapping cannot be undone.
   * Otherwise the system falls back to the separate refraction pass.
   */
  private canReuse(renderer: WebGLRenderer, current: WebGLRenderTarget | null): boolean {
    if (current) return current.samples === 0;
    return renderer.toneMapping === NoToneMapping;
  }

  private copyIsEncoded(renderer: WebGLRenderer, current: WebGLRenderTarget | null): boolean {
    return current ? current.texture.colorSpace === SRGBColorSpace : renderer.outputColorSpace === SRGBColorSpace;
  }

  private resizeTargets(renderer: WebGLRenderer, current: WebGLRenderTarget | null): void {
    if (current) _bufferSize.set(current.width, current.height);
    else renderer.getDrawingBufferSize(_bufferSize);
    const width = Math.max(1, Math.round(_bufferSize.x * this.resolutionScale));
    const height = Math.max(1, Math.round(_bufferSize.y * this.resolutionScale));
    for (const target of [this.reflectionTarget, this.refractionTarget]) {
      if (target.width !== width || target.height !== height) target.setSize(width, height);
    }
    this.material.uniforms.reflectionTexel.value.set(1 / width, 1 / height);
    if (this.refraction === 'separate') this.material.uniforms.refractionTexel.value.set(1 / width, 1 / height);
  }

  private checkTargetType(renderer: WebGLRenderer): void {
    if (this.targetTypeChecked) return;
    this.targetTypeChecked = true;
    const halfFloat = renderer.extensions.has('EXT_color_buffer_float') || renderer.extensions.has('EXT_color_buffer_half_float');
    if (!halfFloat) {
      for (const target of [this.reflectionTarget, this.refractionTarget]) {
        target.texture.type = UnsignedByteType;
        target.dispose();
      }
    }
  }

  /**
   * Per camera, in double precision: the camera relative to the surface origin, and that origin
   * reduced modulo the ripples' period (867 noise units repeat exactly along x and z, see
   * docs/stability.md), so the shader only ever sees small numbers, however far from the world
   * origin the water is.
   */
  private placeForCamera(camera: Camera): void {
    const uniforms = this.material.uniforms;
    const e = this.surface.matrixWorld.elements;
    const m = camera.matrixWorld.elements;
    uniforms.eyeOffset.value.set(m[12]! - e[12]!, m[13]! - e[13]!, m[14]! - e[14]!);
    const period = NOISE_PERIOD / uniforms.rippleScale.value;
    uniforms.rippleOrigin.value.set(e[12]! - Math.floor(e[12]! / period) * period, e[14]! - Math.floor(e[14]! / period) * period);
  }

  /** Whether the water quad (a flat box, tighter than three's bounding sphere) meets the view frustum. */
  private inView(camera: Camera): boolean {
    const geometry = this.surface.geometry;
    if (!geometry.boundingBox) geometry.computeBoundingBox();
    _box.copy(geometry.boundingBox!).applyMatrix4(this.surface.matrixWorld);
    _viewProjection.multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse);
    return _frustum.setFromProjectionMatrix(_viewProjection).intersectsBox(_box);
  }

  /** One traversal: which sides of the plane hold visible geometry (not water or sky), and the sky. */
  private survey(scene: Scene, level: number): SceneSurvey {
    _survey.up = false;
    _survey.down = false;
    _survey.sky = null;
    _surveyLevel = level;
    scene.traverseVisible(surveyObject);
    return _survey;
  }

  /** Keeps the analytic sky in step with the scene's: a Shoal sky's colours and sun, or the background colour. */
  private describeSky(scene: Scene, survey: SceneSurvey): void {
    const uniforms = this.material.uniforms;
    const sky = survey.sky?.skyUniforms;
    if (sky) {
      uniforms.skyFlat.value = 0;
      uniforms.skyHorizon.value.copy(sky.horizon.value);
      uniforms.skyZenith.value.copy(sky.zenith.value);
      uniforms.sunDirection.value.copy(sky.sunDirection.value);
    } else if (scene.background && (scene.background as Color).isColor) {
      uniforms.skyFlat.value = 1;
      uniforms.skyHorizon.value.copy(scene.background as Color);
    }
  }

  /** Saves what the passes change, and turns off what a nested render must not do. */
  private saveState(renderer: WebGLRenderer): typeof _saved {
    _saved.xr = renderer.xr.enabled;
    _saved.shadowAutoUpdate = renderer.shadowMap.autoUpdate;
    _saved.autoReset = renderer.info.autoReset;
    _saved.clippingPlanes = renderer.clippingPlanes;
    renderer.xr.enabled = false; // the mirrored camera is not an XR camera
    renderer.shadowMap.autoUpdate = false; // shadows were rendered for this frame already
    renderer.info.autoReset = false; // keep counting this frame's calls through the passes
    return _saved;
  }

  private restoreState(renderer: WebGLRenderer, state: typeof _saved, current: WebGLRenderTarget | null): void {
    renderer.xr.enabled = state.xr;
    renderer.shadowMap.autoUpdate = state.shadowAutoUpdate;
    renderer.info.autoReset = state.autoReset;
    renderer.clippingPlanes = state.clippingPlanes;
    renderer.setRenderTarget(current);
  }
}
