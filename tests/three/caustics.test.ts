// Terrain.setCaustics: the bed under a water lit by the sun as that water's ripples focus it
// (caustics/caustics.glsl, tested against light traced forward in tests/shaders/caustics.test.ts).
// Here, through the material: the light is moved, not made (the bed's mean is unchanged), it has
// a pattern, it follows the water's clock and stays off above the plane.
import * as THREE from 'three';
import { createHeadlessRenderer, type HeadlessRenderer } from '@shoal/testkit';
import { floatFrame } from '../helpers/images';
import { Terrain, WaterSystem } from '@shoal/three';
import { resolveChunks } from '@shoal/shaders';
import { useEvaluator } from '../helpers/gpu';

const gpu = useEvaluator();
/** A number as a GLSL float literal (an integer one would not match a float parameter). */
const glslFloat = (v: number): string => (Number.isInteger(v) ? v.toFixed(1) : String(v));

const W = 128;
let kit: HeadlessRenderer;
beforeAll(() => {
  kit = createHeadlessRenderer({ width: W, height: W });
});
afterAll(() => kit.dispose());

/**
 * A bed 0.7 below a water at y = 0 (flat: amplitude 0, base −0.7) beside a hill that rises out of
 * it (left half), seen from straight above; no ambient light and no bump, so a pixel's colour is its
 * albedo times the sun's light on it. The water is not drawn: only its ripples are used.
 */
function bedScene(water: WaterSystem) {
  const scene = new THREE.Scene();
  const common = { size: 40, segments: 64, detailStrength: 0, ambientColor: 0x000000, sunDirection: [0.3, 0.9, 0.2] as [number, number, number], bakeHeights: false };
  const bed = new Terrain({ ...common, amplitude: 0, base: -0.7 });
  bed.position.x = 10;
  bed.scale.x = 0.5;
  const hill = new Terrain({ ...common, amplitude: 0, base: 0.5 });
  hill.position.x = -10;
  hill.scale.x = 0.5;
  scene.add(bed, hill);
  const camera = new THREE.OrthographicCamera(-20, 20, 20, -20, 0.1, 100);
  camera.position.set(0, 30, 0);
  camera.up.set(0, 0, -1);
  camera.lookAt(0, 0, 0);
  camera.updateMatrixWorld();
  return {
    terrains: [bed, hill],
    render: () => floatFrame(kit, scene, camera),
    dispose: () => {
      for (const t of [bed, hill]) {
        t.geometry.dispose();
        t.material.dispose();
      }
      water.dispose();
    },
  };
}

/** The bed scene's frame, with caustics of that strength from `water` at `seconds` (null: none). */
function bedFrame(caustics: number | null, seconds = 2, water = new WaterSystem({ size: 60 })): Float32Array {
  const bed = bedScene(water);
  if (caustics !== null) for (const t of bed.terrains) t.setCaustics(water, caustics);
  water.update(seconds);
  const pixels = bed.render();
  bed.dispose();
  return pixels;
}

/** Over the bed's columns (right half) or the hill's (left half): each pixel's light, the red channel's ratio to the frame without caustics. */
function ratios(withCaustics: Float32Array, without: Float32Array, half: 'bed' | 'hill'): number[] {
  const out: number[] = [];
  for (let row = 4; row < W - 4; row++) {
    for (let column = half === 'bed' ? W / 2 + 4 : 4; column < (half === 'bed' ? W - 4 : W / 2 - 4); column++) {
      const k = (row * W + column) * 4;
      out.push(withCaustics[k]! / without[k]!);
    }
  }
  return out;
}

describe('Terrain.setCaustics', () => {
  it('moves the sun\'s light on the bed into a pattern without making any, and leaves land above the water alone', () => {
    const without = bedFrame(null);
    const lit = bedFrame(1);
    const bed = ratios(lit, without, 'bed');
    const mean = bed.reduce((s, v) => s + v, 0) / bed.length;
    const spread = bed.reduce((s, v) => s + Math.abs(v - mean), 0) / bed.length;
    // measured 1.00003 and 0.099 (the chunk's mean holds within 1% over a 32² noise-cell patch; this bed is 7 × 14 cells)
    expect(Math.abs(mean - 1)).toBeLessThan(0.01);
    expect(spread).toBeGreaterThan(0.04);
    // the hill's top, above the plane: the same pixels, exactly
    for (const r of ratios(lit, without, 'hill')) expect(r).toBe(1);
  });

  it.each([
    ['moved', { turn: 0, octaves: 3 }],
    ['moved, turned and with two octaves (the terrain\'s colour noise keeps its three)', { turn: 0.6, octaves: 2 }],
  ])('is the chunk at the water\'s own ripples above each point of the bed, wherever the water stands (%s)', (_, { turn, octaves }) => {
    const water = new WaterSystem({ size: 60, octaves });
    // its plane 0.9 above the bed, its ripples' ground measured from its origin along its axes
    water.position.set(7.3, 0.2, -4.1);
    water.rotation.y = turn;
    water.updateMatrixWorld();
    const u = water.material.uniforms;
    const values = { rippleScale: u.rippleScale.value, rippleSpeed: u.rippleSpeed.value, ripplePeriod: u.ripplePeriod.value, normalStrength: u.normalStrength.value, ior: u.ior.value };
    // the plane's axes (the surface's local x, and its z beside the normal +y)
    const alongX = new THREE.Vector3().setFromMatrixColumn(water.surface.matrixWorld, 0).normalize();
    const alongZ = new THREE.Vector3().crossVectors(alongX, new THREE.Vector3(0, 1, 0));
    const origin = new THREE.Vector3(7.3, 0.2, -4.1);
    const without = bedFrame(null);
    const lit = bedFrame(1, 2, water);
    // the water's ground at a world point: its offset from the origin along the axes, plus the
    // origin's own coordinates reduced modulo the noise's period (867 noise cells), as its surface has it
    const period = 867 / values.rippleScale;
    const reduce = (v: number): number => v - Math.floor(v / period) * period;
    const ground = (x: number, z: number): [number, number] => {
      const offset = new THREE.Vector3(x, 0, z).sub(origin);
      return [offset.dot(alongX) + reduce(origin.dot(alongX)), offset.dot(alongZ) + reduce(origin.dot(alongZ))];
    };
    // pixel centres of the bed's half: world (x, z) under an orthographic camera looking down, up −z (readPixels' rows top-down: z = −20 first)
    const picked: Array<{ k: number; x: number; z: number }> = [];
    for (let row = 8; row < W - 8; row += 3) {
      for (let column = W / 2 + 8; column < W - 8; column += 3) picked.push({ k: (row * W + column) * 4, x: -20 + ((column + 0.5) * 40) / W, z: -20 + ((row + 0.5) * 40) / W });
    }
    const inputs = new Float32Array(picked.length * 4);
    picked.forEach(({ x, z }, i) => inputs.set(ground(x, z), i * 4));
    const sunWorld = new THREE.Vector3(0.3, 0.9, 0.2).normalize();
    const sun = [sunWorld.dot(alongX), sunWorld.y, sunWorld.dot(alongZ)];
    const clock = `shoal_rippleClock(2.0, ${glslFloat(values.rippleSpeed)}, ${glslFloat(values.ripplePeriod)})`;
    // a turned ground's pixel spans (|cos| + |sin|) · 40 / W along each axis: fwidth's vector
    const across = ((Math.abs(Math.cos(turn)) + Math.abs(Math.sin(turn))) * Math.SQRT2 * 40) / W;
    const out = gpu.evaluate({
      source: `#define SHOAL_FBM_OCTAVES ${octaves}\n${resolveChunks(['water/ripple-clock.glsl', 'caustics/caustics.glsl'])}`,
      expression: `vec4(shoal_caustics(x.xy * ${glslFloat(values.rippleScale)} + vec2(${clock}.x, 0.0), ${clock}.y,
        ${glslFloat(values.normalStrength * values.rippleScale)}, ${glslFloat(across)} * ${glslFloat(values.rippleScale)},
        0.9 * ${glslFloat(values.rippleScale)}, vec3(${sun.map(glslFloat).join(', ')}), ${glslFloat(values.ior)}), 0.0, 0.0, 0.0)`,
      inputs,
    });
    // every bed pixel lit without caustics, and finite in both frames (a frame that failed to render would divide to NaN)
    const unlit = picked.filter(({ k }) => !(without[k]! > 0 && Number.isFinite(without[k]!) && Number.isFinite(lit[k]!)));
    expect(unlit.map(({ k }) => `pixel ${k / 4}: ${lit[k]} / ${without[k]}`)).toEqual([]);
    let worst = 0;
    let spread = 0;
    picked.forEach(({ k }, i) => {
      worst = Math.max(worst, Math.abs(lit[k]! / without[k]! - out[i * 4]!));
      spread += Math.abs(out[i * 4]! - 1) / picked.length;
    });
    expect(spread).toBeGreaterThan(0.04);
    // float32 rounding of the positions, at ground coordinates near the noise's period (867 cells,
    // where float32 steps by 6e-5 of a cell), through the pattern's steepest slopes: measured 1.1e-3
    // (2e-5 with the water turned, whose origin's coordinates reduce to small ones)
    expect(worst).toBeLessThan(3e-3);
  });

  it('stays within the water\'s square', () => {
    // a pond 10 wide at (12, 0, 3): the bed beyond it is lit evenly
    const pond = new WaterSystem({ size: 10 });
    pond.position.set(12, 0, 3);
    const without = bedFrame(null);
    const lit = bedFrame(1, 2, pond);
    let inside = 0;
    for (let row = 4; row < W - 4; row++) {
      for (let column = W / 2 + 4; column < W - 4; column++) {
        const x = -20 + ((column + 0.5) * 40) / W;
        const z = -20 + ((row + 0.5) * 40) / W;
        const k = (row * W + column) * 4;
        const r = lit[k]! / without[k]!;
        // half a pixel's margin at the pond's edges
        if (Math.max(Math.abs(x - 12), Math.abs(z - 3)) > 5 + 0.2) expect(r).toBe(1);
        else if (Math.max(Math.abs(x - 12), Math.abs(z - 3)) < 5 - 0.2) inside += Math.abs(r - 1) > 0.02 ? 1 : 0;
      }
    }
    expect(inside).toBeGreaterThan(200);
  });

  it('follows the water\'s clock and its ripples, and fades to even light with strength', () => {
    const now = bedFrame(1, 2);
    const later = bedFrame(1, 3);
    const calmer = new WaterSystem({ size: 60, normalStrength: 0.03 });
    const calm = bedFrame(1, 2, calmer);
    const faded = bedFrame(0, 2);
    const without = bedFrame(null);
    const moved = ratios(now, later, 'bed').filter((r) => Math.abs(r - 1) > 0.02).length;
    expect(moved).toBeGreaterThan(0.3 * (W / 2 - 8) * (W - 8));
    const spread = (p: Float32Array): number => {
      const r = ratios(p, without, 'bed');
      return r.reduce((s, v) => s + Math.abs(v - 1), 0) / r.length;
    };
    // gentler ripples focus less at the same depth
    expect(spread(calm)).toBeLessThan(0.6 * spread(now));
    // strength 0: even light, the frame without caustics
    for (const r of ratios(faded, without, 'bed')) expect(Math.abs(r - 1)).toBeLessThan(1e-6);
  });

  it('takes a new strength, or none, in the program already drawing', () => {
    const water = new WaterSystem({ size: 60 });
    const bed = bedScene(water);
    water.update(2);
    const without = bed.render();
    for (const t of bed.terrains) t.setCaustics(water, 1);
    const full = bed.render();
    for (const t of bed.terrains) t.setCaustics(water, 0);
    const none = bed.render();
    for (const t of bed.terrains) t.setCaustics(water, 0.5);
    const half = bed.render();
    for (const t of bed.terrains) t.setCaustics(null);
    const off = bed.render();
    bed.dispose();
    const bedRatios = (p: Float32Array): number[] => ratios(p, without, 'bed');
    expect(bedRatios(full).some((r) => Math.abs(r - 1) > 0.1)).toBe(true);
    for (const r of bedRatios(none)) expect(Math.abs(r - 1)).toBeLessThan(1e-6);
    // halfway: the light's mix of even and focused, 1 + (r − 1) / 2
    const f = bedRatios(full);
    bedRatios(half).forEach((r, i) => expect(Math.abs(r - (1 + (f[i]! - 1) / 2))).toBeLessThan(1e-4));
    for (const r of bedRatios(off)) expect(r).toBe(1);
  });

  it('is checked: the water and the strength name what they take', () => {
    const terrain = new Terrain({ segments: 4 });
    const water = new WaterSystem({ size: 10 });
    expect(() => terrain.setCaustics({} as WaterSystem)).toThrow("Terrain.setCaustics: water must be a WaterSystem of '@shoal/three' (WebGLRenderer's) or null, got object");
    expect(() => terrain.setCaustics(water, 1.5)).toThrow(RangeError);
    expect(() => terrain.setCaustics(water, 1.5)).toThrow(/strength must be .*1.*got 1\.5/);
    expect(() => terrain.setCaustics(water, Number.NaN)).toThrow(/strength/);
    terrain.setCaustics(water, 0.5);
    expect(terrain.material.defines.SHOAL_CAUSTICS).toBe('');
    terrain.setCaustics(null);
    expect(terrain.material.defines.SHOAL_CAUSTICS).toBeUndefined();
    terrain.geometry.dispose();
    terrain.material.dispose();
    water.dispose();
  });
});
