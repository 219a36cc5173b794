import { DepthTexture, HalfFloatType, LinearFilter, UnsignedByteType, WebGLRenderTarget } from 'three';

/**
 * What a pass that draws into a colour target of its own shares: the target — half-float, to keep
 * the HDR range of a linear scene (useEightBit drops to 8 bits where the renderer cannot render to
 * half-float), linear filtering, a depth buffer, no mipmaps — its sizing and its disposal.
 */
export abstract class TargetPass {
  readonly target: WebGLRenderTarget;

  constructor(name: string) {
    this.target = new WebGLRenderTarget(1, 1, { type: HalfFloatType, minFilter: LinearFilter, magFilter: LinearFilter, depthBuffer: true, generateMipmaps: false });
    this.target.texture.name = name;
  }

  /** Whether the target keeps its depth as a texture (for the shader to read); a change makes the target anew. */
  get keepsDepth(): boolean {
    return this.target.depthTexture !== null;
  }
  set keepsDepth(on: boolean) {
    if (on === this.keepsDepth) return;
    if (on) this.target.depthTexture = new DepthTexture(this.target.width, this.target.height);
    else {
      this.target.depthTexture!.dispose();
      this.target.depthTexture = null;
    }
    this.target.dispose();
    this.remade();
  }

  /** After keepsDepth made the target anew: what the pass drew into it is gone. */
  protected remade(): void {}

  /** Sizes the target (see viewTargetSize: the view being drawn × the resolution scale); no-op when unchanged. */
  setSize(width: number, height: number): void {
    if (this.target.width !== width || this.target.height !== height) this.target.setSize(width, height);
  }

  /** For renderers that cannot render to half-float targets. */
  useEightBit(): void {
    this.target.texture.type = UnsignedByteType;
    this.target.dispose();
  }

  dispose(): void {
    this.target.dispose();
  }
}
