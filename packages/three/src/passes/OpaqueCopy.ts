import { FramebufferTexture, LinearFilter, NoToneMapping, SRGBColorSpace, UnsignedByteType, Vector2, Vector4, type WebGLRenderer, type WebGLRenderTarget } from 'three';

const _viewport = new Vector4();
const _position = new Vector2();

/**
 * Refraction by reuse ('reuse'): the opaque scene already drawn before the water (every opaque
 * object but the water, which draws last), copied out of the framebuffer for the refraction
 * lookup — no second scene pass. Copies the current view's viewport only, so each view of a
 * split screen refracts its own image.
 */
export class OpaqueCopy {
  texture: FramebufferTexture | null = null;

  /**
   * Whether the framebuffer being drawn can be reused: not a multisampled target (it cannot be
   * copied from), and on the canvas not tone-mapped (the copy would hold output colours; sRGB can be
   * decoded, tone mapping cannot be undone). Otherwise the caller renders the separate pass.
   */
  static canReuse(renderer: WebGLRenderer, current: WebGLRenderTarget | null): boolean {
    if (current) return current.samples === 0;
    return renderer.toneMapping === NoToneMapping;
  }

  /** Whether the copy holds sRGB-encoded colours (the shader decodes them). */
  static isEncoded(renderer: WebGLRenderer, current: WebGLRenderTarget | null): boolean {
    return current ? current.texture.colorSpace === SRGBColorSpace : renderer.outputColorSpace === SRGBColorSpace;
  }

  /** Copies the current viewport of the bound framebuffer; returns the texture. */
  copy(renderer: WebGLRenderer, current: WebGLRenderTarget | null): FramebufferTexture {
    renderer.getCurrentViewport(_viewport);
    const width = Math.max(1, _viewport.z);
    const height = Math.max(1, _viewport.w);
    // copyTexSubImage2D needs the copy's component type to match the framebuffer's.
    const type = current ? current.texture.type : UnsignedByteType;
    let texture = this.texture;
    if (!texture || texture.image.width !== width || texture.image.height !== height || texture.type !== type) {
      texture?.dispose();
      texture = new FramebufferTexture(width, height);
      texture.type = type;
      texture.name = 'ShoalWater.opaqueCopy';
      texture.minFilter = LinearFilter;
      texture.magFilter = LinearFilter;
      this.texture = texture;
    }
    renderer.copyFramebufferToTexture(texture, _position.set(_viewport.x, _viewport.y));
    return texture;
  }

  /** Frees the copy while another refraction source is in use. */
  release(): void {
    this.texture?.dispose();
    this.texture = null;
  }

  dispose(): void {
    this.release();
  }
}
