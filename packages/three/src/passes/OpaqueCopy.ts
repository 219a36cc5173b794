import {
  DepthFormat, DepthStencilFormat, DepthTexture, FloatType, FramebufferTexture, LinearFilter, NearestFilter, NoColorSpace, NoToneMapping, SRGBColorSpace,
  UnsignedByteType, UnsignedInt248Type, UnsignedIntType, UnsignedShortType, Vector2, Vector4, WebGLRenderTarget,
  type ColorSpace, type DepthTexturePixelFormat, type Texture, type TextureDataType, type WebGLRenderer,
} from 'three';

const _viewport = new Vector4();
const _position = new Vector2();

interface DepthLayout {
  type: TextureDataType;
  format: DepthTexturePixelFormat;
}

/**
 * Refraction by reuse ('reuse'): the opaque scene already drawn before the water (every opaque
 * object but the water, which draws last), copied out of the framebuffer for the refraction
 * lookup — no second scene pass. Copies the current view's viewport only, so each view of a
 * split screen refracts its own image. With its depth too (for the screen-space reflection):
 * colour and depth go to one render target of the viewport's size, the depth by a blit
 * (copyTexSubImage2D cannot copy depth) into a depth texture of the framebuffer's own layout.
 */
export class OpaqueCopy {
  /** The colour copy (null before the first copy or after release). */
  texture: Texture | null = null;
  /** The depth copy, when the last copy asked for it and the framebuffer allowed it. */
  depthTexture: DepthTexture | null = null;
  /** The copy's size in pixels (the viewport's). */
  readonly size = new Vector2(1, 1);
  private colourOnly: FramebufferTexture | null = null;
  private withDepth: WebGLRenderTarget | null = null;
  /**
   * The depth layout found for a framebuffer and region (null: none blits), so the layout is
   * looked for — with queries and getError, which stall — only when they change.
   */
  private readonly found = { framebuffer: undefined as WebGLFramebuffer | null | undefined, where: '', layout: null as DepthLayout | null };

  /**
   * Whether the framebuffer being drawn can be reused: not a multisampled target (it cannot be
   * copied from), and on the canvas not tone-mapped (the copy would hold output colours; sRGB can be
   * decoded, tone mapping cannot be undone). Otherwise the caller renders the separate pass.
   */
  static canReuse(renderer: WebGLRenderer, current: WebGLRenderTarget | null): boolean {
    if (current) return current.samples === 0;
    return renderer.toneMapping === NoToneMapping;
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
   * Copies the current viewport of the bound framebuffer (and, with `depth`, its depth); returns
   * whether the depth was copied (false: the framebuffer has none, or its layout cannot be blitted).
   */
  copy(renderer: WebGLRenderer, current: WebGLRenderTarget | null, depth = false): boolean {
    renderer.getCurrentViewport(_viewport);
    const width = Math.max(1, _viewport.z);
    const height = Math.max(1, _viewport.w);
    this.size.set(width, height);
    // copyTexSubImage2D needs the copy's component type to match the framebuffer's.
    const type = current ? current.texture.type : UnsignedByteType;
    const colorSpace = (current ? current.texture.colorSpace : NoColorSpace) as ColorSpace;
    _position.set(_viewport.x, _viewport.y);
    const gl = renderer.getContext() as WebGL2RenderingContext;
    if (depth) {
      // the framebuffer being drawn (preparing a new target binds another)
      const drawn = gl.getParameter(gl.DRAW_FRAMEBUFFER_BINDING) as WebGLFramebuffer | null;
      const where = `${_viewport.x},${_viewport.y},${width},${height}:${gl.drawingBufferWidth}x${gl.drawingBufferHeight}`;
      const found = this.found;
      const known = found.framebuffer === drawn && found.where === where;
      if (!known) {
        found.framebuffer = drawn;
        found.where = where;
        found.layout = null;
      }
      for (const layout of known ? (found.layout ? [found.layout] : []) : drawnDepthLayouts(gl)) {
        const target = this.depthTarget(renderer, current, width, height, type, colorSpace, layout);
        renderer.copyFramebufferToTexture(target.texture, _position);
        if (!known) while (gl.getError() !== gl.NO_ERROR) { /* the queries' (or an earlier call's) errors: not this blit's */ }
        this.blitDepth(renderer, gl, drawn, target);
        if (known || gl.getError() === gl.NO_ERROR) {
          found.layout = layout;
          this.texture = target.texture;
          this.depthTexture = target.depthTexture;
          return true;
        }
      }
    }
    this.releaseDepth();
    let texture = this.colourOnly;
    if (!texture || texture.image.width !== width || texture.image.height !== height || texture.type !== type || texture.colorSpace !== colorSpace) {
      texture?.dispose();
      texture = new FramebufferTexture(width, height);
      texture.type = type;
      texture.colorSpace = colorSpace;
      texture.name = 'ShoalWater.opaqueCopy';
      texture.minFilter = LinearFilter;
      texture.magFilter = LinearFilter;
      this.colourOnly = texture;
    }
    renderer.copyFramebufferToTexture(texture, _position);
    this.texture = texture;
    return false;
  }

  /** Frees the copy while another refraction source is in use. */
  release(): void {
    this.found.framebuffer = undefined;
    this.colourOnly?.dispose();
    this.colourOnly = null;
    this.releaseDepth();
    this.texture = null;
  }

  dispose(): void {
    this.release();
  }

  private releaseDepth(): void {
    if (!this.withDepth) return;
    this.withDepth.depthTexture?.dispose();
    this.withDepth.dispose();
    this.withDepth = null;
    this.depthTexture = null;
  }

  /** The colour-and-depth target for this layout, allocated now if it is new (three binds it to set it up: the frame's target is bound again). */
  private depthTarget(renderer: WebGLRenderer, current: WebGLRenderTarget | null, width: number, height: number, type: TextureDataType, colorSpace: ColorSpace, layout: DepthLayout): WebGLRenderTarget {
    const held = this.withDepth;
    if (held && held.width === width && held.height === height && held.texture.type === type && held.texture.colorSpace === colorSpace && held.depthTexture?.type === layout.type && held.depthTexture.format === layout.format) return held;
    this.releaseDepth();
    this.colourOnly?.dispose();
    this.colourOnly = null;
    const depthTexture = new DepthTexture(width, height, layout.type);
    depthTexture.format = layout.format;
    depthTexture.minFilter = depthTexture.magFilter = NearestFilter;
    const target = new WebGLRenderTarget(width, height, { type, colorSpace, depthBuffer: true, stencilBuffer: layout.format === DepthStencilFormat, depthTexture, minFilter: LinearFilter, magFilter: LinearFilter, generateMipmaps: false });
    target.texture.name = 'ShoalWater.opaqueCopy';
    depthTexture.name = 'ShoalWater.opaqueDepth';
    this.withDepth = target;
    renderer.initRenderTarget(target);
    renderer.setRenderTarget(current, renderer.getActiveCubeFace(), renderer.getActiveMipmapLevel());
    renderer.state.viewport(_viewport);
    return target;
  }

  /**
   * Blits the bound framebuffer's depth over the viewport into the target's depth texture, and
   * puts the read and draw bindings back as they were (three caches them). A driver may refuse a
   * layout (formats that do not match, a multisampled source at another position): the caller
   * checks the first blit of each for a GL error.
   */
  private blitDepth(renderer: WebGLRenderer, gl: WebGL2RenderingContext, drawn: WebGLFramebuffer | null, target: WebGLRenderTarget): void {
    const read = gl.getParameter(gl.READ_FRAMEBUFFER_BINDING) as WebGLFramebuffer | null;
    const destination = (renderer.properties.get(target) as { __webglFramebuffer?: WebGLFramebuffer }).__webglFramebuffer ?? null;
    // a blit is scissored: the copy lands at the target's origin, outside the view's scissor box
    const scissor = renderer.getScissorTest();
    if (scissor) renderer.state.setScissorTest(false);
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, drawn);
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, destination);
    const x = _viewport.x;
    const y = _viewport.y;
    gl.blitFramebuffer(x, y, x + target.width, y + target.height, 0, 0, target.width, target.height, gl.DEPTH_BUFFER_BIT, gl.NEAREST);
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, drawn);
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, read);
    if (scissor) renderer.state.setScissorTest(true);
  }
}

/**
 * The depth layouts a three depth texture could copy the framebuffer being drawn into (a blit
 * needs formats that match), likeliest first: a target's, as it reports it; for the canvas, the
 * packed depth-stencil browsers give it even without a stencil (Chromium's is), then what it
 * reports, then the rest (headless-gl's emulated canvas cannot be asked). None without depth.
 */
function drawnDepthLayouts(gl: WebGL2RenderingContext): DepthLayout[] {
  const fbo = gl.getParameter(gl.DRAW_FRAMEBUFFER_BINDING) !== null;
  const layout = (type: TextureDataType, stencil: boolean): DepthLayout => ({ type, format: stencil ? DepthStencilFormat : DepthFormat });
  const all = [layout(UnsignedInt248Type, true), layout(UnsignedIntType, false), layout(FloatType, false), layout(UnsignedShortType, false), layout(FloatType, true)];
  const depthPoint = fbo ? gl.DEPTH_ATTACHMENT : gl.DEPTH;
  const stencilPoint = fbo ? gl.STENCIL_ATTACHMENT : gl.STENCIL;
  const ask = (point: number, name: number): number | null => gl.getFramebufferAttachmentParameter(gl.DRAW_FRAMEBUFFER, point, name) as number | null;
  if (!fbo) return gl.getContextAttributes()?.depth ? all : [];
  if (ask(depthPoint, gl.FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE) === gl.NONE) return [];
  const bits = ask(depthPoint, gl.FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE) ?? 0;
  if (!bits) return [];
  const float = ask(depthPoint, gl.FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE) === gl.FLOAT;
  const stencil = ask(stencilPoint, gl.FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE) !== gl.NONE && (ask(stencilPoint, gl.FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE) ?? 0) > 0;
  return [layout(float ? FloatType : bits <= 16 ? UnsignedShortType : stencil ? UnsignedInt248Type : UnsignedIntType, stencil)];
}
