import { Vector4, type WebGLRenderer } from 'three';

const _viewport = new Vector4();

/**
 * The size, in pixels, of the region the current view is drawn into — the active viewport of the
 * canvas (pixel ratio included) or of the bound render target — times `scale`, at least 1×1.
 * A split-screen view gets targets the size of its half, not of the whole canvas.
 */
export function viewTargetSize(renderer: WebGLRenderer, scale: number, size: { x: number; y: number }): void {
  renderer.getCurrentViewport(_viewport);
  size.x = Math.max(1, Math.round(_viewport.z * scale));
  size.y = Math.max(1, Math.round(_viewport.w * scale));
}

