// The shore's foam, in float64: what shaders/water/shore-foam.glsl computes in float32.
import { simplexNoiseGrad } from './simplex.js';
import { smoothstep } from './surface.js';

/** Foam cells per ripple cell, and the pattern's drift against the ripples' slice (SHOAL_FOAM_SCALE, SHOAL_FOAM_DRIFT). */
export const FOAM_SCALE = 6;
export const FOAM_DRIFT = 1.7;

/** The share of the water foam covers at ripple noise point (qx, qy), slice t, shore band in [0, 1], pixel footprint (noise cells), cover `amount`. */
export function shoreFoam(qx: number, qy: number, t: number, band: number, footprint: number, amount: number): number {
  const cells = footprint * FOAM_SCALE;
  const n = simplexNoiseGrad(qx * FOAM_SCALE, qy * FOAM_SCALE, t * FOAM_DRIFT + 11)[0] / (1 + 4 * cells * cells);
  return amount * smoothstep(-0.2, 0.2, n + 2 * band - 1.2);
}
