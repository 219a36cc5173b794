import {
  ACESFilmicToneMapping, AgXToneMapping, CineonToneMapping, DepthStencilFormat, DepthTexture, FramebufferTexture, LinearFilter, LinearToneMapping, NearestFilter, NeutralToneMapping, NoColorSpace, NoToneMapping, ReinhardToneMapping, SRGBColorSpace, UnsignedByteType, type ToneMapping,
  Vector2, Vector4, WebGLRenderTarget, type ColorSpace, type Texture, type TextureDataType, type WebGLRenderer,
} from 'three';
import { copyFramebufferToTexture } from './copyFramebuffer.js';
import { drawnDepthLayouts, type DepthLayout } from './depthLayouts.js';
import { ViewBoxes } from './ViewBoxes.js';

const _viewport = new Vector4();
const _position = new Vector2();
/** three's tone mappings the water's shader undoes (glsl/inverse-tone-mapping.glsl). */
const INVERTIBLE_TONE_MAPPINGS: readonly ToneMapping[] = [LinearToneMapping, ReinhardToneMapping, CineonToneMapping, ACESFilmicToneMapping, AgXToneMapping, NeutralToneMapping];
/** Views of one framebuffer whose depth layout is remembered (a split screen has a few). */
const VIEWS_REMEMBERED = 8;
/** Colour-and-depth targets kept, one per view size (a split screen's views may differ). */
const TARGETS_KEPT = 4;

/** What blitting one framebuffer's view worked with: a layout, or null (refused). */
interface ViewLayout {
  x: number;
  y: number;
  width: number;
  height: number;
  layout: DepthLayout | null;
}

/**
 * Refraction by reuse ('reuse'): the opaque scene already drawn before the water (every opaque
 * object but the water, which draws last), copied out of the framebuffer for the refraction
 * lookup — no second scene pass. Copies the current view's viewport only, so each view of a
 * split screen refracts its own image. With its depth too (copyWithDepth, for the screen-space
 * reflection): colour and depth go to one render target of the viewport's size, the depth by a
 * blit (copyTexSubImage2D cannot copy depth) into a depth texture of the framebuffer's own layout,
 * which is found once per framebuffer and view (the queries and getError it takes stall).
 */
export class OpaqueCopy {
  /** The colour copy (null before the first copy or after release). */
  texture: Texture | null = null;
  /** The depth copy, after a copyWithDepth that succeeded (null otherwise). */
  depthTexture: DepthTexture | null = null;
  /** The copy's size in pixels (the viewport's). */
  readonly size = new Vector2(1, 1);
  private colourOnly: FramebufferTexture | null = null;
  /** Most recently used last. */
  private readonly targets: WebGLRenderTarget[] = [];
  /** Per framebuffer (the context itself standing for the canvas), its views' layouts; held weakly. */
  private readonly layouts = new WeakMap<object, ViewLayout[]>();
  private readonly boxes = new ViewBoxes();
  /** The copy's component type and colour space, as measure() found them for this view. */
  private type: TextureDataType = UnsignedByteType;
  private colorSpace: ColorSpace = NoColorSpace as ColorSpace;

  /**
   * Whether the framebuffer being drawn can be reused: not a multisampled target (it cannot be
   * copied from), and on the canvas not tone-mapped, or tone-mapped by one of three's curves the
   * water's shader undoes (glsl/inverse-tone-mapping.glsl; a custom curve cannot be). Otherwise the
   * caller renders the separate pass.
   */
  static canReuse(renderer: WebGLRenderer, current: WebGLRenderTarget | null): boolean {
    if (current) return current.samples === 0;
    return renderer.toneMapping === NoToneMapping || OpaqueCopy.undoesToneMapping(renderer.toneMapping);
  }

  /** Whether the water's shader undoes this tone mapping of three's (all but none and custom). */
  static undoesToneMapping(toneMapping: ToneMapping): boolean {
    return INVERTIBLE_TONE_MAPPINGS.includes(toneMapping);
  }

  /** Whether the copy holds tone-mapped colours: a copy of a tone-mapped canvas. */
  static isToneMapped(renderer: WebGLRenderer, current: WebGLRenderTarget | null): boolean {
    return current === null && renderer.toneMapping !== NoToneMapping;
  }

  /**
   * Whether the copy holds sRGB-encoded colours the shader must decode: a copy of the canvas. A
   * target's copy takes the target's own format (an sRGB target's copy is an sRGB texture, which
   * the GPU decodes when sampled; copyTexSubImage2D cannot copy sRGB into a plain one).
   */
  static isEncoded(renderer: WebGLRenderer, current: WebGLRenderTarget | null): boolean {
    return current === null && renderer.outputColorSpace === SRGBColorSpace;
  }

  /**
   * Copies the colour of the bound framebuffer's current viewport (or of `viewport`, in pixels:
   * the caller's, measured before its passes); returns the texture.
   */
  copy(renderer: WebGLRenderer, current: WebGLRenderTarget | null, viewport?: Vector4): Texture {
    this.measure(renderer, current, viewport);
    const { type, colorSpace } = this;
    this.depthTexture = null;
    let texture = this.colourOnly;
    if (!texture || texture.image.width !== this.size.x || texture.image.height !== this.size.y || texture.type !== type || texture.colorSpace !== colorSpace) {
      texture?.dispose();
      texture = new FramebufferTexture(this.size.x, this.size.y);
      texture.type = type;
      texture.colorSpace = colorSpace;
      texture.name = 'ShoalWater.opaqueCopy';
      texture.minFilter = LinearFilter;
      texture.magFilter = LinearFilter;
      this.colourOnly = texture;
    }
    copyFramebufferToTexture(renderer, texture, _position);
    this.texture = texture;
    return texture;
  }

  /**
   * Copies colour and depth of the bound framebuffer's current viewport; returns false, copying
   * nothing more, where its depth cannot be had (none, or a layout no blit accepts: known after
   * the first try, which costs one copy).
   */
  copyWithDepth(renderer: WebGLRenderer, current: WebGLRenderTarget | null, viewport?: Vector4): boolean {
    this.measure(renderer, current, viewport);
    const gl = renderer.getContext() as WebGL2RenderingContext;
    // a lost context answers every query with null or an error: learn nothing from it
    if (gl.isContextLost()) return false;
    // the framebuffer being drawn (preparing a new target binds another)
    const drawn = gl.getParameter(gl.DRAW_FRAMEBUFFER_BINDING) as WebGLFramebuffer | null;
    const known = this.knownLayout(drawn ?? gl);
    // a steady frame: the layout this view took before (or none to be had)
    if (known) {
      if (!known.layout) return false;
      this.copyInto(renderer, gl, drawn, current, known.layout);
      return true;
    }
    for (const layout of drawnDepthLayouts(gl)) {
      while (gl.getError() !== gl.NO_ERROR) { /* the queries' errors (or an earlier call's): not this blit's */ }
      this.copyInto(renderer, gl, drawn, current, layout);
      if (gl.getError() === gl.NO_ERROR) {
        this.remember(drawn ?? gl, layout);
        return true;
      }
      this.dropTarget(this.targets[this.targets.length - 1]!); // copyInto's: the one used last
      this.texture = this.depthTexture = null;
    }
    this.remember(drawn ?? gl, null);
    return false;
  }

  /** Colour and depth into the kept target of this size and layout (a refused blit shows as a GL error). */
  private copyInto(renderer: WebGLRenderer, gl: WebGL2RenderingContext, drawn: WebGLFramebuffer | null, current: WebGLRenderTarget | null, layout: DepthLayout): void {
    const target = this.targetFor(renderer, current, this.type, this.colorSpace, layout);
    copyFramebufferToTexture(renderer, target.texture, _position);
    blitDepth(renderer, gl, drawn, target);
    this.texture = target.texture;
    this.depthTexture = target.depthTexture;
  }

  /** Frees the copies while another refraction source is in use (what was learnt of the framebuffers is kept). */
  release(): void {
    this.colourOnly?.dispose();
    this.colourOnly = null;
    for (const target of this.targets.splice(0)) disposeTarget(target);
    this.texture = null;
    this.depthTexture = null;
  }

  dispose(): void {
    this.release();
  }

  /** The current viewport (into size and _position), and the component type and colour space a copy of it needs. */
  private measure(renderer: WebGLRenderer, current: WebGLRenderTarget | null, viewport?: Vector4): void {
    if (viewport) _viewport.copy(viewport);
    else renderer.getCurrentViewport(_viewport);
    this.size.set(Math.max(1, _viewport.z), Math.max(1, _viewport.w));
    _position.set(_viewport.x, _viewport.y);
    // copyTexSubImage2D needs the copy's component type (and encoding) to match the framebuffer's
    this.type = current ? current.texture.type : UnsignedByteType;
    this.colorSpace = (current ? current.texture.colorSpace : NoColorSpace) as ColorSpace;
  }

  private knownLayout(framebuffer: object): ViewLayout | undefined {
    const views = this.layouts.get(framebuffer);
    if (!views) return undefined;
    for (const v of views) if (v.x === _viewport.x && v.y === _viewport.y && v.width === this.size.x && v.height === this.size.y) return v;
    return undefined;
  }

  private remember(framebuffer: object, layout: DepthLayout | null): void {
    let views = this.layouts.get(framebuffer);
    if (!views) this.layouts.set(framebuffer, (views = []));
    if (views.length >= VIEWS_REMEMBERED) views.shift();
    views.push({ x: _viewport.x, y: _viewport.y, width: this.size.x, height: this.size.y, layout });
  }

  /**
   * The colour-and-depth target for this view size and layout: a kept one, or a new one (three
   * binds a new target to set it up: the frame's target, viewport and scissor are put back).
   */
  private targetFor(renderer: WebGLRenderer, current: WebGLRenderTarget | null, type: TextureDataType, colorSpace: ColorSpace, layout: DepthLayout): WebGLRenderTarget {
    const { x: width, y: height } = this.size;
    const index = this.targets.findIndex((t) => t.width === width && t.height === height && t.texture.type === type && t.texture.colorSpace === colorSpace && t.depthTexture?.type === layout.type && t.depthTexture.format === layout.format);
    if (index >= 0) {
      const [kept] = this.targets.splice(index, 1);
      this.targets.push(kept!);
      return kept!;
    }
    if (this.targets.length >= TARGETS_KEPT) disposeTarget(this.targets.shift()!);
    const depthTexture = new DepthTexture(width, height, layout.type);
    depthTexture.format = layout.format;
    depthTexture.minFilter = depthTexture.magFilter = NearestFilter;
    depthTexture.name = 'ShoalWater.opaqueDepth';
    const target = new WebGLRenderTarget(width, height, { type, colorSpace, depthBuffer: true, stencilBuffer: layout.format === DepthStencilFormat, depthTexture, minFilter: LinearFilter, magFilter: LinearFilter, generateMipmaps: false });
    target.texture.name = 'ShoalWater.opaqueCopy';
    this.targets.push(target);
    this.boxes.save(renderer);
    // allocates its framebuffer (three before r165 has no initRenderTarget: binding it does the same)
    if (typeof renderer.initRenderTarget === 'function') renderer.initRenderTarget(target);
    else renderer.setRenderTarget(target);
    renderer.setRenderTarget(current, renderer.getActiveCubeFace(), renderer.getActiveMipmapLevel());
    this.boxes.restore(renderer);
    return target;
  }

  private dropTarget(target: WebGLRenderTarget): void {
    const index = this.targets.indexOf(target);
    if (index >= 0) this.targets.splice(index, 1);
    disposeTarget(target);
  }
}

function disposeTarget(target: WebGLRenderTarget): void {
  target.depthTexture?.dispose();
  target.dispose();
}

/**
 * Blits the bound framebuffer's depth over the viewport into the target's depth texture, and
 * puts back exactly what it changed in GL (three caches these): the read and draw bindings and
 * the scissor test (a blit is scissored, and the copy lands at the target's origin).
 */
function blitDepth(renderer: WebGLRenderer, gl: WebGL2RenderingContext, drawn: WebGLFramebuffer | null, target: WebGLRenderTarget): void {
  const read = gl.getParameter(gl.READ_FRAMEBUFFER_BINDING) as WebGLFramebuffer | null;
  const destination = (renderer.properties.get(target) as { __webglFramebuffer?: WebGLFramebuffer }).__webglFramebuffer ?? null;
  const scissor = gl.isEnabled(gl.SCISSOR_TEST);
  if (scissor) gl.disable(gl.SCISSOR_TEST);
  gl.bindFramebuffer(gl.READ_FRAMEBUFFER, drawn);
  gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, destination);
  gl.blitFramebuffer(_viewport.x, _viewport.y, _viewport.x + target.width, _viewport.y + target.height, 0, 0, target.width, target.height, gl.DEPTH_BUFFER_BIT, gl.NEAREST);
  gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, drawn);
  gl.bindFramebuffer(gl.READ_FRAMEBUFFER, read);
  if (scissor) gl.enable(gl.SCISSOR_TEST);
}
