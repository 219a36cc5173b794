// The sun's light on the lake bed under the ripples, in float64, traced forward: what
// caustics/caustics.glsl approximates backward (issue 17). Sun rays enter the water on a fine
// lattice of surface points, each carrying the power its patch of surface lets through (the
// facet's catch of the sun, cos θ over the facet's tilt, times Fresnel's transmittance), bend by
// Snell's law at the unfiltered ripple normal and are followed to the terrain itself, not a flat
// bed at the local depth. Their landing points are splatted cloud-in-cell onto a grid of the
// bed; the same lattice through flat water gives the light the bed would have without ripples,
// and the map is their ratio. Past the first focus the map folds: every layer of the fold lands,
// so the bright lines and the spread beyond them are the light's own, not a held depth.
import { fresnelTransmittance } from './optics.js';
import type { Vec3 } from './surface.js';

/** How the map is sampled: its grid, and how many lattice rays cross each of its cells per axis. */
export interface CausticMapOptions {
  /** The bed grid's cell, world units. Default 0.1 (a fifth of a 128² bench pixel's footprint on the lake bed: the splat blurs the light by about two cells). */
  cell?: number;
  /** Rays per cell per axis (the lattice spacing is cell / raysPerCell). Default 2. */
  raysPerCell?: number;
}

/** What the map needs of the scene: the surface, the sun and the bed. */
export interface CausticLight {
  /** The square of bed to light, world (x, z): it must hold all the water whose light lands there (light entering farther out is not traced). */
  bounds: { x0: number; z0: number; x1: number; z1: number };
  /** The water's plane height. */
  level: number;
  /** The unfiltered ripple normal at surface point (x, z), unit. */
  normalAt: (x: number, z: number) => Vec3;
  /** The deepest the bed lies below the plane within the bounds. */
  depth: number;
  /** Whether surface point (x, z) lies over water (the bed below the plane and inside the water's square). */
  wet: (x: number, z: number) => boolean;
  /** Unit, towards the sun. */
  sun: Vec3;
  ior: number;
  /** Where the ray from `origin` along `dir` (unit) meets the terrain, or null. */
  bedHit: (origin: Vec3, dir: Vec3) => Vec3 | null;
}

const dot = (a: Vec3, b: Vec3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

/** GLSL's refract for a unit incident and normal; null past the critical angle. */
function refracted(incident: Vec3, normal: Vec3, eta: number): Vec3 | null {
  const c = dot(normal, incident);
  const k = 1 - eta * eta * (1 - c * c);
  if (k < 0) return null;
  const s = eta * c + Math.sqrt(k);
  return [eta * incident[0] - s * normal[0], eta * incident[1] - s * normal[1], eta * incident[2] - s * normal[2]];
}

export class CausticMap {
  readonly cell: number;
  readonly columns: number;
  readonly rows: number;
  private readonly x0: number;
  private readonly z0: number;
  /** Light per cell under the ripples over that under flat water; 1 where flat water lights nothing. */
  private readonly ratio: Float64Array;
  /** The sums over the whole map of both: their quotient is the power the ripples let through over flat water's. */
  readonly rippledTotal: number;
  readonly flatTotal: number;

  constructor(light: CausticLight, options: CausticMapOptions = {}) {
    const cell = options.cell ?? 0.1;
    const per = options.raysPerCell ?? 2;
    if (!(cell > 0)) throw new RangeError(`CausticMap: cell must be > 0, got ${cell}`);
    if (!Number.isInteger(per) || per < 1) throw new RangeError(`CausticMap: raysPerCell must be an integer ≥ 1, got ${per}`);
    const { x0, z0, x1, z1 } = light.bounds;
    this.cell = cell;
    this.x0 = x0;
    this.z0 = z0;
    this.columns = Math.max(1, Math.ceil((x1 - x0) / cell));
    this.rows = Math.max(1, Math.ceil((z1 - z0) / cell));
    const rippled = new Float64Array(this.columns * this.rows);
    const flat = new Float64Array(this.columns * this.rows);
    const incident: Vec3 = [-light.sun[0], -light.sun[1], -light.sun[2]];
    const up: Vec3 = [0, 1, 0];
    const flatRay = refracted(incident, up, 1 / light.ior)!;
    const flatPower = light.sun[1] * fresnelTransmittance(light.sun[1], 1, light.ior);
    // Light entering beside the bounds lands inside them: the lattice covers the bounds widened by
    // twice the flat ray's sideways run under the deepest bed (a tilted facet's ray runs farther),
    // and what lands outside the grid is dropped.
    const spacing = cell / per;
    const margin = (2 * light.depth * Math.hypot(flatRay[0], flatRay[2])) / Math.max(-flatRay[1], 1e-3) + cell;
    const across = Math.ceil((x1 - x0 + 2 * margin) / spacing);
    const down = Math.ceil((z1 - z0 + 2 * margin) / spacing);
    let rippledTotal = 0;
    let flatTotal = 0;
    const splat = (grid: Float64Array, x: number, z: number, power: number): boolean => {
      // cloud-in-cell: the power shared bilinearly among the four cell centres around the point
      const u = (x - x0) / cell - 0.5;
      const v = (z - z0) / cell - 0.5;
      const i = Math.floor(u);
      const j = Math.floor(v);
      const fu = u - i;
      const fv = v - j;
      let landed = false;
      for (const [di, dj, w] of [[0, 0, (1 - fu) * (1 - fv)], [1, 0, fu * (1 - fv)], [0, 1, (1 - fu) * fv], [1, 1, fu * fv]] as const) {
        const ci = i + di;
        const cj = j + dj;
        if (ci < 0 || cj < 0 || ci >= this.columns || cj >= this.rows) continue;
        grid[cj * this.columns + ci]! += power * w;
        landed = true;
      }
      return landed;
    };
    for (let b = 0; b < down; b++) {
      for (let a = 0; a < across; a++) {
        const x = x0 - margin + (a + 0.5) * spacing;
        const z = z0 - margin + (b + 0.5) * spacing;
        if (!light.wet(x, z)) continue;
        const origin: Vec3 = [x, light.level - 1e-6, z];
        const flatHit = light.bedHit(origin, flatRay);
        if (flatHit && splat(flat, flatHit[0], flatHit[2], flatPower)) flatTotal += flatPower;
        const n = light.normalAt(x, z);
        const cosI = dot(n, light.sun);
        if (cosI <= 0) continue; // a facet turned from the sun catches none of it
        // (from air into water a ray always crosses: no total internal reflection)
        const ray = refracted(incident, n, 1 / light.ior)!;
        const length = Math.hypot(ray[0], ray[1], ray[2]);
        const hit = light.bedHit(origin, [ray[0] / length, ray[1] / length, ray[2] / length]);
        // the facet's catch per unit of plane: its area over the plane's (1 / n_y) times cos θ
        const power = (cosI / n[1]) * fresnelTransmittance(cosI, 1, light.ior);
        if (hit && splat(rippled, hit[0], hit[2], power)) rippledTotal += power;
      }
    }
    // where flat water lights a cell only in part (the tail of a splat, a shadow's or the grid's
    // edge), the ratio of two partial sums is noise: below half a full cell's light the cell keeps
    // even light
    const full = flatPower * per * per;
    this.ratio = new Float64Array(this.columns * this.rows);
    for (let k = 0; k < this.ratio.length; k++) this.ratio[k] = flat[k]! > 0.5 * full ? rippled[k]! / flat[k]! : 1;
    this.rippledTotal = rippledTotal;
    this.flatTotal = flatTotal;
  }

  /** The ratio at bed point (x, z), bilinear between cell centres; 1 outside the map. */
  light(x: number, z: number): number {
    const u = (x - this.x0) / this.cell - 0.5;
    const v = (z - this.z0) / this.cell - 0.5;
    if (u < -0.5 || v < -0.5 || u > this.columns - 0.5 || v > this.rows - 0.5) return 1;
    const i = Math.min(this.columns - 2, Math.max(0, Math.floor(u)));
    const j = Math.min(this.rows - 2, Math.max(0, Math.floor(v)));
    const fu = Math.min(1, Math.max(0, u - i));
    const fv = Math.min(1, Math.max(0, v - j));
    const r = this.ratio;
    const c = this.columns;
    if (this.columns < 2 || this.rows < 2) return r[0]!;
    return (r[j * c + i]! * (1 - fu) + r[j * c + i + 1]! * fu) * (1 - fv) + (r[(j + 1) * c + i]! * (1 - fu) + r[(j + 1) * c + i + 1]! * fu) * fv;
  }

  /** The ratio of cell (i, j). */
  cellRatio(i: number, j: number): number {
    return this.ratio[j * this.columns + i]!;
  }
}
