import { Vector4, type Renderer } from 'three/webgpu';

const _viewport = new Vector4();

/**
 * The size, in pixels, of the view being drawn — the bound render target's viewport, or the
 * canvas's times its pixel ratio (what three's `viewport` node holds) — times `scale`, at least
 * 1×1. A split-screen view, or an app's target unlike the canvas, gets passes the size it shows.
 */
export function viewSize(renderer: Renderer, scale: number, size: { x: number; y: number }): void {
  viewRectangle(renderer, _viewport);
  size.x = Math.max(1, Math.round(Math.floor(_viewport.z) * scale));
  size.y = Math.max(1, Math.round(Math.floor(_viewport.w) * scale));
}

/** The view being drawn, in pixels: the bound render target's viewport, or the canvas's times its pixel ratio. */
export function viewRectangle(renderer: Renderer, out: Vector4): Vector4 {
  const target = renderer.getRenderTarget();
  return target ? out.copy(target.viewport) : renderer.getViewport(out).multiplyScalar(renderer.getPixelRatio());
}
