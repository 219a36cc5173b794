// Light through water, in float64: what shaders/water/absorption.glsl, absorbed.glsl and
// view-from-depth.glsl compute in float32 (Beer–Lambert; the inverse projection of a depth).
import type { Vec3 } from './surface.js';

/** Per channel, (1 − opacity) · exp(−σ · max(d, 0)): the share of light crossing `pathLength` of water. */
export function waterTransmittance(absorption: Vec3, pathLength: number, opacity: number): Vec3 {
  const d = Math.max(pathLength, 0);
  return absorption.map((sigma) => (1 - opacity) * Math.exp(-sigma * d)) as unknown as Vec3;
}

/** `seen` through water of the given transmittance: mix(scatter, seen, transmittance) per channel (water/absorbed.glsl). */
export function waterAbsorbed(seen: Vec3, scatter: Vec3, transmittance: Vec3): Vec3 {
  return [0, 1, 2].map((c) => scatter[c]! + (seen[c]! - scatter[c]!) * transmittance[c]!) as Vec3;
}

/**
 * The view-space point at texture coordinate `uv` and window depth `depth`: NDC (2uv − 1,
 * depth·scale + bias) through `inverseProjection` (16 numbers, column-major as three's), divided by w.
 */
export function viewFromDepth(uv: readonly [number, number], depth: number, ndcFromDepth: readonly [number, number], inverseProjection: ArrayLike<number>): Vec3 {
  const p = [uv[0] * 2 - 1, uv[1] * 2 - 1, depth * ndcFromDepth[0] + ndcFromDepth[1], 1];
  const m = inverseProjection;
  const out = [0, 0, 0, 0];
  for (let row = 0; row < 4; row++) for (let col = 0; col < 4; col++) out[row]! += m[col * 4 + row]! * p[col]!;
  return [out[0]! / out[3]!, out[1]! / out[3]!, out[2]! / out[3]!] as unknown as Vec3;
}
