// WaterSystem for three's WebGPURenderer (its WebGPU backend or its WebGL2 fallback): the same
// options, errors, update(dt) and dispose() as the WebGL WaterSystem, and the same shading
// (WaterNodeMaterial). Its passes are three's own nodes, which know WebGPU's clip space (depth
// 0..1, render targets' y) and run inside the renderer's frame:
// - the reflection is three's reflector(): the scene drawn from the camera mirrored in the
//   water's plane, near plane made oblique at the plane (Lengyel 2005), at resolutionScale of
//   the drawing buffer — the paper's projective reflection (Novén 2017, section 5). One faces up
//   and one down (a reflector draws nothing for a camera behind its plane): seen from under the
//   water, the surface mirrors the scene below it, as the WebGL pass does;
// - the refraction is the opaque pass's image (viewportTexture: a copy of what was drawn before
//   the water; 'reuse', the default), or what lies beyond the plane drawn into a target of its own
//   with an oblique near plane (RefractionNode; 'separate').
import { Box3, Matrix3, Mesh, Object3D, PlaneGeometry, Plane, RenderTarget, Vector2, Vector3, type Camera, type Color, type NodeFrame, type Renderer, type Scene } from 'three/webgpu';
import { reflector, select } from 'three/tsl';
import { checkChoice, checkNumber } from '../options.js';
import { placeSurface, surfacePlane } from '../surfacePlane.js';
import type { WaterEnvironment } from '../WaterEnvironment.js';
import { resolveWaterSystemOptions, type RefractionMode, type WaterSystemOptions } from '../waterSystemOptions.js';
import { isAnalyticBackground, ScenePassPolicy, type PassDecision, type PassPolicy, type PassQuery } from '../passes/PassPolicy.js';
import { SceneSignature } from '../passes/SceneSignature.js';
import type { ReflectionUpdate } from '../passes/ReflectionPass.js';
import { RefractionNode } from './RefractionNode.js';
import { WaterNodeMaterial } from './WaterNodeMaterial.js';

const OWNER = 'WaterSystem';
const _size = new Vector2();
const _eye = new Vector3();
const isWaterSurface = (object: Object3D): boolean => object.userData.shoalWater === true;

/** The option values the WebGPU path does not have yet, each with what to use instead. */
const NOT_ON_WEBGPU: Array<[keyof WaterSystemOptions, unknown, string]> = [
  ['reflectionMethod', 'screenSpace', "reflectionMethod 'screenSpace' is not available on WebGPURenderer yet: use 'planar' (the default)"],
  ['clipMode', 'clipPlane', "clipMode 'clipPlane' is not available on WebGPURenderer: its reflection clips with an oblique near plane ('oblique', the default)"],
];

type ReflectorNode = ReturnType<typeof reflector>;

/**
 * A water surface for WebGPURenderer that renders its own reflection and refraction: add it to a
 * scene and render as usual. Import it from `@shoal/three/webgpu`.
 */
export class WaterSystem extends Object3D {
  readonly material: WaterNodeMaterial;
  readonly surface: Mesh<PlaneGeometry, WaterNodeMaterial>;
  /** three's reflector node for a camera above the water: its `target` lies in the surface, facing up. */
  readonly reflection: ReflectorNode;
  /** The same for a camera below the water: its `target` faces down. */
  readonly reflectionBelow: ReflectorNode;
  readonly size: number;
  /** The measured profile quality 'auto' chose, or null. */
  readonly qualityProfile: string | null;
  /** Decides which passes each frame needs (as the WebGL water's); replace it to decide otherwise. */
  passPolicy: PassPolicy;
  /** What the last render of the water did (see the WebGL WaterSystem's): whether it sampled a reflection, the separate refraction, or the opaque pass's image. */
  readonly lastFrame = { reflection: false, refraction: false, reusedOpaque: false, reflectionDrawn: false };

  private readonly plane = new Plane();
  private readonly worldPlane = new Plane();
  private readonly placeholders = [new RenderTarget(1, 1), new RenderTarget(1, 1)] as const;
  private readonly planeFrame = new Matrix3();
  private refractionMode: RefractionMode;
  private refractionNode: RefractionNode | null = null;
  private readonly clipBias: number;
  private updateMode: ReflectionUpdate;
  private readonly signature = new SceneSignature();
  /** What the reflection's image was last drawn for: camera, side, drawing-buffer size (camera -1: draw anew). */
  private readonly drawnFor = { camera: -1, above: true, width: 0, height: 0 };
  private readonly decision: PassDecision = { inView: false, reflection: false, refraction: false };
  /**
   * The animation frame (NodeFrame.frameId) and camera the decision was made for: both passes ask,
   * once (not per render: a pass's own nested render counts as a render).
   */
  private readonly decidedFor = { frame: -1, camera: -1 };
  private readonly query: PassQuery;
  private readonly surfaceBounds = new Box3();
  private reflectionScale = 0.5;

  constructor(options: WaterSystemOptions = {}) {
    const o = resolveWaterSystemOptions(options);
    for (const [key, value, message] of NOT_ON_WEBGPU) {
      if ((options as Record<string, unknown>)[key] === value || (o as unknown as Record<string, unknown>)[key] === value) throw new RangeError(`${OWNER}: ${message}`);
    }
    super();
    this.size = o.size;
    this.position.y = o.level;
    this.qualityProfile = o.qualityProfile;
    this.material = new WaterNodeMaterial(o.material);
    // each with a placeholder image of its own: three binds texture nodes by their texture, and the
    // shared default would make the two one binding (the side not drawn would hide the other)
    this.reflection = reflector({ resolutionScale: o.resolutionScale, bounces: false, defaultTexture: this.placeholders[0].texture } as never);
    this.reflectionBelow = reflector({ resolutionScale: o.resolutionScale, bounces: false, defaultTexture: this.placeholders[1].texture } as never);
    this.reflectionScale = o.resolutionScale;
    // three's reflector mirrors in its target's xy plane (normal +z): turned to face up (and down) in the surface
    this.reflection.target.rotateX(-Math.PI / 2);
    this.reflectionBelow.target.rotateX(Math.PI / 2);
    const [up, down] = [this.reflection, this.reflectionBelow];
    this.material.setReflection({ uvNode: up.uvNode, sample: (uv, below) => {
      up.uvNode = uv as never;
      down.uvNode = uv as never;
      return select(below as never, down, up);
    } });
    const policy = new ScenePassPolicy();
    policy.skipEmptyPasses = o.skipEmptyPasses;
    this.passPolicy = policy;
    const environment = this.material.environment;
    this.query = {
      scene: null as unknown as Scene,
      camera: null as unknown as Camera,
      plane: this.worldPlane,
      cameraInFront: true,
      surfaceBounds: this.surfaceBounds,
      ignores: (object) => object.userData.shoalWater === true || object === environment.sky,
      skyIsAnalytic: true,
    };
    this.clipBias = o.clipBias;
    this.updateMode = o.reflectionUpdate;
    this.gateReflection(this.reflection, true);
    this.gateReflection(this.reflectionBelow, false);
    this.refractionMode = o.refraction;
    this.useRefraction(o.refraction);

    this.surface = new Mesh(new PlaneGeometry(this.size, this.size).rotateX(-Math.PI / 2), this.material);
    this.surface.name = 'ShoalWater.surface';
    // drawn after the other opaque objects, so the copy of the opaque pass holds what is behind it
    this.surface.renderOrder = 1e6;
    this.surface.userData.shoalWater = true;
    this.surface.add(this.reflection.target, this.reflectionBelow.target);
    this.surface.onBeforeRender = (renderer, _scene, camera) => this.beforeSurfaceRender(renderer as unknown as Renderer, camera);
    this.surface.onAfterRender = () => this.material.noteCopies();
    this.add(this.surface);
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
    for (const node of [this.reflection, this.reflectionBelow]) (node.reflector as unknown as { resolutionScale: number }).resolutionScale = this.reflectionScale;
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
   * When the reflection is drawn: 'always' (the default) every frame; 'onChange' only when the
   * camera, the drawing buffer or anything the scene shows changed (SceneSignature, as the WebGL
   * pass), or after invalidate() — the ripples' clock alone never needs a new image. Values it
   * cannot see (a node material's own TSL uniforms among them) need invalidate().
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
    if (this.passPolicy instanceof ScenePassPolicy) this.passPolicy.skipEmptyPasses = skip;
  }

  /**
   * This frame's pass decision (the policy asked once per animation frame and camera, by whichever
   * pass runs first; three runs the passes once a frame too), with the uniforms that follow from it: the reflection's and the refraction's
   * sources, and the sky a skipped reflection shades instead (the environment's, or a plain
   * background colour).
   */
  private decide(frame: NodeFrame): PassDecision {
    const { scene, camera, frameId } = frame as unknown as { scene: Scene; camera: Camera; frameId: number };
    const decided = this.decidedFor;
    if (decided.frame === frameId && decided.camera === camera.id) return this.decision;
    decided.frame = frameId;
    decided.camera = camera.id;
    surfacePlane(this.surface.matrixWorld, this.worldPlane, this.planeFrame);
    const geometry = this.surface.geometry;
    if (!geometry.boundingBox) geometry.computeBoundingBox();
    this.surfaceBounds.copy(geometry.boundingBox!).applyMatrix4(this.surface.matrixWorld);
    const query = this.query;
    query.scene = scene;
    query.camera = camera;
    query.cameraInFront = this.worldPlane.distanceToPoint(_eye.setFromMatrixPosition(camera.matrixWorld)) >= 0;
    const skyInScene = this.skyIn(scene);
    query.skyIsAnalytic = skyInScene || isAnalyticBackground(scene.background);
    query.opaqueCopyInUse = this.refractionMode === 'reuse';
    this.decision.transparentNear = this.decision.transparentBeyond = undefined;
    try {
      this.passPolicy.decide(query, this.decision);
    } finally {
      query.scene = null as unknown as Scene;
      query.camera = null as unknown as Camera;
    }
    const uniforms = this.material.uniforms;
    const reflect = this.decision.reflection;
    uniforms.reflectionSource.value = reflect ? 1 : 0;
    uniforms.refractionSource.value = this.decision.refraction ? 1 : 0;
    const flat = !skyInScene && scene.background !== null && (scene.background as Color).isColor === true;
    uniforms.skyFlat.value = flat ? 1 : 0;
    if (flat) uniforms.skyFlatColor.value.copy(scene.background as Color);
    this.lastFrame.reflection = reflect;
    this.lastFrame.refraction = this.decision.refraction && this.refractionMode === 'separate';
    this.lastFrame.reusedOpaque = this.decision.refraction && this.refractionMode === 'reuse';
    this.lastFrame.reflectionDrawn = false;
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
  }

  /**
   * three's reflector draws in its updateBefore: here it runs only for the side the camera is on,
   * when the pass policy wants a reflection, and with 'onChange' only when the image would differ.
   */
  private gateReflection(node: ReflectorNode, above: boolean): void {
    const base = node.reflector as unknown as { updateBefore(frame: NodeFrame): unknown; hasOutput: boolean };
    const draw = base.updateBefore.bind(base);
    base.updateBefore = (frame: NodeFrame): unknown => {
      const decision = this.decide(frame);
      if (!decision.reflection || this.query.cameraInFront !== above) return undefined;
      const { renderer, scene, camera } = frame as unknown as { renderer: Renderer; scene: Scene; camera: Camera };
      renderer.getDrawingBufferSize(_size);
      const drawn = this.drawnFor;
      if (this.updateMode === 'onChange') {
        // the signature is written every frame, so the next frame compares with this one
        const changed = this.signature.changed(scene, camera, this.worldPlane, isWaterSurface);
        if (!changed && base.hasOutput && drawn.camera === camera.id && drawn.above === above && drawn.width === _size.x && drawn.height === _size.y) return undefined;
      } else {
        this.signature.reset();
      }
      Object.assign(drawn, { camera: camera.id, above, width: _size.x, height: _size.y });
      this.lastFrame.reflectionDrawn = true;
      return draw(frame);
    };
  }

  private useRefraction(mode: RefractionMode): void {
    if (mode === 'separate' && !this.refractionNode) {
      const water = this;
      this.refractionNode = new RefractionNode({
        // the plane from this frame's world matrix (the pass may run before the surface's onBeforeRender)
        get plane() {
          surfacePlane(water.surface.matrixWorld, water.worldPlane, water.planeFrame);
          return water.worldPlane;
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
        clipBias: this.clipBias,
        needed: (frame) => this.decide(frame).refraction,
      });
    }
    if (mode === 'reuse' && this.refractionNode) {
      // its targets freed now; made again if 'separate' comes back
      this.refractionNode.dispose();
      this.refractionNode = null;
    }
    const node = this.refractionNode;
    this.material.setRefraction(mode === 'separate' && node ? { uvNode: node.uvNode, sample: (uv) => {
      node.uvNode = uv as never;
      return node;
    } } : null);
  }

  /** The water level (world y of the surface when it has no parent transform). */
  get level(): number {
    return this.position.y;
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
    this.reflection.dispose();
    this.reflectionBelow.dispose();
    for (const placeholder of this.placeholders) placeholder.dispose();
    this.refractionNode?.dispose();
    this.surface.geometry.dispose();
    this.material.dispose();
    this.removeFromParent();
  }

  private beforeSurfaceRender(renderer: Renderer, camera: Camera): void {
    const uniforms = this.material.uniforms;
    placeSurface(this.surface.matrixWorld, camera, uniforms.rippleScale.value, this.plane, uniforms.shoalPlaneFrame.value as Matrix3, uniforms.eyeOffset.value, uniforms.rippleOrigin.value);
    const orthographic = (camera as { isOrthographicCamera?: boolean }).isOrthographicCamera === true;
    uniforms.orthographic.value = orthographic ? 1 : 0;
    const m = camera.matrixWorld.elements;
    uniforms.viewDirection.value.set(m[8]!, m[9]!, m[10]!).normalize();
    renderer.getDrawingBufferSize(_size);
    const refractionScale = this.refractionMode === 'separate' ? this.reflectionScale : 1;
    uniforms.refractionTexel.value.set(1 / Math.max(1, Math.round(_size.x * refractionScale)), 1 / Math.max(1, Math.round(_size.y * refractionScale)));
    uniforms.reflectionTexel.value.set(1 / Math.max(1, Math.round(_size.x * this.reflectionScale)), 1 / Math.max(1, Math.round(_size.y * this.reflectionScale)));
  }
}
