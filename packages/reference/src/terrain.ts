// Float64 reference of the terrain height (Novén 2017, section 7 and eq 9) as shoal_terrainHeight
// documents it: the Gaussian with noise on its amplitude and on both spreads.
import { simplexNoiseGrad } from './simplex.js';
import { gaussian2 } from './surface.js';

export interface TerrainParameters {
  center: [number, number];
  sigma: [number, number];
  amplitude: number;
  base: number;
  noiseStrength: number;
  noiseScale: number;
  seed: number;
}

export const SHIFT_X: [number, number] = [5.31, 2.93];
export const SHIFT_Y: [number, number] = [-3.67, 6.21];

/** Height at (x, y); `noiseError` adds δ to each of the three noise values (for error bounds). */
export function terrainHeight(x: number, y: number, t: TerrainParameters, noiseError: [number, number, number] = [0, 0, 0]): number {
  const qx = x * t.noiseScale;
  const qy = y * t.noiseScale;
  const nA = simplexNoiseGrad(qx, qy, t.seed)[0] + noiseError[0];
  const nX = simplexNoiseGrad(qx + SHIFT_X[0], qy + SHIFT_X[1], t.seed)[0] + noiseError[1];
  const nY = simplexNoiseGrad(qx + SHIFT_Y[0], qy + SHIFT_Y[1], t.seed)[0] + noiseError[2];
  const s = t.noiseStrength;
  return t.base + gaussian2(x, y, t.center[0], t.center[1], t.sigma[0] * Math.exp(s * nX), t.sigma[1] * Math.exp(s * nY), t.amplitude * (1 + s * nA));
}

/** Central differences of terrainHeight: independent of the chunk's analytic gradient formula. */
export function terrainGradient(x: number, y: number, t: TerrainParameters, h = 1e-5): [number, number] {
  return [
    (terrainHeight(x + h, y, t) - terrainHeight(x - h, y, t)) / (2 * h),
    (terrainHeight(x, y + h, t) - terrainHeight(x, y - h, t)) / (2 * h),
  ];
}
