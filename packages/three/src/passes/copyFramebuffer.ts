// renderer.copyFramebufferToTexture across the peer range: three r165 swapped its arguments to
// (texture, position); r163–r164 take (position, texture) and throw on the new order.
import { REVISION, type Texture, type Vector2, type WebGLRenderer } from 'three';

const positionFirst = Number.parseInt(REVISION, 10) < 165;

/** Copies the bound framebuffer's pixels from `position` into `texture`, in the order this three takes. */
export function copyFramebufferToTexture(renderer: WebGLRenderer, texture: Texture, position: Vector2): void {
  if (positionFirst) (renderer.copyFramebufferToTexture as unknown as (p: Vector2, t: Texture) => void).call(renderer, position, texture);
  else renderer.copyFramebufferToTexture(texture, position);
}
