// The soft shoreline (issue 17): where the water is shallower than `shorelineWidth`, it fades
// into what lies there seen without it, so the water meets the land without a hard line. Checked
// on a ramp bed that rises out of the water along a straight shore, against a model written here:
// the depth below the surface of the bed each pixel sees through the water, from the ramp's own
// equation (not the depth buffer the shader reads), and the fade smoothstep(0, width, depth)
// between the frame without water and the water without the fade.
import * as THREE from 'three';
import { createHeadlessRenderer, type HeadlessRenderer } from '@shoal/testkit';
import { Sky, WaterSystem, type WaterSystemOptions } from '@shoal/three';

const W = 96;
const SLOPE = 0.15; // the bed is y = SLOPE · x: under the water for x < 0, the shore the line x = 0
const WIDTH = 0.6; // the shoreline's width, in water depth

let kit: HeadlessRenderer;
beforeAll(() => {
  kit = createHeadlessRenderer({ width: W, height: W });
});
afterAll(() => kit.dispose());

function cameraAt(distance: number): THREE.PerspectiveCamera {
  const camera = new THREE.PerspectiveCamera(45, 1, 0.1, 500);
  camera.position.set(-0.3 * distance, 0.4 * distance, distance);
  camera.lookAt(0, 0, 0);
  camera.updateMatrixWorld();
  return camera;
}

/** The scene's frame (linear, rows top-down), drawn into a target as a post-processing chain draws (the copy's depth needs one). */
function shoreFrame(camera: THREE.PerspectiveCamera, water: Partial<WaterSystemOptions> | null) {
  const scene = new THREE.Scene();
  const sky = new Sky();
  // the bed: a smooth colour over its (x, z), so neighbouring pixels differ little away from the edge
  const bedMaterial = new THREE.ShaderMaterial({
    vertexShader: 'varying vec3 vWorld; void main() { vec4 w = modelMatrix * vec4(position, 1.0); vWorld = w.xyz; gl_Position = projectionMatrix * viewMatrix * w; }',
    fragmentShader: 'varying vec3 vWorld; void main() { gl_FragColor = vec4(0.35 + 0.004 * vWorld.x, 0.28 + 0.003 * vWorld.z, 0.18, 1.0); }',
  });
  const bed = new THREE.Mesh(new THREE.PlaneGeometry(400, 400).rotateX(-Math.PI / 2).rotateZ(Math.atan(SLOPE)), bedMaterial);
  scene.add(sky, bed);
  const system = water ? new WaterSystem({ size: 400, resolutionScale: 1, environment: sky.environment, ...water }) : null;
  if (system) scene.add(system);
  const view = new THREE.WebGLRenderTarget(W, W, { type: THREE.FloatType, depthBuffer: true });
  kit.renderer.setRenderTarget(view);
  kit.renderer.render(scene, camera);
  kit.renderer.render(scene, camera);
  const pixels = kit.readPixels(view, 'float32').data;
  kit.renderer.setRenderTarget(null);
  const lastFrame = system ? { ...system.lastFrame } : null;
  view.dispose();
  system?.dispose();
  sky.dispose();
  bed.geometry.dispose();
  bedMaterial.dispose();
  return { pixels, lastFrame };
}

function rayOf(camera: THREE.PerspectiveCamera, column: number, row: number): THREE.Vector3 {
  return new THREE.Vector3(((column + 0.5) / W) * 2 - 1, 1 - ((row + 0.5) / W) * 2, 0.5).unproject(camera).sub(camera.position).normalize();
}

/** The surface point under pixel (column, row) (rows top-down), where its ray meets y = 0; null above the horizon or off the bed. */
function surfacePoint(camera: THREE.PerspectiveCamera, column: number, row: number): THREE.Vector3 | null {
  const direction = rayOf(camera, column, row);
  if (direction.y >= 0) return null;
  const point = camera.position.clone().addScaledVector(direction, -camera.position.y / direction.y);
  return Math.max(Math.abs(point.x), Math.abs(point.z)) < 150 ? point : null;
}

/** The water's depth the pixel sees through: how far below the surface the bed lies where its straight ray meets it (the ramp's equation). */
function depthSeen(camera: THREE.PerspectiveCamera, column: number, row: number): number {
  const p = surfacePoint(camera, column, row)!;
  const d = rayOf(camera, column, row);
  // p + t·d on the ramp y = SLOPE·x, with p.y = 0
  const t = (SLOPE * p.x) / (d.y - SLOPE * d.x);
  return -SLOPE * (p.x + t * d.x);
}

/** Largest channel difference between horizontally neighbouring pixels, over pixel pairs `pick` chooses. */
function largestStep(pixels: Float32Array, pick: (column: number, row: number) => boolean): number {
  let worst = 0;
  for (let row = 4; row < W - 4; row++) {
    for (let column = 2; column < W - 3; column++) {
      if (!pick(column, row)) continue;
      for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(pixels[(row * W + column) * 4 + c]! - pixels[(row * W + column + 1) * 4 + c]!));
    }
  }
  return worst;
}

const smoothstep = (a: number, b: number, x: number): number => {
  const t = Math.min(1, Math.max(0, (x - a) / (b - a)));
  return t * t * (3 - 2 * t);
};

describe.each([10, 40, 160])('the shoreline seen from %i units away', (distance) => {
  const camera = cameraAt(distance);
  // the pixel pairs that straddle the shore (x = 0 between their surface points)
  const x = (column: number, row: number): number => surfacePoint(camera, column, row)?.x ?? NaN;
  const straddles = (column: number, row: number): boolean => x(column, row) < 0 && x(column + 1, row) >= 0;

  it('has no hard line where the water meets the land: the largest step across the shore is under 30% of the hard line\'s', () => {
    const hard = shoreFrame(camera, {});
    const soft = shoreFrame(camera, { shorelineWidth: WIDTH });
    expect(soft.lastFrame).toMatchObject({ reusedOpaque: true, softShore: true });
    const before = largestStep(hard.pixels, straddles);
    const after = largestStep(soft.pixels, straddles);
    // without the fade the water meets the bed in a step of the sky's reflection and the water's colour
    expect(before).toBeGreaterThan(0.15);
    // the fade spans at least six pixels (smoothstep's steepest step over six: a quarter of the
    // whole change), far away too. Measured 2.2%, 1.7% and 6.0% of the hard line's step at 10,
    // 40 and 160 (the bed's own largest step beside the shore: 1.4, 0.7 and 0.9 hundredths)
    expect(after).toBeLessThan(0.3 * before);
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
        const depth = depthSeen(camera, column, row);
        // where the width spans fewer than nine pixels' change of depth, the shader widens it (not this model)
        const perPixel = Math.abs(depthSeen(camera, column + 1, row) - depth) + Math.abs(depthSeen(camera, column, row + 1) - depth);
        if (9 * perPixel > WIDTH) continue;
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
    const camera = new THREE.PerspectiveCamera(45, 1, 0.1, 500);
    camera.position.set(-20, -1, 10); // under the water, above the bed (y = -3 there)
    camera.lookAt(0, 0, 0);
    camera.updateMatrixWorld();
    expect(shoreFrame(camera, { shorelineWidth: WIDTH }).lastFrame).toMatchObject({ softShore: false });
  });
});
