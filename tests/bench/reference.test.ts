import { createLakeScene } from '@shoal/three';
import { LakeReference, reflectRay, refractRay, fresnelExact, fresnelTransmittance, skyColor, terrainHeight, type Vec3 } from '@shoal/reference';
import { referenceSceneFromLake } from '@shoal/bench';

// The reference renderer's own checks: optics identities and a flat mirror in closed form.
const norm = (v: Vec3): Vec3 => {
  const l = Math.hypot(...v);
  return [v[0] / l, v[1] / l, v[2] / l];
};

it("Snell's law: refractRay bends by n1 sin θ1 = n2 sin θ2 and reports total internal reflection", () => {
  for (let k = 1; k < 90; k++) {
    const a = (k * Math.PI) / 180;
    const incident: Vec3 = [Math.sin(a), -Math.cos(a), 0];
    const bent = refractRay(incident, [0, 1, 0], 1 / 1.333)!;
    expect(Math.hypot(...bent)).toBeCloseTo(1, 12);
    expect(Math.abs(bent[0])).toBeCloseTo(Math.sin(a) / 1.333, 12);
    // and back up from below: past the critical angle, none
    const up = refractRay([Math.sin(a), Math.cos(a), 0], [0, -1, 0], 1.333);
    if (1.333 * Math.sin(a) > 1) expect(up).toBeNull();
    else expect(Math.abs(up![0])).toBeCloseTo(1.333 * Math.sin(a), 12);
  }
});

it('Fresnel identities: reciprocity R(θi; n1→n2) = R(θt; n2→n1), and energy R + T = 1', () => {
  for (let k = 0; k <= 89; k++) {
    const cosI = Math.cos((k * Math.PI) / 180);
    const sinT = Math.sqrt(1 - cosI * cosI) / 1.333;
    const cosT = Math.sqrt(1 - sinT * sinT);
    expect(fresnelExact(cosI, 1, 1.333)).toBeCloseTo(fresnelExact(cosT, 1.333, 1), 12);
    expect(fresnelExact(cosI, 1, 1.333) + fresnelTransmittance(cosI, 1, 1.333)).toBeCloseTo(1, 12);
    expect(fresnelExact(cosI, 1.333, 1) + fresnelTransmittance(cosI, 1.333, 1)).toBeCloseTo(1, 12);
  }
});

it('a flat mirror: a ray onto still water is R·sky(mirror direction) + (1 − R)·refraction + the glint, in closed form', () => {
  const lake = createLakeScene({ water: { normalStrength: 0, specularStrength: 0 } });
  const scene = referenceSceneFromLake(lake);
  lake.dispose();
  const reference = new LakeReference(scene, 128);
  // from the middle of the lake looking across it, slightly down: the reflection sees only sky
  const origin: Vec3 = [0, 2, 5];
  const dir = norm([0, -0.2, -1]);
  const hit = reference.tracePrimary(origin, dir);
  expect(hit.water).toBe(true);
  const mirror = reflectRay(dir, [0, 1, 0]);
  expect(mirror).toEqual([dir[0], -dir[1], dir[2]]);
  const t0 = (scene.water.level - origin[1]) / dir[1];
  expect(reference.traceTerrain([origin[0] + dir[0] * t0, 1e-4, origin[2] + dir[2] * t0], mirror)).toBe(Infinity); // only sky in the mirror
  const R = fresnelExact(-dir[1], 1, scene.water.ior);
  const sky = skyColor(mirror, scene.sky.sun, scene.sky.horizon, scene.sky.zenith, scene.sky.sunColor);
  // the refracted part: the lake bed along Snell's direction, tinted — taken from the tracer itself,
  // so this checks the mixing and the mirror; the bend is checked above
  const t = (scene.water.level - origin[1]) / dir[1];
  const p: Vec3 = [origin[0] + dir[0] * t, origin[1] + dir[1] * t, origin[2] + dir[2] * t];
  const bent = norm(refractRay(dir, [0, 1, 0], 1 / scene.water.ior)!);
  const depth = reference.traceTerrain([p[0], p[1] - 1e-4, p[2]], bent);
  expect(depth).toBeLessThan(Infinity);
  const bed = reference.shadeTerrain([p[0] + bent[0] * depth, p[1] - 1e-4 + bent[1] * depth, p[2] + bent[2] * depth], [-bent[0], -bent[1], -bent[2]]);
  const refracted = bed.map((c, i) => c + (scene.water.waterColor[i]! - c) * scene.water.waterOpacity);
  for (let c = 0; c < 3; c++) expect(hit.colour[c]).toBeCloseTo(R * sky[c]! + (1 - R) * refracted[c]!, 9);
});

it('traces the terrain where its height says (the march and bisection agree with the true function)', () => {
  const lake = createLakeScene();
  const reference = new LakeReference(referenceSceneFromLake(lake), 256);
  lake.dispose();
  for (const [x, z] of [[-30, 20], [10, -5], [45, 45]] as const) {
    const origin: Vec3 = [x, 50, z + 10];
    const dir = norm([0, -5, -1]);
    const t = reference.traceTerrain(origin, dir);
    const p: Vec3 = [origin[0] + dir[0] * t, origin[1] + dir[1] * t, origin[2] + dir[2] * t];
    expect(Math.abs(p[1] - reference.height(p[0], p[2]))).toBeLessThan(1e-5);
  }
});

it.each(['calm', 'rugged'] as const)('every named view of the %s lake puts the camera above the ground (the true height), and above the water but for the underwater view', (preset) => {
  for (const view of ['default', 'grazing', 'topDown', 'underwater'] as const) {
    const lake = createLakeScene({ preset, view });
    const reference = new LakeReference(referenceSceneFromLake(lake), 16);
    const { x, y, z } = lake.camera.position;
    lake.dispose();
    expect(y).toBeGreaterThan(reference.height(x, z));
    if (view === 'underwater') expect(y).toBeLessThan(0);
    else expect(y).toBeGreaterThan(0);
  }
});

it('from below, the surface reflects the lake bed past the critical angle and shows the sky through Snell\'s window', () => {
  const lake = createLakeScene({ view: 'underwater', water: { normalStrength: 0 } });
  const scene = referenceSceneFromLake(lake);
  lake.dispose();
  const reference = new LakeReference(scene, 128);
  const origin = scene.camera.position;
  // straight up: inside the window, the colour is mostly the sky straight above (R ≈ 0.02)
  const up = reference.tracePrimary(origin, [0, 1, 0]);
  const zenith = skyColor([0, 1, 0], scene.sky.sun, scene.sky.horizon, scene.sky.zenith, scene.sky.sunColor);
  expect(up.water).toBe(true);
  const w = 1 - scene.water.waterOpacity;
  for (let c = 0; c < 3; c++) expect(up.colour[c]).toBeGreaterThan(0.9 * w * zenith[c]!);
  // 70° from the vertical, beyond the 48.6° critical angle: total internal reflection, no sky
  const a = (70 * Math.PI) / 180;
  const grazing = reference.tracePrimary(origin, [Math.sin(a) / Math.SQRT2, Math.cos(a), -Math.sin(a) / Math.SQRT2]);
  expect(grazing.water).toBe(true);
  expect(grazing.colour[2]).toBeLessThan(0.5 * zenith[2]!); // the brownish bed or deep water, not the blue sky
});

it('from below, a totally reflected ray that meets nothing shows the sky\'s lower half along it without absorption (as the shaders\' background), deep water with it', () => {
  const lake = createLakeScene({ view: 'underwater', water: { normalStrength: 0, specularStrength: 0 } });
  const scene = referenceSceneFromLake(lake);
  lake.dispose();
  // the bed far below: nothing the reflected ray can meet within the tracer's reach
  const bottomless = { ...scene, terrain: { ...scene.terrain, base: -5000, amplitude: 0, noiseStrength: 0 } };
  const level = scene.water.level;
  const a = (70 * Math.PI) / 180; // past the 48.6° critical angle: all reflected
  const dir: Vec3 = [Math.sin(a), Math.cos(a), 0];
  const mirrored: Vec3 = [dir[0], -dir[1], dir[2]];
  const sky = skyColor(mirrored, scene.sky.sun, scene.sky.horizon, scene.sky.zenith, scene.sky.sunColor);
  const clear = new LakeReference(bottomless, 64).tracePrimary([0, level - 0.5, 0], dir);
  expect(clear.water).toBe(true);
  for (let c = 0; c < 3; c++) expect(clear.colour[c]).toBeCloseTo(sky[c]!, 9);
  const murky = new LakeReference({ ...bottomless, water: { ...bottomless.water, absorption: [0.45, 0.12, 0.07] } }, 64).tracePrimary([0, level - 0.5, 0], dir);
  for (let c = 0; c < 3; c++) expect(murky.colour[c]).toBeCloseTo(scene.water.waterColor[c]!, 9);
});

it('a hidden water (water.hidden): the camera sees straight through its plane from above and below, the bed still lit by the ripples\' caustics, and its pixels still marked as water', () => {
  const lake = createLakeScene({ water: { waterOpacity: 0 } });
  const scene = referenceSceneFromLake(lake);
  lake.dispose();
  const level = scene.water.level;
  const hidden = { ...scene, water: { ...scene.water, hidden: true } };
  const plain = new LakeReference(hidden, 256);
  const lit = new LakeReference({ ...hidden, water: { ...hidden.water, caustics: 1 } }, 256, { cell: 1 });
  let differ = 0;
  for (const [x, z] of [[0, 0], [2, -3], [-4, 1], [3, 3]] as Array<[number, number]>) {
    const origin: Vec3 = [x, level + 10, z];
    const seen = plain.tracePrimary(origin, [0, -1, 0]);
    expect(seen.water).toBe(true);
    const bed: Vec3 = [x, origin[1] - plain.traceTerrain(origin, [0, -1, 0]), z];
    expect(bed[1]).toBeLessThan(level - 0.5);
    const direct = plain.shadeTerrain(bed, [0, 1, 0]);
    for (let c = 0; c < 3; c++) expect(seen.colour[c]).toBeCloseTo(direct[c]!, 12);
    const litColour = lit.tracePrimary(origin, [0, -1, 0]).colour;
    if (Math.abs(litColour[1] - seen.colour[1]) > 1e-3) differ++;
  }
  // the focused sun lights the bed unevenly: not every point as under still water
  expect(differ).toBeGreaterThanOrEqual(2);
  // and from below, with absorption set, nothing dims what is seen: the bed below and the sky above as in air
  const murky = new LakeReference({ ...hidden, water: { ...hidden.water, absorption: [0.45, 0.12, 0.07] } }, 256);
  const eye: Vec3 = [0, level - 0.3, 0];
  const down = murky.tracePrimary(eye, [0, -1, 0]);
  const bed = murky.shadeTerrain([0, eye[1] - murky.traceTerrain(eye, [0, -1, 0]), 0], [0, 1, 0]);
  for (let c = 0; c < 3; c++) expect(down.colour[c]).toBeCloseTo(bed[c]!, 12);
  const up = murky.tracePrimary(eye, [0, 1, 0]);
  expect(up.water).toBe(true);
  const sky = skyColor([0, 1, 0], scene.sky.sun, scene.sky.horizon, scene.sky.zenith, scene.sky.sunColor);
  for (let c = 0; c < 3; c++) expect(up.colour[c]).toBeCloseTo(sky[c]!, 12);
});

describe('absorption (issue 17): Beer–Lambert over each path the light travels in water', () => {
  // Flat water, the rays vertical: the refracted ray runs straight down, so its path to the bed is
  // the water's depth there, level − terrainHeight(x, z), known without the tracer's march. With
  // the colour at σ, at 0 and at σ → ∞ (all absorbed), the transmitted share is
  // (c(σ) − c(∞)) / (c(0) − c(∞)) = exp(−σ d), per channel.
  const lake = createLakeScene({ water: { normalStrength: 0, waterOpacity: 0 } });
  const base = referenceSceneFromLake(lake);
  lake.dispose();
  const SIGMA: Vec3 = [0.45, 0.12, 0.07];
  const tracer = (absorption?: Vec3): LakeReference => new LakeReference({ ...base, water: { ...base.water, ...(absorption ? { absorption } : {}) } }, 256);
  const [none, some, all] = [tracer(), tracer(SIGMA), tracer([1e6, 1e6, 1e6])];
  const level = base.water.level;
  const points: Array<[number, number]> = [[0, 0], [3, -2], [-6, 4], [8, 5], [-2, -9]];

  // the tracer's march refines each hit by bisection to a few 1e-6 of path: 5e-6 on a transmittance
  it('from above: the bed through the refracted ray is dimmed by exp(−σ · its path) (five points, within 5e-6)', () => {
    let checked = 0;
    for (const [x, z] of points) {
      const depth = level - terrainHeight(x, z, base.terrain);
      if (depth <= 0.05) continue;
      const [c0, cs, cAll] = [none, some, all].map((t) => t.tracePrimary([x, level + 30, z], [0, -1, 0]).colour);
      for (let c = 0; c < 3; c++) expect((cs![c]! - cAll![c]!) / (c0![c]! - cAll![c]!)).toBeCloseTo(Math.exp(-SIGMA[c]! * depth), 5);
      checked++;
    }
    expect(checked).toBeGreaterThanOrEqual(4);
  });

  it('from above, slanted: the path is the bent ray\'s own (Snell, then the bed found by bisection on the true height), not the depth', () => {
    const dir = norm([0.5, -0.6, 0.3]);
    const origin: Vec3 = [-dir[0] * 20, level - dir[1] * 20, -dir[2] * 20];
    // Snell at the flat surface: the horizontal part shrinks by 1/n
    const eta = 1 / base.water.ior;
    const horizontal = eta * Math.hypot(dir[0], dir[2]);
    const scaleH = eta;
    const bent = norm([dir[0] * scaleH, -Math.sqrt(1 - horizontal * horizontal), dir[2] * scaleH]);
    const below = (s: number): number => level + bent[1] * s - terrainHeight(bent[0] * s, bent[2] * s, base.terrain);
    let lo = 0;
    let hi = 0;
    while (below(hi) > 0) hi += 0.05;
    lo = hi - 0.05;
    for (let k = 0; k < 60; k++) [lo, hi] = below((lo + hi) / 2) > 0 ? [(lo + hi) / 2, hi] : [lo, (lo + hi) / 2];
    const path = (lo + hi) / 2;
    const depth = level - terrainHeight(0, 0, base.terrain);
    expect(path).toBeGreaterThan(1.05 * depth); // slanted enough to tell the two apart
    const [c0, cs, cAll] = [none, some, all].map((t) => t.tracePrimary(origin, dir).colour);
    for (let c = 0; c < 3; c++) expect((cs![c]! - cAll![c]!) / (c0![c]! - cAll![c]!)).toBeCloseTo(Math.exp(-SIGMA[c]! * path), 5);
  });

  it('from below: the bed seen through the water between is dimmed by exp(−σ · that distance), the rest the water colour', () => {
    const water = base.water.waterColor;
    let checked = 0;
    for (const [x, z] of points) {
      const eye = level - 0.2;
      const gap = eye - terrainHeight(x, z, base.terrain);
      if (gap <= 0.05) continue;
      const [c0, cs] = [none, some].map((t) => t.tracePrimary([x, eye, z], [0, -1, 0]).colour);
      for (let c = 0; c < 3; c++) expect((cs![c]! - water[c]!) / (c0![c]! - water[c]!)).toBeCloseTo(Math.exp(-SIGMA[c]! * gap), 5);
      checked++;
    }
    expect(checked).toBeGreaterThanOrEqual(4);
  });

  it("referenceSceneFromLake reads the water's absorption, and a lake without one is described as before (no absorption key)", () => {
    expect('absorption' in base.water).toBe(false);
    const absorbing = createLakeScene({ water: { absorption: [...SIGMA] } });
    expect(referenceSceneFromLake(absorbing).water.absorption).toEqual(SIGMA.map((v) => expect.closeTo(v, 6)));
    absorbing.dispose();
  });
});
