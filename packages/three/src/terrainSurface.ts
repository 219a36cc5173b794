// The terrain's surface on the CPU: the height the vertex shader displaces to (shoal_terrainHeight,
// Novén 2017 eq 9 with noise), in float64 from @shoal/reference, and the first crossing of a ray
// with it, for raycasts, physics and placement.
import type { Box3, Ray } from 'three';
import { terrainHeight, type TerrainParameters } from '@shoal/reference/terrain';
import type { TerrainUniforms } from './TerrainMaterial.js';

/** The shape the uniforms hold now (so live changes are seen). */
export function terrainParameters(u: TerrainUniforms): TerrainParameters {
  return {
    center: [u.center.value.x, u.center.value.y],
    sigma: [u.sigma.value.x, u.sigma.value.y],
    amplitude: u.amplitude.value,
    base: u.base.value,
    noiseStrength: u.noiseStrength.value,
    noiseScale: u.noiseScale.value,
    seed: u.seed.value,
  };
}

export interface SurfaceCrossing {
  /** Along the ray, in its direction's units. */
  t: number;
  /** The surface was met from above (true) or from below. */
  fromAbove: boolean;
}

/**
 * The first crossing of a ray (in the terrain's own frame; t along its direction as given) with
 * y = h(x, z) inside `box` (the terrain's square and every height it can have), within
 * t ∈ [near, far], met from the side `facing` accepts: marched in steps of `step` (shorter than
 * the surface's features, so none is stepped over), then bisected.
 */
export function firstCrossing(ray: Ray, shape: TerrainParameters, box: Box3, near: number, far: number, step: number, facing: (fromAbove: boolean) => boolean): SurfaceCrossing | null {
  const { origin: o, direction: d } = ray;
  // the box's slabs clip the interval: outside it there is no surface
  let t0 = near;
  let t1 = far;
  for (const axis of ['x', 'y', 'z'] as const) {
    const p = o[axis];
    const v = d[axis];
    const [low, high] = [box.min[axis], box.max[axis]];
    if (v === 0) {
      if (p < low || p > high) return null;
      continue;
    }
    const a = (low - p) / v;
    const b = (high - p) / v;
    t0 = Math.max(t0, Math.min(a, b));
    t1 = Math.min(t1, Math.max(a, b));
  }
  if (!(t0 <= t1)) return null;
  const above = (t: number): number => o.y + d.y * t - terrainHeight(o.x + d.x * t, o.z + d.z * t, shape);
  const dt = step / Math.hypot(d.x, d.y, d.z);
  let ta = t0;
  let fa = above(ta);
  while (ta < t1) {
    const tb = Math.min(ta + dt, t1);
    const fb = above(tb);
    if (fa !== 0 && (fb === 0 || Math.sign(fa) !== Math.sign(fb)) && facing(fa > 0)) {
      let lo = ta;
      let hi = tb;
      for (let i = 0; i < 60 && hi - lo > 1e-12 * Math.max(1, hi); i++) {
        const mid = 0.5 * (lo + hi);
        if (Math.sign(above(mid)) === Math.sign(fa)) lo = mid;
        else hi = mid;
      }
      return { t: 0.5 * (lo + hi), fromAbove: fa > 0 };
    }
    ta = tb;
    fa = fb;
  }
  return null;
}

/**
 * Every height the shape can take (|n| ≤ 1: the amplitude A(1 + s·n) lies between A(1 − s) and
 * A(1 + s), the Gaussian factor in [0, 1]) over the square of side `size`, into `target`.
 */
export function shapeBounds(shape: TerrainParameters, size: number, target: Box3): Box3 {
  const { amplitude: a, noiseStrength: s, base } = shape;
  const half = size / 2;
  target.min.set(-half, base + Math.min(0, a * (1 - s), a * (1 + s)), -half);
  target.max.set(half, base + Math.max(0, a * (1 - s), a * (1 + s)), half);
  return target;
}

/**
 * A march step no feature of the shape fits between: half a grid cell, a quarter of the
 * narrowest the Gaussian's spread can become (exp(−s) of it), and a quarter of the noise's period.
 */
export function marchStep(shape: TerrainParameters, size: number, segments: number): number {
  const narrowest = Math.min(shape.sigma[0], shape.sigma[1]) * Math.exp(-shape.noiseStrength);
  return Math.min((0.5 * size) / segments, 0.25 * narrowest, 0.25 / shape.noiseScale);
}
