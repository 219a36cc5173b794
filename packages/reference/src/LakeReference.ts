// A float64 ray tracer of the lake scene: the ground truth the GPU configurations are measured
// against. Same functions as the shaders (written independently, in ./), but none of their
// approximations: exact Fresnel (eqs 2–4), the reflected ray traced against the terrain and the
// sky, the refracted ray bent by Snell's law and traced to the lake bed, the terrain's true
// height function instead of a mesh, the water's normals without any footprint filter (what the
// filter must converge to), Beer–Lambert absorption (when the scene has it) over the length of
// each path the light travels in water, caustics on the bed (when the scene has them) from the
// sun's rays traced forward through the ripples (./causticMap.ts), and 2×2 samples per water pixel. The water's composite is
// ./waterShade.ts, the mirror of shaders/water/shade.glsl.
import { fbmGrad } from './simplex.js';
import { normalize, perturbNormal, phong, skyColor, terrainColor, type Vec3 } from './surface.js';
import { terrainHeight, type TerrainParameters } from './terrain.js';
import { waterAbsorbed, waterTransmittance } from './absorption.js';
import { waterShade } from './waterShade.js';
import { CausticMap, type CausticMapOptions } from './causticMap.js';

export interface ReferenceScene {
  terrain: TerrainParameters & { size: number; shoreHeight: number; shoreBlend: number; colorNoiseScale: number; detailStrength: number; grass: Vec3; mud: Vec3; sand: Vec3; ambient: Vec3 };
  water: {
    size: number; level: number; rippleScale: number; rippleSpeed: number; ripplePeriod: number; normalStrength: number; ior: number; waterColor: Vec3; waterOpacity: number; shininess: number; specularStrength: number; time: number; octaves: number;
    /** Beer–Lambert extinction per unit length per channel (absent: none), over every path the light travels in water. */
    absorption?: Vec3;
    /** Caustics on the bed (absent: even light), in [0, 1] of the way from even light to the focused sun, as Terrain.setCaustics's strength. */
    caustics?: number;
    /** The water not drawn (absent: drawn): the camera's rays pass its plane unbent and unabsorbed, while the sun's light on the bed stays the ripples' (the caustics): the bed's light judged alone. Pixels whose ray crosses the square before the terrain are still marked as water. */
    hidden?: boolean;
  };
  sky: { horizon: Vec3; zenith: Vec3; sun: Vec3; sunColor: Vec3 };
  camera: { position: Vec3; /** column-major 4×4: clip → world direction basis */ inverseViewProjection: number[] };
}

export interface ReferenceImage {
  width: number;
  height: number;
  /** linear RGB, float64, top-down */
  linear: Float64Array;
  /** 1 where the camera ray meets the water first */
  waterMask: Uint8Array;
}

const add = (a: Vec3, b: Vec3): Vec3 => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const scale = (a: Vec3, s: number): Vec3 => [a[0] * s, a[1] * s, a[2] * s];
const dot = (a: Vec3, b: Vec3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const distance = (a: Vec3, b: Vec3): number => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

/** GLSL's refract(I, N, eta), or null past the critical angle. */
export function refractRay(incident: Vec3, normal: Vec3, eta: number): Vec3 | null {
  const c = dot(normal, incident);
  const k = 1 - eta * eta * (1 - c * c);
  if (k < 0) return null;
  return add(scale(incident, eta), scale(normal, -(eta * c + Math.sqrt(k))));
}

/** I − 2(N·I)N. */
export const reflectRay = (incident: Vec3, normal: Vec3): Vec3 => add(incident, scale(normal, -2 * dot(normal, incident)));

export class LakeReference {
  private readonly grid: Float64Array;
  private readonly cells: number;
  private readonly half: number;
  /** Above this height nothing of the terrain stands (the grid's highest point, with a margin for what lies between its nodes). */
  private readonly top: number;
  /** The sun's light on the bed under the ripples (null: the scene has no caustics). */
  readonly caustics: CausticMap | null = null;

  constructor(private readonly scene: ReferenceScene, gridCells = 1024, causticOptions: CausticMapOptions = {}) {
    // A fine height grid speeds up the ray march; every hit is then refined on the true function.
    this.cells = gridCells;
    this.half = scene.terrain.size / 2;
    this.grid = new Float64Array((gridCells + 1) * (gridCells + 1));
    for (let j = 0; j <= gridCells; j++) {
      for (let i = 0; i <= gridCells; i++) {
        this.grid[j * (gridCells + 1) + i] = this.height(-this.half + (i / gridCells) * scene.terrain.size, -this.half + (j / gridCells) * scene.terrain.size);
      }
    }
    // the grid's highest node, raised by the most a true height can exceed its grid cell (a
    // generous slope bound × the cell's half diagonal), so rays above it can stop marching
    let top = -Infinity;
    for (const h of this.grid) top = Math.max(top, h);
    this.top = top + 4 * (scene.terrain.size / gridCells);
    const strength = scene.water.caustics;
    if (strength !== undefined && !(strength >= 0 && strength <= 1)) throw new RangeError(`LakeReference: water.caustics must be in [0, 1], got ${strength}`);
    if (strength !== undefined) this.caustics = this.causticMap(causticOptions);
  }

  /** The caustics over every bed node under the water (see ./causticMap.ts). */
  private causticMap(options: CausticMapOptions): CausticMap {
    const w = this.scene.water;
    const cells = this.cells;
    const node = (k: number): number => -this.half + (k / cells) * this.scene.terrain.size;
    const inSquare = (x: number, z: number): boolean => Math.abs(x) <= w.size / 2 && Math.abs(z) <= w.size / 2;
    const bounds = { x0: Infinity, z0: Infinity, x1: -Infinity, z1: -Infinity };
    let deepest = 0;
    for (let j = 0; j <= cells; j++) {
      for (let i = 0; i <= cells; i++) {
        const h = this.grid[j * (cells + 1) + i]!;
        if (h >= w.level || !inSquare(node(i), node(j))) continue;
        bounds.x0 = Math.min(bounds.x0, node(i));
        bounds.x1 = Math.max(bounds.x1, node(i));
        bounds.z0 = Math.min(bounds.z0, node(j));
        bounds.z1 = Math.max(bounds.z1, node(j));
        deepest = Math.max(deepest, w.level - h);
      }
    }
    if (deepest === 0) throw new RangeError('LakeReference: water.caustics is set, but no bed lies under the water');
    // a grid cell's width around the wet nodes: the true shore lies between nodes
    const pad = this.scene.terrain.size / cells;
    return new CausticMap({
      bounds: { x0: bounds.x0 - pad, z0: bounds.z0 - pad, x1: bounds.x1 + pad, z1: bounds.z1 + pad },
      level: w.level,
      depth: deepest,
      normalAt: (x, z) => this.waterNormal(x, z),
      wet: (x, z) => inSquare(x, z) && this.height(x, z) < w.level,
      sun: this.scene.sky.sun,
      ior: w.ior,
      bedHit: (origin, dir) => {
        const t = this.traceTerrain(origin, dir);
        return t === Infinity ? null : add(origin, scale(dir, t));
      },
    }, options);
  }

  /** The sun's light at terrain point p over even light: the caustics, by the scene's strength, under the water's square; 1 elsewhere. */
  private sunlightAt(p: Vec3): number {
    const w = this.scene.water;
    if (!this.caustics || p[1] >= w.level || Math.abs(p[0]) > w.size / 2 || Math.abs(p[2]) > w.size / 2) return 1;
    return 1 + w.caustics! * (this.caustics.light(p[0], p[2]) - 1);
  }

  height(x: number, z: number): number {
    return terrainHeight(x, z, this.scene.terrain);
  }

  private gridHeight(x: number, z: number): number {
    const u = ((x + this.half) / this.scene.terrain.size) * this.cells;
    const v = ((z + this.half) / this.scene.terrain.size) * this.cells;
    const i = Math.min(this.cells - 1, Math.max(0, Math.floor(u)));
    const j = Math.min(this.cells - 1, Math.max(0, Math.floor(v)));
    const fu = u - i;
    const fv = v - j;
    const row = this.cells + 1;
    const g = this.grid;
    return (g[j * row + i]! * (1 - fu) + g[j * row + i + 1]! * fu) * (1 - fv) + (g[(j + 1) * row + i]! * (1 - fu) + g[(j + 1) * row + i + 1]! * fu) * fv;
  }

  /** Distance along the ray to the terrain, or Infinity. */
  traceTerrain(origin: Vec3, dir: Vec3, maxT = 1000): number {
    // the ray's span over the terrain's square
    let t0 = 0;
    let t1 = maxT;
    for (const axis of [0, 2] as const) {
      if (Math.abs(dir[axis]) < 1e-12) {
        if (Math.abs(origin[axis]) > this.half) return Infinity;
        continue;
      }
      const a = (-this.half - origin[axis]) / dir[axis];
      const b = (this.half - origin[axis]) / dir[axis];
      t0 = Math.max(t0, Math.min(a, b));
      t1 = Math.min(t1, Math.max(a, b));
    }
    // the part of the ray below the terrain's top: above it, nothing can be hit
    if (Math.abs(dir[1]) > 1e-12) {
      const tTop = (this.top - origin[1]) / dir[1];
      if (dir[1] > 0) t1 = Math.min(t1, tTop);
      else t0 = Math.max(t0, tTop);
    } else if (origin[1] > this.top) return Infinity;
    if (t0 >= t1) return Infinity;
    const step = this.scene.terrain.size / this.cells / 2;
    let previous = t0;
    let above = origin[1] + dir[1] * t0 - this.gridHeight(origin[0] + dir[0] * t0, origin[2] + dir[2] * t0);
    if (above < 0) return t0;
    for (let t = t0 + step; t <= t1 + step; t += step) {
      const tt = Math.min(t, t1);
      const d = origin[1] + dir[1] * tt - this.gridHeight(origin[0] + dir[0] * tt, origin[2] + dir[2] * tt);
      if (d < 0) {
        // refine on the true height: bisection between the last point above and this one
        let lo = previous;
        let hi = tt;
        for (let k = 0; k < 16; k++) {
          const mid = (lo + hi) / 2;
          const p: Vec3 = add(origin, scale(dir, mid));
          if (p[1] - this.height(p[0], p[2]) < 0) hi = mid;
          else lo = mid;
        }
        return (lo + hi) / 2;
      }
      previous = tt;
      above = d;
      if (tt === t1) break;
    }
    return Infinity;
  }

  /** Phong-lit terrain colour at a point on it, seen from direction toEye (unit). */
  shadeTerrain(p: Vec3, toEye: Vec3): Vec3 {
    const t = this.scene.terrain;
    const s = this.scene.sky;
    const e = 1e-4;
    const hx = (this.height(p[0] + e, p[2]) - this.height(p[0] - e, p[2])) / (2 * e);
    const hz = (this.height(p[0], p[2] + e) - this.height(p[0], p[2] - e)) / (2 * e);
    const detail = fbmGrad(p[0] * t.colorNoiseScale, p[2] * t.colorNoiseScale, t.seed, 3, 2, 0.5);
    const albedo = terrainColor(p[1], t.shoreHeight, t.shoreBlend, 0.45 * detail[0], t.grass, t.mud, t.sand);
    const g: Vec3 = [-t.detailStrength * t.colorNoiseScale * detail[1], 0, -t.detailStrength * t.colorNoiseScale * detail[2]];
    const n = perturbNormal(normalize([-hx, 1, -hz]), g);
    const direct = scale(s.sunColor, this.sunlightAt(p));
    return phong(n, s.sun, toEye, albedo, albedo, [0.03, 0.03, 0.03], 24, t.ambient, direct, direct);
  }

  /** Colour seen along a ray leaving the water: terrain or sky. */
  private traceOut(origin: Vec3, dir: Vec3): Vec3 {
    return this.seenAlong(origin, dir, this.traceTerrain(origin, dir));
  }

  /** What a ray meets at distance t along it (Infinity: nothing, the sky), unabsorbed. */
  private seenAlong(origin: Vec3, dir: Vec3, t: number): Vec3 {
    if (t === Infinity) return skyColor(dir, this.scene.sky.sun, this.scene.sky.horizon, this.scene.sky.zenith, this.scene.sky.sunColor);
    return this.shadeTerrain(add(origin, scale(dir, t)), scale(dir, -1));
  }

  /** `seen` at the end of `pathLength` of water: Beer–Lambert's share of it, the rest the water's colour (unchanged without absorption). */
  private absorbed(seen: Vec3, pathLength: number): Vec3 {
    const sigma = this.scene.water.absorption;
    return sigma ? waterAbsorbed(seen, this.scene.water.waterColor, waterTransmittance(sigma, pathLength, 0)) : seen;
  }

  /** Colour along a ray under the water, started just off the surface point `surface`: the lake bed it meets (seen through the water from there); meeting nothing, deep water where the water absorbs (all of an endless path), else the sky's lower half along it (nothing dims it: what the shaders' background shows there). */
  private traceUnderwater(origin: Vec3, dir: Vec3, surface: Vec3): Vec3 {
    const t = this.traceTerrain(origin, dir);
    if (t === Infinity) return this.scene.water.absorption ? this.scene.water.waterColor : skyColor(dir, this.scene.sky.sun, this.scene.sky.horizon, this.scene.sky.zenith, this.scene.sky.sunColor);
    const bed = add(origin, scale(dir, t));
    return this.absorbed(this.shadeTerrain(bed, scale(dir, -1)), distance(bed, surface));
  }

  /** The water's normal at a point: the fBm bump at the looped ripple clock (as the shader). */
  waterNormal(x: number, z: number): Vec3 {
    const w = this.scene.water;
    const radius = (w.ripplePeriod * w.rippleSpeed) / (2 * Math.PI);
    const angle = 2 * Math.PI * ((w.time / w.ripplePeriod) % 1);
    const fbm = fbmGrad(x * w.rippleScale + radius * (Math.cos(angle) - 1), z * w.rippleScale, radius * Math.sin(angle), w.octaves, 2, 0.5);
    return perturbNormal([0, 1, 0], [-w.normalStrength * w.rippleScale * fbm[1], 0, -w.normalStrength * w.rippleScale * fbm[2]]);
  }

  /** The colour along one camera ray, and whether it met the water first. */
  tracePrimary(origin: Vec3, dir: Vec3): { colour: Vec3; water: boolean } {
    const w = this.scene.water;
    const tTerrain = this.traceTerrain(origin, dir);
    const tWater = Math.abs(dir[1]) > 1e-12 ? (w.level - origin[1]) / dir[1] : Infinity;
    const onWater = tWater > 0 && tWater < tTerrain && (() => {
      const p = add(origin, scale(dir, tWater));
      return Math.abs(p[0]) <= w.size / 2 && Math.abs(p[2]) <= w.size / 2;
    })();
    const below = origin[1] < w.level;
    if (w.hidden) return { colour: this.seenAlong(origin, dir, tTerrain), water: onWater };
    if (!onWater) {
      const seen = this.seenAlong(origin, dir, tTerrain);
      // from below, what is met is seen through the water up to it, or up to the plane, where the
      // ray leaves the water beside the square
      return { colour: below ? this.absorbed(seen, tWater > 0 ? Math.min(tTerrain, tWater) : tTerrain) : seen, water: false };
    }
    const p = add(origin, scale(dir, tWater));
    const toEye = scale(dir, -1);
    // Seen from below, the surface's normal on the viewer's side points down (as the shader flips it).
    let n = this.waterNormal(p[0], p[2]);
    if (below) n = scale(n, -1);
    if (dot(n, toEye) < 1e-3) {
      // the shader's face-viewer rule (surface/face-viewer.glsl) is part of the model
      const c = dot(n, toEye);
      const tangent = normalize(add(n, scale(toEye, -c)));
      n = add(scale(tangent, Math.sqrt(1 - 1e-6)), scale(toEye, 1e-3));
    }
    const side: Vec3 = [0, below ? -1e-4 : 1e-4, 0];
    const beyond: Vec3 = [0, below ? 1e-4 : -1e-4, 0];
    // The reflected ray stays on the viewer's side: in the air, terrain or sky; under the water,
    // the lake bed (or, meeting nothing, deep water where it absorbs, else the sky's lower half).
    const mirrored = normalize(reflectRay(dir, n));
    // A tilted facet can send the reflected ray across the mean plane (into the water from above,
    // out of it from below): it meets the surface again, at grazing incidence, beside this point,
    // and what is reflected there goes on mirrored in the plane; waterShade weighs that share.
    const crosses = below ? mirrored[1] > 0 : mirrored[1] < 0;
    const onward: Vec3 = crosses ? [mirrored[0], -mirrored[1], mirrored[2]] : mirrored;
    const reflected = below ? this.traceUnderwater(add(p, side), onward, p) : this.traceOut(add(p, side), onward);
    // The refracted ray (Snell; none past the critical angle, where the reflectance is 1): from
    // above, down to the lake bed or deep water; from below, up into the air (Snell's window).
    const n1 = below ? w.ior : 1;
    const n2 = below ? 1 : w.ior;
    const bent = refractRay(dir, n, n1 / n2);
    let behind = w.waterColor;
    let transmittance = 0;
    if (bent) {
      const ray = normalize(bent);
      if (below) {
        behind = this.traceOut(add(p, beyond), ray);
        transmittance = 1 - w.waterOpacity;
      } else {
        const t = this.traceTerrain(add(p, beyond), ray);
        // nothing met beyond the surface is deep water: nothing of it transmitted
        if (t !== Infinity) {
          const hit = add(add(p, beyond), scale(ray, t));
          const bed = this.shadeTerrain(hit, scale(ray, -1));
          if (w.absorption) {
            // Beer–Lambert over the refracted ray's own path to the bed (with waterOpacity's constant share)
            behind = waterAbsorbed(bed, w.waterColor, waterTransmittance(w.absorption, distance(hit, p), w.waterOpacity));
            transmittance = 1;
          } else {
            behind = bed;
            transmittance = 1 - w.waterOpacity;
          }
        }
      }
    }
    const s = this.scene.sky;
    const colour = waterShade({ facing: n, toEye, planeNormal: [0, 1, 0], below, ior: w.ior, exactFresnel: true, reflected, behind, transmittance, waterColor: w.waterColor, sunDirection: s.sun, sunColor: s.sunColor, specular: w.specularStrength, shininess: w.shininess, slopeVariance: 0 });
    // from below, all the surface shows reaches the eye through the water between
    return { colour: below ? this.absorbed(colour, tWater) : colour, water: true };
  }

  /** The camera ray through image point (sx, sy) of a width × height view, in pixels from the top left. */
  primaryRay(sx: number, sy: number, width: number, height: number): Vec3 {
    const m = this.scene.camera.inverseViewProjection;
    const o = this.scene.camera.position;
    const x = (sx / width) * 2 - 1;
    const y = 1 - (sy / height) * 2;
    // unproject (x, y, 1) (far plane) with the column-major inverse view-projection
    const px = m[0]! * x + m[4]! * y + m[8]! + m[12]!;
    const py = m[1]! * x + m[5]! * y + m[9]! + m[13]!;
    const pz = m[2]! * x + m[6]! * y + m[10]! + m[14]!;
    const pw = m[3]! * x + m[7]! * y + m[11]! + m[15]!;
    return normalize([px / pw - o[0], py / pw - o[1], pz / pw - o[2]]);
  }

  /** The colour seen through image point (sx, sy) of a width × height view, and whether the water is met first. */
  sample(sx: number, sy: number, width: number, height: number): { colour: Vec3; water: boolean } {
    return this.tracePrimary(this.scene.camera.position, this.primaryRay(sx, sy, width, height));
  }

  /**
   * Renders width × height with 2×2 samples on water pixels (a quick look; see renderConverged for
   * ground truth); progress(done, total) after each row.
   */
  render(width: number, height: number, progress?: (done: number, total: number) => void): ReferenceImage {
    const linear = new Float64Array(width * height * 3);
    const waterMask = new Uint8Array(width * height);
    for (let j = 0; j < height; j++) {
      for (let i = 0; i < width; i++) {
        const centre = this.sample(i + 0.5, j + 0.5, width, height);
        let colour = centre.colour;
        if (centre.water) {
          colour = [0, 0, 0];
          for (const [dx, dy] of [[0.25, 0.25], [0.75, 0.25], [0.25, 0.75], [0.75, 0.75]] as const) colour = add(colour, scale(this.sample(i + dx, j + dy, width, height).colour, 0.25));
        }
        linear.set(colour, (j * width + i) * 3);
        waterMask[j * width + i] = centre.water ? 1 : 0;
      }
      progress?.(j + 1, height);
    }
    return { width, height, linear, waterMask };
  }
}

/** Linear → 8-bit sRGB, the encoding three's output applies. */
export function encodeSRGB(image: ReferenceImage): Uint8Array {
  const out = new Uint8Array(image.width * image.height * 4);
  for (let k = 0; k < image.width * image.height; k++) {
    for (let c = 0; c < 3; c++) {
      const v = Math.min(1, Math.max(0, image.linear[k * 3 + c]!));
      out[k * 4 + c] = Math.round(255 * (v <= 0.0031308 ? 12.92 * v : 1.055 * v ** (1 / 2.4) - 0.055));
    }
    out[k * 4 + 3] = 255;
  }
  return out;
}
