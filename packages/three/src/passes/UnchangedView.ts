import { Color, type Camera, type Object3D, type Plane, type Scene, type Vector4 } from 'three';
import { SceneSignature } from './SceneSignature.js';

/** What the check reads of a renderer: WebGLRenderer's settings, and WebGPURenderer's (which has no clipping planes of its own). */
export interface ViewRenderer {
  getRenderTarget(): { texture: { id: number } } | null;
  getClearColor(target: Color): Color;
  getClearAlpha(): number;
  autoClear: boolean;
  autoClearColor: boolean;
  autoClearDepth: boolean;
  toneMapping: number;
  toneMappingExposure: number;
  outputColorSpace: string;
  localClippingEnabled?: boolean;
  shadowMap: { enabled: boolean; type: number };
  clippingPlanes?: readonly Plane[];
}

const _clear = new Color();
const NO_PLANES: readonly Plane[] = [];
/** A number per renderer (one water may be drawn by two: each context holds its own images). */
const rendererIds = new WeakMap<ViewRenderer, number>();
let nextRendererId = 0;
const idOf = (renderer: ViewRenderer): number => {
  let id = rendererIds.get(renderer);
  if (id === undefined) rendererIds.set(renderer, (id = nextRendererId++));
  return id;
};

/**
 * Whether what a camera's render has drawn into the framebuffer, by the time the water draws, is
 * what it was the last time it was asked: the scene's signature as the camera sees it
 * (SceneSignature: camera, objects, materials and their uniforms, lights, background) and the
 * renderer's settings three draws it with (target, viewport, clear colour, tone mapping, colour space,
 * clipping, shadows, an override material). With reflectionUpdate 'onChange' the water keeps the
 * copy of that image it already holds ('reuse' refraction, the screen-space reflection) instead of
 * copying the same pixels again; on a software or tiled GPU the copy also forces the draws queued
 * so far to finish mid-frame. What it cannot see is WaterSystem.invalidate()'s, as for the
 * reflection. A renderer that does not clear before each render (autoClear off) always differs:
 * what earlier renders left in the framebuffer is no signature's.
 */
export class UnchangedView {
  private readonly signature = new SceneSignature();
  private settings: Array<number | string | boolean> = [];
  private previous: Array<number | string | boolean> = [];
  private known = false;

  /**
   * Writes this render's view (`ignores`: the objects drawn after the copy is taken, the water's
   * own) and tells whether it differs from the last one written; the first call, and the first
   * after reset(), differ.
   */
  changed(renderer: ViewRenderer, scene: Scene, camera: Camera, plane: Plane, viewport: Vector4, ignores: (object: Object3D) => boolean): boolean {
    // both are written every call, so the next call compares with this one
    const sceneChanged = this.signature.changed(scene, camera, plane, ignores);
    const last = this.previous;
    this.previous = this.settings;
    this.settings = last;
    this.settings.length = 0;
    const s = this.settings;
    const target = renderer.getRenderTarget();
    renderer.getClearColor(_clear);
    // without the clear, the framebuffer holds what earlier renders left there, which no signature
    // of this one sees (and a copy taken so stays unfit once the clear is back)
    const cleared = renderer.autoClear && renderer.autoClearColor && renderer.autoClearDepth;
    s.push(idOf(renderer), cleared, target?.texture.id ?? -1, viewport.x, viewport.y, viewport.z, viewport.w);
    s.push(_clear.r, _clear.g, _clear.b, renderer.getClearAlpha());
    s.push(renderer.toneMapping, renderer.toneMappingExposure, renderer.outputColorSpace, renderer.localClippingEnabled === true);
    s.push(renderer.shadowMap.enabled, renderer.shadowMap.type);
    for (const p of renderer.clippingPlanes ?? NO_PLANES) s.push(p.normal.x, p.normal.y, p.normal.z, p.constant);
    const override = scene.overrideMaterial;
    s.push(override?.id ?? -1, override?.version ?? -1);
    const wasKnown = this.known;
    this.known = true;
    if (sceneChanged || !wasKnown || !cleared || s.length !== this.previous.length) return true;
    for (let i = 0; i < s.length; i++) if (s[i] !== this.previous[i]) return true;
    return false;
  }

  /** Forgets the last view: the next changed() is true. */
  reset(): void {
    this.signature.reset();
    this.known = false;
  }
}
