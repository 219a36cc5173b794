// scene.fog on Shoal's water and terrain: each fades to the fog colour exactly as a three
// MeshStandardMaterial at the same distance does. The reference is a black standard material on
// the same surface (its fogged image is the fog factor times the fog colour), so the fogged water
// or terrain must be its unfogged image mixed with the fog colour by that factor, pixel by pixel.
import * as THREE from 'three';
import { createHeadlessRenderer, type HeadlessRenderer, type RGBA8Image } from '@shoal/testkit';
import { createTerrain, WaterSystem } from '@shoal/three';

const W = 96;
let kit: HeadlessRenderer;
beforeAll(() => {
  kit = createHeadlessRenderer({ width: W, height: W });
});
afterAll(() => kit.dispose());

const fogs: Array<[string, () => THREE.Fog | THREE.FogExp2]> = [
  ['Fog (linear)', () => new THREE.Fog(0xffffff, 8, 70)],
  ['FogExp2', () => new THREE.FogExp2(0xffffff, 0.03)],
];

function camera(): THREE.PerspectiveCamera {
  const c = new THREE.PerspectiveCamera(60, 1, 0.5, 500);
  c.position.set(0, 9, 30);
  c.lookAt(0, -2, -20);
  c.updateMatrixWorld();
  return c;
}

function draw(object: THREE.Object3D, fog: THREE.Fog | THREE.FogExp2 | null): RGBA8Image {
  const scene = new THREE.Scene().add(object);
  scene.fog = fog;
  kit.renderer.render(scene, camera());
  scene.remove(object);
  return kit.readPixels();
}

/** Fogged against predicted (unfogged mixed with white by the black reference's factor), over the pixels `of` marks. */
function fogError(unfogged: RGBA8Image, fogged: RGBA8Image, reference: RGBA8Image, of: (k: number) => boolean) {
  let worst = 0;
  let pixels = 0;
  let faded = 0;
  for (let k = 0; k < W * W; k++) {
    if (!of(k)) continue;
    pixels++;
    for (let c = 0; c < 3; c++) {
      const f = reference.data[k * 4 + c]! / 255; // white fog: the black surface shows the factor itself
      const predicted = unfogged.data[k * 4 + c]! * (1 - f) + 255 * f;
      worst = Math.max(worst, Math.abs(fogged.data[k * 4 + c]! - predicted));
      if (f > 0.2) faded++;
    }
  }
  return { worst, pixels, faded };
}

describe('scene.fog', () => {
  it.each(fogs)('%s: the water fades as a MeshStandardMaterial at the same distance does', (_name, makeFog) => {
    const water = new WaterSystem({ size: 120 });
    water.update(1);
    const plain = new THREE.Mesh(new THREE.PlaneGeometry(120, 120).rotateX(-Math.PI / 2), new THREE.MeshStandardMaterial({ color: 0x000000 }));
    const unfogged = draw(water, null);
    const fogged = draw(water, makeFog());
    const reference = draw(plain, makeFog());
    const noFogReference = draw(plain, null);
    // the water's pixels: where the black plane is drawn (not the black background)
    const onWater = (k: number) => reference.data[k * 4]! > 0 && noFogReference.data[k * 4]! === 0;
    const { worst, pixels, faded } = fogError(unfogged, fogged, reference, onWater);
    expect(pixels).toBeGreaterThan(W * W * 0.3);
    expect(faded).toBeGreaterThan(pixels * 0.5); // the fog is thick enough to matter
    // two 8-bit roundings (the unfogged image and the factor) and the fog's own: within 2/255
    expect(worst).toBeLessThanOrEqual(2);
    water.dispose();
    plain.geometry.dispose();
    plain.material.dispose();
  });

  it.each(fogs)("%s: Shoal's terrain fades as a MeshStandardMaterial on the same displaced grid does", (_name, makeFog) => {
    const terrain = createTerrain({ size: 120, segments: 64 });
    // the same triangles the GPU draws: the grid's vertices moved to Terrain.heightAt
    const geometry = terrain.geometry.clone();
    const position = geometry.attributes.position!;
    for (let v = 0; v < position.count; v++) position.setY(v, terrain.heightAt(position.getX(v), position.getZ(v)));
    const plain = new THREE.Mesh(geometry, new THREE.MeshStandardMaterial({ color: 0x000000 }));
    const unfogged = draw(terrain, null);
    const fogged = draw(terrain, makeFog());
    const reference = draw(plain, makeFog());
    const drawn = (k: number) => unfogged.data[k * 4 + 3]! > 0 && (unfogged.data[k * 4]! > 0 || unfogged.data[k * 4 + 1]! > 0);
    const { worst, pixels, faded } = fogError(unfogged, fogged, reference, drawn);
    expect(pixels).toBeGreaterThan(W * W * 0.3);
    expect(faded).toBeGreaterThan(pixels * 0.5);
    expect(worst).toBeLessThanOrEqual(2);
    terrain.dispose();
    geometry.dispose();
    plain.material.dispose();
  });

  it('is off where the material says so (material.fog = false), as with three’s own materials', () => {
    const water = new WaterSystem({ size: 120 });
    water.update(1);
    const unfogged = draw(water, null);
    water.material.fog = false;
    const fogged = draw(water, new THREE.FogExp2(0xffffff, 0.03));
    expect(Array.from(fogged.data)).toEqual(Array.from(unfogged.data));
    water.dispose();
  });
});
