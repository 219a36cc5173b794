import * as THREE from 'three';
import { createHeadlessRenderer, type HeadlessRenderer } from '@shoal/testkit';
import { WaterSystem, type FresnelMode } from '@shoal/three';
import { fresnelExact, schlickCorrected } from '@shoal/reference';
import { disposeMeshes } from '../helpers/scenes';

// Flat water (no ripples, no tint, no glints) over a red floor under a blue sky: the final pixel is
// (1 − R)·red + R·blue, so its channels read R directly (linear output, 8-bit).
const W = 64;
const H = 64;
let kit: HeadlessRenderer;
beforeAll(() => {
  kit = createHeadlessRenderer({ width: W, height: H });
  kit.renderer.outputColorSpace = THREE.LinearSRGBColorSpace;
});
afterAll(() => kit.dispose());

function reflectanceAtCentre(fresnel: FresnelMode, position: THREE.Vector3, target: THREE.Vector3, up = new THREE.Vector3(0, 1, 0)) {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0, 0, 1);
  const floor = new THREE.Mesh(new THREE.PlaneGeometry(4000, 4000).rotateX(-Math.PI / 2), new THREE.MeshBasicMaterial({ color: 0xff0000 }));
  floor.position.y = -1;
  const water = new WaterSystem({ size: 4000, fresnel, rippleStrength: 0, normalStrength: 0, waterOpacity: 0, specularStrength: 0, resolutionScale: 1 });
  scene.add(floor, water);
  const camera = new THREE.PerspectiveCamera(30, W / H, 0.05, 5000);
  camera.position.copy(position);
  camera.up.copy(up);
  camera.lookAt(target);
  camera.updateMatrixWorld();
  kit.renderer.render(scene, camera);
  // the 2×2 pixels around the centre; average them, and their view angle is the centre ray's
  const image = kit.readPixels(null, 'rgba8', { x: W / 2 - 1, y: H / 2 - 1, width: 2, height: 2 });
  const mean = (c: number): number => (image.data[c]! + image.data[4 + c]! + image.data[8 + c]! + image.data[12 + c]!) / (4 * 255);
  const direction = target.clone().sub(position).normalize();
  const cosTheta = Math.abs(direction.y);
  const lastFrame = { ...water.lastFrame };
  disposeMeshes(scene);
  water.dispose();
  return { red: mean(0), blue: mean(2), cosTheta, lastFrame };
}

describe.each([
  ['exact', fresnelExact],
  ['schlick', schlickCorrected],
] as const)('Fresnel in the final image (%s)', (fresnel, reference) => {
  it('at a grazing view (1° above the water) a water pixel is close to the reflected colour', () => {
    const position = new THREE.Vector3(0, 1, 0);
    const target = new THREE.Vector3(0, 1 - Math.tan((1 * Math.PI) / 180) * 200, -200);
    const r = reflectanceAtCentre(fresnel, position, target);
    const expected = reference(r.cosTheta, 1, 1.333);
    expect(expected).toBeGreaterThan(0.85);
    // 8-bit rounding (±0.002) plus the spread of view angles over the 2×2 pixels (±0.01 in R here)
    expect(Math.abs(r.blue - expected)).toBeLessThan(0.015);
    expect(Math.abs(r.red - (1 - expected))).toBeLessThan(0.015);
    expect(r.lastFrame).toMatchObject({ reflection: false, reusedOpaque: true }); // only sky above: analytic
  });

  it('looking straight down a water pixel is close to the refracted colour (R = R0 ≈ 0.02)', () => {
    const r = reflectanceAtCentre(fresnel, new THREE.Vector3(0, 10, 0), new THREE.Vector3(0, 0, 0), new THREE.Vector3(0, 0, -1));
    const r0 = ((1 - 1.333) / (1 + 1.333)) ** 2;
    expect(Math.abs(r.red - (1 - r0))).toBeLessThan(0.006);
    expect(Math.abs(r.blue - r0)).toBeLessThan(0.006);
  });
});

describe('colour management', () => {
  it('composites in linear light and leaves through three\'s output colour space (sRGB here)', () => {
    kit.renderer.outputColorSpace = THREE.SRGBColorSpace;
    try {
      const r = reflectanceAtCentre('exact', new THREE.Vector3(0, 10, 0), new THREE.Vector3(0, 0, 0), new THREE.Vector3(0, 0, -1));
      const r0 = ((1 - 1.333) / (1 + 1.333)) ** 2;
      const encode = (v: number): number => (v <= 0.0031308 ? 12.92 * v : 1.055 * v ** (1 / 2.4) - 0.055);
      // linear mix (1 − R0)·red + R0·blue, then sRGB-encoded: blue 0.0201 → 0.152 (a gamma-space mix would give 0.02)
      expect(Math.abs(r.red - encode(1 - r0))).toBeLessThan(0.006);
      expect(Math.abs(r.blue - encode(r0))).toBeLessThan(0.006);
    } finally {
      kit.renderer.outputColorSpace = THREE.LinearSRGBColorSpace;
    }
  });
});
