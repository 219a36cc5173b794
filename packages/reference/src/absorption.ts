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

/**
 * How far a line of sight runs below the plane (n, w) (n unit; dot(n, p) + w < 0 in the water):
 * the part of the segment from `start` to `end`, or with `endless` of the ray from `start`
 * through `end`, which stays in the water for ever unless it rises to the plane (Infinity then).
 * What shaders/water/path-below.glsl computes in float32 (1e30 there for Infinity).
 */
export function waterPathBelow(start: Vec3, end: Vec3, endless: boolean, plane: readonly [number, number, number, number]): number {
  const side = (p: Vec3) => plane[0] * p[0] + plane[1] * p[1] + plane[2] * p[2] + plane[3];
  const [s0, s1] = [side(start), side(end)];
  const span = Math.hypot(end[0] - start[0], end[1] - start[1], end[2] - start[2]);
  if (endless) {
    if (s1 > s0) return s0 < 0 ? (span * -s0) / (s1 - s0) : 0;
    return s0 < 0 || s1 < s0 ? Infinity : 0;
  }
  if (s0 <= 0 && s1 <= 0) return span;
  if (s0 > 0 && s1 > 0) return 0;
  const t = s0 / (s0 - s1);
  return s0 <= 0 ? span * t : span * (1 - t);
}
