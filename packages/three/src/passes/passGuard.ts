import type { WebGLRenderer } from 'three';

/**
 * Water passes in progress, per renderer: a surface drawn inside another surface's pass draws with
 * the textures it has instead of starting passes of its own (no recursion, no feedback loop).
 * Keyed by renderer, so two renderers in one process never see each other's passes.
 */
const depths = new WeakMap<WebGLRenderer, number>();

export function insidePasses(renderer: WebGLRenderer): boolean {
  return (depths.get(renderer) ?? 0) > 0;
}

/** Marks a pass as begun on `renderer`; pair with endPass in a finally. */
export function beginPass(renderer: WebGLRenderer): void {
  depths.set(renderer, (depths.get(renderer) ?? 0) + 1);
}

export function endPass(renderer: WebGLRenderer): void {
  depths.set(renderer, Math.max(0, (depths.get(renderer) ?? 0) - 1));
}
