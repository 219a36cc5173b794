import { HalfFloatType, LinearFilter, UnsignedByteType, WebGLRenderTarget } from 'three';

/**
 * A pass's colour target: half-float, to keep the HDR range of a linear scene (useEightBit drops
 * to 8 bits where the renderer cannot render to half-float), linear filtering, a depth buffer, no mipmaps.
 */
export function createPassTarget(name: string): WebGLRenderTarget {
  const target = new WebGLRenderTarget(1, 1, { type: HalfFloatType, minFilter: LinearFilter, magFilter: LinearFilter, depthBuffer: true, generateMipmaps: false });
  target.texture.name = name;
  return target;
}

/** Sizes a pass target (see viewTargetSize: the view being drawn × the resolution scale); no-op when unchanged. */
export function sizePassTarget(target: WebGLRenderTarget, width: number, height: number): void {
  if (target.width !== width || target.height !== height) target.setSize(width, height);
}

/** For renderers that cannot render to half-float targets. */
export function useEightBit(target: WebGLRenderTarget): void {
  target.texture.type = UnsignedByteType;
  target.dispose();
}
