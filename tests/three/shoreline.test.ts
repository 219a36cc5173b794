// The soft shoreline (issue 17): where the water is shallower than `shorelineWidth`, it fades
// into what lies there seen without it, so the water meets the land without a hard line. Checked
// on a ramp bed that rises out of the water along a straight shore, against a model written here:
// the depth below the surface of the bed each pixel sees through the water, from the ramp's own
// equation (not the depth buffer the shader reads), and the fade smoothstep(0, width, depth)
// between the frame without water and the water without the fade.
import * as THREE from 'three';
import { createHeadlessRenderer, type HeadlessRenderer } from '@shoal/testkit';
import { floatFrame } from '../helpers/images';
import { SHORE_SLOPE, shoreCamera, shoreRamp, shoreSteps } from '../helpers/shoreRamp';
import { Sky, WaterSystem, type WaterSystemOptions } from '@shoal/three';

const W = 96;
const SLOPE = SHORE_SLOPE; // the bed is y = SLOPE · x: under the water for x < 0, the shore the line x = 0
const WIDTH = 0.6; // the shoreline's width, in water depth

let kit: HeadlessRenderer;
beforeAll(() => {
  kit = createHeadlessRenderer({ width: W, height: W });
});
afterAll(() => kit.dispose());

const cameraAt = shoreCamera;
const { surfacePoint, depthSeen, fadesOverWidth } = shoreRamp(W, WIDTH);

/** The scene's frame (linear, rows top-down), drawn into a target as a post-processing chain draws (the copy's depth needs one). */
function shoreFrame(camera: THREE.PerspectiveCamera, water: Partial<WaterSystemOptions> | null, seconds = 0) {
  const scene = new THREE.Scene();
  const sky = new Sky();
  // the bed: a smooth colour over its (x, z), so neighbouring pixels differ little away from the edge
  const bedMaterial = new THREE.ShaderMaterial({
    vertexShader: 'varying vec3 vWorld; void main() { vec4 w = modelMatrix * vec4(position, 1.0); vWorld = w.xyz; gl_Position = projectionMatrix * viewMatrix * w; }',
    fragmentShader: 'varying vec3 vWorld; void main() { gl_FragColor = vec4(0.35 + 0.05 * sin(0.02 * vWorld.x), 0.28 + 0.05 * sin(0.02 * vWorld.z), 0.18, 1.0); }',
  });
  const bed = new THREE.Mesh(new THREE.PlaneGeometry(400, 400).rotateX(-Math.PI / 2).rotateZ(Math.atan(SLOPE)), bedMaterial);
  scene.add(sky, bed);
  const system = water ? new WaterSystem({ size: 400, resolutionScale: 1, environment: sky.environment, ...water }) : null;
  if (system) scene.add(system);
  system?.update(seconds);
  const pixels = floatFrame(kit, scene, camera, 2);
  const lastFrame = system ? { ...system.lastFrame } : null;
  system?.dispose();
  sky.dispose();
  bed.geometry.dispose();
  bedMaterial.dispose();
  return { pixels, lastFrame };
}

const smoothstep = (a: number, b: number, x: number): number => {
  const t = Math.min(1, Math.max(0, (x - a) / (b - a)));
  return t * t * (3 - 2 * t);
};

const CASES = [10, 40, 160, 320].flatMap((distance) => [[distance, 'reuse', 0.5], [distance, 'separate', 1], [distance, 'separate', 0.5]] as const);
describe.each(CASES)('the shoreline seen from %i units away (%s refraction, targets %f)', (distance, refraction, resolutionScale) => {
  const camera = cameraAt(distance);

  it('has no hard line where the water meets the land: the largest step across the shore and the band is under 30% of the hard line\'s', () => {
    // still, flat water without glints: the only steps are the bed's, the fade's and the line's
    const flat = { refraction, resolutionScale, normalStrength: 0, rippleStrength: 0, specularStrength: 0 };
    const hard = shoreFrame(camera, flat);
    const soft = shoreFrame(camera, { ...flat, shorelineWidth: WIDTH });
    expect(soft.lastFrame).toMatchObject({ reusedOpaque: refraction === 'reuse', softShore: true });
    // the pairs across the shore, and every pair of the bed in the band (where the fade changed either pixel)
    const { before, after } = shoreSteps(camera, W, hard.pixels, soft.pixels, 1e-4);
    // without the fade the water meets the bed in a step of the sky's reflection and the water's colour
    expect(before).toBeGreaterThan(0.08);
    // the fade spans at least eight pixels (smoothstep's steepest step over eight: under a fifth of
    // the whole change; over six, as before, 26% at 10 units), far away too: measured 20%, 17%,
    // 15% and 20% at 10, 40, 160 and 320 ('reuse'; 'separate' 20%, 17%, 12%, 7%). A separate pass
    // at half the view's size clips away the land above the water, so its texels at the shore hold
    // nothing: read as deep water they left a ring a texel wide there (66–100% of the hard line);
    // the shader counts them as land beside a bank reaching the surface: measured 19%, 18%, 6% and
    // 6%. From 320 units the water wins the depth test over land just above it at the shore, and a
    // full-size pass's texel there, clipped away, read as deep (157%): beside a shallow bed it too
    // is land now
    expect(after).toBeLessThan(0.3 * before);
  });
});

// A separate pass at the view's size holds nothing under water over nothing at all, as it does
// under water drawn over land just above the surface far away (counted as land where a bank
// beside it rises to the surface). Beside the flat top of a slab under the water (shallower than
// the width) over nothing, such texels must stay deep water.
describe('beside something under the water over nothing (separate refraction at full size)', () => {
  it('the water around a submerged slab\'s edge does not fade: only the water over the slab changes', () => {
    const camera = cameraAt(40);
    const frame = (water: Partial<WaterSystemOptions> | null) => {
      const scene = new THREE.Scene();
      scene.background = new THREE.Color(0x203040);
      const slab = new THREE.Mesh(new THREE.BoxGeometry(30, 1, 30), new THREE.MeshBasicMaterial({ color: 0x806040 }));
      slab.position.set(0, -0.5 - WIDTH / 2, 0); // its top half the width below the surface
      scene.add(slab);
      const system = water ? new WaterSystem({ size: 400, refraction: 'separate', resolutionScale: 1, normalStrength: 0, rippleStrength: 0, specularStrength: 0, ...water }) : null;
      if (system) scene.add(system);
      system?.update(0);
      const pixels = floatFrame(kit, scene, camera, 2);
      const softShore = system?.lastFrame.softShore;
      system?.dispose();
      slab.geometry.dispose();
      slab.material.dispose();
      return { pixels, softShore };
    };
    const bare = frame(null);
    const hard = frame({});
    const soft = frame({ shorelineWidth: WIDTH });
    expect(soft.softShore).toBe(true);
    const background = new THREE.Color(0x203040);
    let overSlab = 0;
    let overNothing = 0;
    let worst = 0;
    for (let k = 0; k < W * W * 4; k += 4) {
      const change = Math.max(...[0, 1, 2].map((c) => Math.abs(soft.pixels[k + c]! - hard.pixels[k + c]!)));
      const nothing = [background.r, background.g, background.b].every((v, c) => Math.abs(bare.pixels[k + c]! - v) < 1e-4);
      if (!nothing) {
        if (change > 1e-3) overSlab++;
        continue;
      }
      overNothing++;
      worst = Math.max(worst, change);
    }
    // the water over the slab fades (its top lies within the width) …
    expect(overSlab).toBeGreaterThan(100);
    // … and the water over nothing, beside its edge included, does not (counting those texels as
    // land beside any shallow bed faded a ring around the slab)
    expect(overNothing).toBeGreaterThan(2000);
    expect(worst).toBeLessThan(1e-4);
  });
});

// Near enough that the width spans many pixels (far away the shader widens it, which this model leaves out)
describe.each([10, 40])('the fade seen from %i units away', (distance) => {
  const camera = cameraAt(distance);

  it('fades as smoothstep(0, width, depth) of the bed\'s depth under each point, between the bare bed and the water', () => {
    const bare = shoreFrame(camera, null);
    const hard = shoreFrame(camera, {});
    const soft = shoreFrame(camera, { shorelineWidth: WIDTH });
    let worst = 0;
    let compared = 0;
    let fading = 0;
    for (let row = 2; row < W - 2; row++) {
      for (let column = 2; column < W - 2; column++) {
        const point = surfacePoint(camera, column, row);
        if (!point || point.x >= 0) continue; // dry land, or sky: no water there
        if (!fadesOverWidth(camera, column, row)) continue;
        const depth = depthSeen(camera, column, row);
        // the depth buffer's step in view depth z there (24 bits over near → far: z² / near · 2⁻²⁴),
        // twice over (the point unprojected from it), through the fade's steepest slope 1.5 / width
        const z = point.clone().applyMatrix4(camera.matrixWorldInverse).z;
        const quantum = (z * z * (1 / camera.near - 1 / camera.far)) / 2 ** 24;
        const f = smoothstep(0, WIDTH, depth);
        if (f > 0 && f < 1) fading++;
        const k = (row * W + column) * 4;
        for (let c = 0; c < 3; c++) {
          const step = hard.pixels[k + c]! - bare.pixels[k + c]!;
          const expected = bare.pixels[k + c]! + step * f;
          const bound = 2 * quantum * (1.5 / WIDTH) * Math.abs(step) + 1e-3;
          worst = Math.max(worst, Math.abs(soft.pixels[k + c]! - expected) / bound);
        }
        compared++;
      }
    }
    expect(compared).toBeGreaterThan(1000);
    expect(fading).toBeGreaterThan(20);
    // within each pixel's bound from its depth precision: measured 5% (10) and 9% (40) of it
    expect(worst).toBeLessThan(1);
  });
});

describe('foam along the shore (shoreFoam)', () => {
  const camera = cameraAt(10);
  const band = (column: number, row: number): 'band' | 'deep' | 'none' => {
    const point = surfacePoint(camera, column, row);
    if (!point || point.x >= 0) return 'none';
    if (!fadesOverWidth(camera, column, row)) return 'none';
    const depth = depthSeen(camera, column, row);
    return depth < 0.8 * WIDTH ? 'band' : depth > 1.2 * WIDTH ? 'deep' : 'none';
  };
  const luminance = (p: Float32Array, k: number): number => 0.2126 * p[k]! + 0.7152 * p[k + 1]! + 0.0722 * p[k + 2]!;

  it('lies in the shoreline\'s band only, in patches that brighten it, and drifts with the ripples', () => {
    const soft = shoreFrame(camera, { shorelineWidth: WIDTH });
    const foamy = shoreFrame(camera, { shorelineWidth: WIDTH, shoreFoam: 0.9 });
    const later = shoreFrame(camera, { shorelineWidth: WIDTH, shoreFoam: 0.9 }, 1);
    let deepChanged = 0;
    let bandPixels = 0;
    let brighter = 0;
    let foamed = 0;
    let drifted = 0;
    for (let row = 2; row < W - 2; row++) {
      for (let column = 2; column < W - 2; column++) {
        const where = band(column, row);
        const k = (row * W + column) * 4;
        const added = luminance(foamy.pixels, k) - luminance(soft.pixels, k);
        if (where === 'deep') deepChanged = Math.max(deepChanged, Math.abs(added));
        if (where !== 'band') continue;
        bandPixels++;
        brighter += added;
        if (added > 0.05) foamed++;
        if (Math.abs(luminance(later.pixels, k) - luminance(foamy.pixels, k)) > 0.05) drifted++;
      }
    }
    expect(bandPixels).toBeGreaterThan(500);
    // deeper than the width, the foam adds nothing at all
    expect(deepChanged).toBe(0);
    // in the band it brightens (a white surface in the sun over a dark bed; measured 0.105 mean) …
    expect(brighter / bandPixels).toBeGreaterThan(0.05);
    // … in patches: neither none of it nor all of it (measured 59% of the band's pixels)
    expect(foamed / bandPixels).toBeGreaterThan(0.1);
    expect(foamed / bandPixels).toBeLessThan(0.9);
    // and a second later the patches have moved (measured 16% of the band's pixels changed)
    expect(drifted / bandPixels).toBeGreaterThan(0.05);
  });

  it('is checked, named and kept', () => {
    expect(() => new WaterSystem({ shoreFoam: 1.5 })).toThrow('WaterMaterial: shoreFoam must be a finite number in [0, 1], got 1.5');
    expect(() => new WaterSystem({ shoreFoam: -0.1 })).toThrow(/shoreFoam must be a finite number in \[0, 1\]/);
    const water = new WaterSystem({ shoreFoam: 0.4 });
    expect(water.material.shoreFoam).toBe(0.4);
    expect(() => {
      water.material.shoreFoam = Number.NaN;
    }).toThrow(/shoreFoam/);
    water.material.shoreFoam = 0.7;
    expect(water.material.uniforms.shoreFoam.value).toBe(0.7);
    water.dispose();
  });
});

describe('shorelineWidth: the option and the setter', () => {
  it('are checked, named and kept; the define follows on and off', () => {
    expect(() => new WaterSystem({ shorelineWidth: -0.1 })).toThrow('WaterMaterial: shorelineWidth must be a finite number in [0, 1000], got -0.1');
    expect(() => new WaterSystem({ shorelineWidth: Number.NaN })).toThrow(/shorelineWidth must be a finite number in \[0, 1000\]/);
    expect(() => new WaterSystem({ shorelineWidth: '1' as never })).toThrow(/shorelineWidth/);
    const water = new WaterSystem();
    expect([water.material.shorelineWidth, water.material.softensShore]).toEqual([0, false]);
    water.material.shorelineWidth = 0.4;
    expect([water.material.shorelineWidth, water.material.softensShore, water.material.uniforms.shorelineWidth.value]).toEqual([0.4, true, 0.4]);
    expect(() => {
      water.material.shorelineWidth = 2000;
    }).toThrow('WaterMaterial: shorelineWidth must be a finite number in [0, 1000], got 2000');
    expect(water.material.shorelineWidth).toBe(0.4);
    water.material.shorelineWidth = 0;
    expect(water.material.defines.SHOAL_SHORELINE).toBeUndefined();
    water.dispose();
  });

  it('from below it is off (the line stays hard), and lastFrame says so', () => {
    expect(shoreFrame(belowCamera(20), { shorelineWidth: WIDTH }).lastFrame).toMatchObject({ softShore: false });
  });
});

/** Under the water `distance` units from the shore's point (0, 0, 0), 4° below it, above the bank there, looking at it. */
function belowCamera(distance: number): THREE.PerspectiveCamera {
  const camera = new THREE.PerspectiveCamera(45, 1, 0.1, 500);
  const [across, down] = [Math.cos((4 * Math.PI) / 180) * distance, Math.sin((4 * Math.PI) / 180) * distance];
  camera.position.set(-0.9 * across, -down, 0.44 * across);
  camera.lookAt(0, 0, 0);
  camera.updateMatrixWorld();
  return camera;
}

/** Whether pixel (column, row)'s ray from under the water meets the surface before the ramp (null: neither, near enough). */
function seesSurfaceFrom(camera: THREE.PerspectiveCamera, column: number, row: number): boolean | null {
  const d = new THREE.Vector3(((column + 0.5) / W) * 2 - 1, 1 - ((row + 0.5) / W) * 2, 0.5).unproject(camera).sub(camera.position).normalize();
  const o = camera.position;
  const tPlane = d.y > 0 ? -o.y / d.y : Infinity;
  const tBed = (SLOPE * o.x - o.y) / (d.y - SLOPE * d.x);
  const tFirst = Math.min(tPlane, tBed > 0 ? tBed : Infinity);
  if (!(tFirst < 300)) return null; // off the part compared
  return tPlane === tFirst;
}

/** The largest colour step (linear) between horizontally neighbouring pixels seen from below where one sees the surface and the other the bank. */
function stepAcrossFromBelow(camera: THREE.PerspectiveCamera, pixels: ArrayLike<number>): number {
  let worst = 0;
  for (let row = 4; row < W - 4; row++) {
    for (let column = 2; column < W - 3; column++) {
      const [a, b] = [seesSurfaceFrom(camera, column, row), seesSurfaceFrom(camera, column + 1, row)];
      if (a === null || b === null || a === b) continue;
      for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(pixels[(row * W + column) * 4 + c]! - pixels[(row * W + column + 1) * 4 + c]!));
    }
  }
  return worst;
}

describe.each([10, 20])('the shore seen from below, %i units out, with absorption (the underwater view)', (distance) => {
  it('the bank met directly and the surface beside it are seen through the same water: no step where they meet', () => {
    // Looking at the line from below a bank of slope 0.15, past the critical angle: the surface
    // shows the bank by total reflection, which meets the bank itself at the line. The eye sees
    // both through the water between: the surface absorbs its colour over it, and the underwater
    // view the bank's. Before that view, the bank was drawn as if in air: that frame is this
    // one's surface with the unabsorbed frame's bank (measured steps across the line, linear:
    // 0.00085 now against 0.29 before, 10 units out; 0.00032 against 0.33, 20 units out)
    const camera = belowCamera(distance);
    const flat = { normalStrength: 0, rippleStrength: 0, specularStrength: 0 };
    const absorbed = shoreFrame(camera, { ...flat, absorption: 0.15 });
    expect(absorbed.lastFrame).toMatchObject({ reusedOpaque: true, absorbed: true, underwater: true });
    const inAir = shoreFrame(camera, flat).pixels;
    const before = Float32Array.from(absorbed.pixels, (v, i) => (seesSurfaceFrom(camera, (i >> 2) % W, Math.floor(i / 4 / W)) === false ? inAir[i]! : v));
    const [now, then] = [stepAcrossFromBelow(camera, absorbed.pixels), stepAcrossFromBelow(camera, before)];
    expect(then).toBeGreaterThan(0.05);
    expect(now).toBeLessThan(0.1 * then);
  });
});
