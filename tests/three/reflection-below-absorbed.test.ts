// From below, past the critical angle, the surface mirrors the water's own side of the plane
// (total internal reflection): the lake bed, seen by light that crossed the water twice — from the
// bed up to the surface, and from the surface down to the eye (issue 17). A flat absorbing water
// over an unlit bed is seen from 1 unit below the plane; each pixel whose ray meets the surface
// past the critical angle is expected to be mix(water colour, bed, exp(−σ·(L₁ + L₂))), L₁ the eye's
// path to the surface and L₂ the reflected ray's on to the bed, and where that ray runs past the
// bed's edge (meeting nothing, deep water), the water's colour itself. Both are traced here in
// float64 from the geometry, as the float64 reference's LakeReference.traceUnderwater absorbs.
import * as THREE from 'three';
import { createHeadlessRenderer, type HeadlessRenderer } from '@shoal/testkit';
import { WaterSystem } from '@shoal/three';
import { floatFrame } from '../helpers/images';

const W = 64;
const SIGMA = [0.05, 0.1, 0.2] as const; // per world unit
const EYE_DEPTH = 1;
const BED_DEPTH = 4;
const BED_HALF = 40; // the bed's half-side, around the eye: far rays run past it
const BED_COLOUR = [0.8, 0.55, 0.25] as const; // linear
const IOR = 1.333;

let kit: HeadlessRenderer;
beforeAll(() => {
  kit = createHeadlessRenderer({ width: W, height: W });
});
afterAll(() => kit.dispose());

const camera = new THREE.PerspectiveCamera(50, 1, 0.1, 400);
camera.position.set(0, -EYE_DEPTH, 0);
camera.lookAt(0, -EYE_DEPTH + Math.tan((18 * Math.PI) / 180) * 10, -10);
camera.updateMatrixWorld();

/** The view from below, over the bed or (`withBed` false) over nothing at all. */
function frame(absorption: readonly number[], { withBed = true, skipEmptyPasses = true } = {}) {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0.3, 0.5, 0.9);
  const bed = new THREE.Mesh(new THREE.PlaneGeometry(2 * BED_HALF, 2 * BED_HALF).rotateX(-Math.PI / 2), new THREE.MeshBasicMaterial({ color: new THREE.Color().setRGB(...BED_COLOUR, THREE.LinearSRGBColorSpace) }));
  bed.position.y = -BED_DEPTH;
  if (withBed) scene.add(bed);
  const water = new WaterSystem({ size: 300, rippleStrength: 0, normalStrength: 0, specularStrength: 0, ior: IOR, waterColor: 0x10304a, resolutionScale: 1, absorption: absorption as never, skipEmptyPasses });
  scene.add(water);
  const image = floatFrame(kit, scene, camera, 2);
  const scatter = water.material.uniforms.waterColor.value.toArray() as number[];
  const lastFrame = { ...water.lastFrame };
  water.dispose();
  bed.geometry.dispose();
  bed.material.dispose();
  return { image, scatter, lastFrame };
}

/** The largest channel difference from the water's colour over the pixels that look up past the critical angle. */
function worstFromDeepWater(image: Float32Array | number[], scatter: number[]): { worst: number; count: number } {
  let worst = 0;
  let count = 0;
  for (let row = 0; row < W; row++) {
    for (let column = 0; column < W; column++) {
      if (trace(column, row).kind === 'other') continue;
      const k = (row * W + column) * 4;
      for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(image[k + c]! - scatter[c]!));
      count++;
    }
  }
  return { worst, count };
}

type Seen = { kind: 'mirrored bed'; path: number } | { kind: 'deep water' } | { kind: 'other' };

/** What the pixel's centre ray meets, and over how much water. */
function trace(column: number, row: number): Seen {
  const eye = camera.position.clone();
  const dir = new THREE.Vector3(((column + 0.5) / W) * 2 - 1, 1 - ((row + 0.5) / W) * 2, 0.5).unproject(camera).sub(eye).normalize();
  // up to the surface, past the critical angle by a margin (a pixel's spread), else something else
  const critical = Math.sqrt(1 - 1 / (IOR * IOR)); // the cosine to the normal where reflection becomes total
  if (dir.y <= 0 || dir.y > critical - 0.04) return { kind: 'other' };
  const up = EYE_DEPTH / dir.y;
  const down = BED_DEPTH / dir.y; // the reflected ray, mirrored: the same slope down to the bed
  const reach = (EYE_DEPTH + BED_DEPTH) / dir.y;
  const bedX = eye.x + dir.x * reach;
  const bedZ = eye.z + dir.z * reach;
  const inside = Math.max(Math.abs(bedX), Math.abs(bedZ));
  // a pixel's reach along the bed of the edge: left out
  const margin = 3 * (2 / W) * reach;
  if (Math.abs(inside - BED_HALF) < margin) return { kind: 'other' };
  return inside < BED_HALF ? { kind: 'mirrored bed', path: up + down } : { kind: 'deep water' };
}

describe('from below, the mirrored lake bed is absorbed over its own path as well as the eye\'s (WebGL)', () => {
  it('each pixel past the critical angle is exp(−σ·(L₁ + L₂)) of the bed, and deep water where the reflected ray meets nothing', () => {
    const { image, scatter, lastFrame } = frame([...SIGMA]);
    expect(lastFrame).toMatchObject({ reflection: true, absorbed: true });
    const counts = { bed: 0, deep: 0 };
    let worst = 0;
    for (let row = 0; row < W; row++) {
      for (let column = 0; column < W; column++) {
        const seen = trace(column, row);
        if (seen.kind === 'other') continue;
        const k = (row * W + column) * 4;
        for (let c = 0; c < 3; c++) {
          const expected = seen.kind === 'deep water' ? scatter[c]! : scatter[c]! + (BED_COLOUR[c]! - scatter[c]!) * Math.exp(-SIGMA[c]! * seen.path);
          worst = Math.max(worst, Math.abs(image[k + c]! - expected));
        }
        counts[seen.kind === 'deep water' ? 'deep' : 'bed']++;
      }
    }
    expect(counts.bed).toBeGreaterThan(300);
    expect(counts.deep).toBeGreaterThan(100);
    // within the mirror's 24-bit depth over these distances (measured 1.3e-4 on llvmpipe, a float
    // target; an 8-bit level is 0.004). The mirror's image unabsorbed over its own path, as before,
    // is 0.42 off (shown).
    expect(worst).toBeLessThan(1e-3);
  });

  it('with nothing under the water the mirror is skipped, and every pixel past the critical angle is deep water, as the drawn mirror gives', () => {
    // skipEmptyPasses (the default) draws no mirror: nothing stands on the eye's side of the plane.
    // Before, the shading then took the sky along the reflected ray, which from below points down
    // into the water (the background's blue here: 0.60 off; shown).
    const skipped = frame([...SIGMA], { withBed: false });
    expect(skipped.lastFrame).toMatchObject({ reflection: false, absorbed: true });
    const drawn = frame([...SIGMA], { withBed: false, skipEmptyPasses: false });
    expect(drawn.lastFrame).toMatchObject({ reflection: true, absorbed: true });
    for (const { image, scatter } of [skipped, drawn]) {
      const { worst, count } = worstFromDeepWater(image, scatter);
      expect(count).toBeGreaterThan(500);
      // deep water is the water's colour exactly (absorbed by itself on the way to the eye): a
      // float target, so only float32 rounding
      expect(worst).toBeLessThan(1e-3);
    }
  });
});
