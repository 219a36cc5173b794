// The reference's caustics (@shoal/reference's CausticMap: the sun's rays traced forward and
// splatted on the bed) against two independent models of the same light: the power the rippled
// surface lets through, averaged over the surface by itself, and, before the first focus, the
// backward map's 1 / |det J| at each bed point. Then the lake tracer's use of it.
import { createLakeScene } from '@shoal/three';
import { CausticMap, LakeReference, fbmGrad, fresnelTransmittance, perturbNormal, refractRay, type CausticLight, type Vec3 } from '@shoal/reference';
import { referenceSceneFromLake } from '@shoal/bench';

const unit = (v: Vec3): Vec3 => v.map((c) => c / Math.hypot(...v)) as Vec3;
// the lake's ripples in noise cells (normalStrength 0.12 at rippleScale 0.35, three octaves) under
// the bench's sun (56° from the zenith)
const SLOPE = 0.12 * 0.35;
const SUN = unit([0.451, 0.551, -0.702]);
const IOR = 1.333;
const SLICE = 1.3;
const normalAt = (x: number, z: number): Vec3 => {
  const g = fbmGrad(x, z, SLICE, 3, 2, 0.5);
  return perturbNormal([0, 1, 0], [-SLOPE * g[1], 0, -SLOPE * g[2]]);
};
// a square of flat bed at `depth` below the plane (noise cells), 6 cells wide
const PATCH = { x0: 0, z0: 0, x1: 6, z1: 6 };
function flatBed(depth: number): CausticLight {
  return {
    bounds: PATCH,
    level: 0,
    depth,
    normalAt,
    wet: () => true,
    sun: SUN,
    ior: IOR,
    bedHit: (origin, dir) => (dir[1] < 0 ? [origin[0] + (dir[0] * -depth) / dir[1], -depth, origin[2] + (dir[2] * -depth) / dir[1]] : null),
  };
}
/** The sun's power through the rippled surface per unit of plane over flat water's, at (x, z): cos θ over the facet's tilt, times Fresnel's transmittance. */
function power(x: number, z: number): number {
  const n = normalAt(x, z);
  const cosI = Math.max(0, n[0] * SUN[0] + n[1] * SUN[1] + n[2] * SUN[2]);
  return ((cosI / n[1]) * fresnelTransmittance(cosI, 1, IOR)) / (SUN[1] * fresnelTransmittance(SUN[1], 1, IOR));
}
// the first focus for this light lies at about 0.13–0.15 noise cells (caustics/caustics.glsl:
// 0.0275–0.030 over slope · s · 7, s ≈ 0.70 here): half of that, and about nine times it
const SHALLOW = 0.07;
const DEEP = 1.2;

/** Mean of the map over the cells at least `inset` (noise cells) inside the patch. */
function interiorMean(map: CausticMap, inset: number): number {
  let sum = 0;
  let n = 0;
  for (let j = 0; j < map.rows; j++) {
    for (let i = 0; i < map.columns; i++) {
      const x = (i + 0.5) * map.cell;
      const z = (j + 0.5) * map.cell;
      if (x < inset || z < inset || x > PATCH.x1 - inset || z > PATCH.z1 - inset) continue;
      sum += map.cellRatio(i, j);
      n++;
    }
  }
  return sum / n;
}

describe('the reference\'s caustics, traced forward (issue 17)', () => {
  /** The power the ripples let through, averaged over the surface on its own: a 200² grid over the part of it whose light lands on the inner square under flat water. */
  function through(depth: number): number {
    const ray = refractRay([-SUN[0], -SUN[1], -SUN[2]], [0, 1, 0], 1 / IOR)!;
    const [sx, sz] = [(depth * ray[0]) / -ray[1], (depth * ray[2]) / -ray[1]];
    const k = 200;
    let sum = 0;
    for (let i = 0; i < k; i++) for (let j = 0; j < k; j++) sum += power(1 - sx + ((i + 0.5) * 4) / k, 1 - sz + ((j + 0.5) * 4) / k);
    return sum / (k * k);
  }

  it.each([
    ['before the first focus', SHALLOW],
    ['nine times the first focus deep, past the folds', DEEP],
  ])('conserves the light %s: the bed\'s mean light is the power the surface lets through, within 0.5%%', (_, depth) => {
    const map = new CausticMap(flatBed(depth), { cell: 0.02, raysPerCell: 2 });
    // the light moves sideways by at most a ray's run under this depth: an inset of one noise cell keeps what enters and leaves the inner square in balance
    const mean = interiorMean(map, 1);
    expect(Math.abs(mean - through(depth))).toBeLessThan(0.005);
    // and the ripples do move it: well away from even light in places
    let spread = 0;
    for (let j = 0; j < map.rows; j++) for (let i = 0; i < map.columns; i++) spread = Math.max(spread, Math.abs(map.cellRatio(i, j) - 1));
    expect(spread).toBeGreaterThan(0.2);
  });

  it('lets through what the surface catches: its facets\' catch averages to the flat plane\'s (the projected area), within 0.3%', () => {
    // an identity of a height field, not of the map's code: the mean of cos θ / n_y over the plane is the sun's height
    const k = 300;
    let catchSum = 0;
    for (let i = 0; i < k; i++) {
      for (let j = 0; j < k; j++) {
        const n = normalAt(((i + 0.5) * 6) / k, ((j + 0.5) * 6) / k);
        catchSum += (n[0] * SUN[0] + n[1] * SUN[1] + n[2] * SUN[2]) / n[1];
      }
    }
    expect(Math.abs(catchSum / (k * k) / SUN[1] - 1)).toBeLessThan(0.003);
  });

  it('before the first focus it is the backward map\'s light, power / |det J| at each bed point: blocks of the bed within 2%', () => {
    const depth = SHALLOW;
    const cell = 0.02;
    const map = new CausticMap(flatBed(depth), { cell, raysPerCell: 2 });
    const run = (x: number, z: number): [number, number] => {
      const ray = refractRay([-SUN[0], -SUN[1], -SUN[2]], normalAt(x, z), 1 / IOR)!;
      return [ray[0] / -ray[1], ray[2] / -ray[1]];
    };
    /** The backward light at bed point (qx, qz): the surface point whose ray lands there (a fixed point), its power over the map's Jacobian. */
    const backward = (qx: number, qz: number): number => {
      let [x, z] = [qx, qz];
      for (let k = 0; k < 40; k++) {
        const [dx, dz] = run(x, z);
        [x, z] = [qx - depth * dx, qz - depth * dz];
      }
      // a fixed point, one to one here (before the first focus)
      const [rx, rz] = run(x, z);
      expect(Math.hypot(x + depth * rx - qx, z + depth * rz - qz)).toBeLessThan(1e-9);
      const h = 1e-5;
      const [ax, az] = run(x + h, z).map((v, c) => (v - run(x - h, z)[c]!) / (2 * h));
      const [bx, bz] = run(x, z + h).map((v, c) => (v - run(x, z - h)[c]!) / (2 * h));
      const det = (1 + depth * ax!) * (1 + depth * bz!) - depth * az! * depth * bx!;
      expect(det).toBeGreaterThan(0);
      return power(x, z) / det;
    };
    // blocks of 10 × 10 cells (0.2 noise cells, about the finest ripple's half wavelength), inside the patch
    const block = 10;
    let worst = 0;
    let moved = 0;
    for (let bj = 10; bj < 20; bj++) {
      for (let bi = 10; bi < 20; bi++) {
        let forward = 0;
        let back = 0;
        for (let j = 0; j < block; j++) {
          for (let i = 0; i < block; i++) {
            forward += map.cellRatio(bi * block + i, bj * block + j);
            back += backward((bi * block + i + 0.5) * cell, (bj * block + j + 0.5) * cell);
          }
        }
        worst = Math.max(worst, Math.abs(forward - back) / (block * block));
        moved = Math.max(moved, Math.abs(back / (block * block) - 1));
      }
    }
    expect(worst).toBeLessThan(0.02);
    // the blocks differ from even light by far more than that
    expect(moved).toBeGreaterThan(0.1);
  });

  // The bench's map (CausticMap's default cell, 0.1, and two rays per cell per axis; at the lake's
  // rippleScale 0.35, 0.035 noise cells) against one at half its cell: its own sampling error, over
  // squares of half a world unit (0.175 noise cells, about a 128² bench pixel's footprint on the
  // lake bed), under the lake's ripples over a flat bed. Measured: before the first focus 0.25% on
  // average and 1.2% at worst; 1.2 noise cells deep (3.4 units), past the folds, where bright lines
  // cross a square, 1.6% and 17% (halving the cell again: 0.56% and 9.5%, so it converges, the
  // worst square as the cell); at the lake's deepest (1.6 noise cells) 1.7% and 18%.
  it.each([
    ['before the first focus', '1%', '2%', SHALLOW, 0.01, 0.02],
    ['3.4 units deep, past the folds', '2.5%', '25%', DEEP, 0.025, 0.25],
    ['at the lake\'s deepest, 4.6 units', '2.5%', '25%', 1.6, 0.025, 0.25],
  ])('at the bench\'s cell, %s, it is the map at half that cell over squares of half a unit: within %s on average, %s at worst', (_, _mean, _worst, depth, meanBound, worstBound) => {
    const cell = new CausticMap({ ...flatBed(depth), bounds: { x0: 0, z0: 0, x1: 0.1, z1: 0.1 } }).cell * 0.35;
    const square = 5;
    const coarse = new CausticMap(flatBed(depth), { cell });
    const fine = new CausticMap(flatBed(depth), { cell: cell / 2 });
    const squareMean = (map: CausticMap, i0: number, j0: number, n: number): number => {
      let sum = 0;
      for (let j = j0; j < j0 + n; j++) for (let i = i0; i < i0 + n; i++) sum += map.cellRatio(i, j);
      return sum / (n * n);
    };
    let [worst, total, moved, squares] = [0, 0, 0, 0];
    // a noise cell's inset from the patch's edge (light entering beyond it is not traced)
    const first = Math.ceil(1 / cell / square);
    const last = Math.floor((PATCH.x1 - 1) / cell / square);
    for (let bj = first; bj < last; bj++) {
      for (let bi = first; bi < last; bi++) {
        const a = squareMean(coarse, bi * square, bj * square, square);
        const b = squareMean(fine, 2 * bi * square, 2 * bj * square, 2 * square);
        worst = Math.max(worst, Math.abs(a - b) / b);
        total += Math.abs(a - b) / b;
        moved = Math.max(moved, Math.abs(b - 1));
        squares++;
      }
    }
    expect(squares).toBeGreaterThan(400);
    expect(total / squares).toBeLessThan(meanBound);
    expect(worst).toBeLessThan(worstBound);
    // the squares differ from even light by far more than that (measured 0.47, 2.6 and 3.3)
    expect(moved).toBeGreaterThan(0.3);
  });

  it('refuses a cell that is not positive and a ray count that is not a whole number ≥ 1, by name', () => {
    expect(() => new CausticMap(flatBed(SHALLOW), { cell: 0 })).toThrow(/cell must be > 0, got 0/);
    expect(() => new CausticMap(flatBed(SHALLOW), { raysPerCell: 1.5 })).toThrow(/raysPerCell must be an integer ≥ 1, got 1.5/);
  });
});

describe('the lake tracer lights its bed by the map', () => {
  const lake = createLakeScene({ time: 2 });
  lake.terrain.setCaustics(lake.water, 0.7);
  const scene = referenceSceneFromLake(lake);
  lake.dispose();
  const plainScene = { ...scene, water: { ...scene.water } };
  delete plainScene.water.caustics;
  const halfScene = { ...scene, water: { ...scene.water, caustics: 0.35 } };
  // a coarse map: this is about the tracer's use of it
  const options = { cell: 0.5, raysPerCell: 1 };
  const lit = new LakeReference(scene, 256, options);
  const half = new LakeReference(halfScene, 256, options);
  const plain = new LakeReference(plainScene, 256, options);

  it('refuses a strength outside [0, 1], by name', () => {
    expect(() => new LakeReference({ ...scene, water: { ...scene.water, caustics: 1.5 } }, 64, options)).toThrow('LakeReference: water.caustics must be in [0, 1], got 1.5');
  });

  it("lights only the bed under the water's square", () => {
    // a square smaller than the lake: its bed outside keeps even light
    const small = { ...scene, water: { ...scene.water, size: 20 } };
    const smallLit = new LakeReference(small, 256, options);
    const smallPlain = new LakeReference({ ...small, water: { ...plainScene.water, size: 20 } }, 256, options);
    const toEye = unit([0.3, 1, 0.2]);
    let inside = 0;
    let outside = 0;
    for (let x = -30; x <= 30; x += 1.5) {
      for (let z = -30; z <= 30; z += 1.5) {
        const p: Vec3 = [x, smallLit.height(x, z), z];
        if (p[1] >= scene.water.level) continue;
        const [a, c] = [smallPlain.shadeTerrain(p, toEye), smallLit.shadeTerrain(p, toEye)];
        if (Math.abs(x) > 10 || Math.abs(z) > 10) {
          expect(c).toEqual(a);
          outside++;
        } else if (c.some((v, k) => v !== a[k])) inside++;
      }
    }
    expect(outside).toBeGreaterThan(20);
    expect(inside).toBeGreaterThan(10);
  });

  it("referenceSceneFromLake reads the terrain's caustic strength, and a terrain without caustics is described as before", () => {
    expect(scene.water.caustics).toBeCloseTo(0.7, 12);
    const without = createLakeScene({ time: 2 });
    expect('caustics' in referenceSceneFromLake(without).water).toBe(false);
    without.dispose();
    expect(plain.caustics).toBeNull();
  });

  it('the sun\'s light on the bed scales with the strength, and nothing above the water changes', () => {
    const toEye = unit([0.3, 1, 0.2]);
    let changed = 0;
    let under = 0;
    let above = 0;
    for (let x = -30; x <= 30; x += 1.5) {
      for (let z = -30; z <= 30; z += 1.5) {
        const p: Vec3 = [x, lit.height(x, z), z];
        const [a, b, c] = [plain.shadeTerrain(p, toEye), half.shadeTerrain(p, toEye), lit.shadeTerrain(p, toEye)];
        if (p[1] >= scene.water.level) {
          expect(c).toEqual(a);
          above++;
          continue;
        }
        under++;
        for (let k = 0; k < 3; k++) {
          // phong's direct part scales by 1 + strength · (light − 1): half the strength, half the change
          expect(b[k]! - a[k]!).toBeCloseTo(0.5 * (c[k]! - a[k]!), 12);
          changed = Math.max(changed, Math.abs(c[k]! - a[k]!));
        }
      }
    }
    expect(under).toBeGreaterThan(50);
    expect(above).toBeGreaterThan(50);
    expect(changed).toBeGreaterThan(0.01);
  });
});
