import * as THREE from 'three';
import { createHeadlessRenderer, type HeadlessRenderer } from '@shoal/testkit';
import { WaterSystem, type ClipMode } from '@shoal/three';
import { brightCentroid, disposeMeshes, marker, pixel, projectToPixel } from '../helpers/scenes';

const W = 160;
const H = 120;
let kit: HeadlessRenderer;
beforeAll(() => {
  kit = createHeadlessRenderer({ width: W, height: H });
});
afterAll(() => kit.dispose());

function camera(): THREE.PerspectiveCamera {
  const c = new THREE.PerspectiveCamera(55, W / H, 0.1, 200);
  c.position.set(1, 5, 12);
  c.lookAt(0, 0, 0);
  c.updateMatrixWorld();
  return c;
}

/** Renders a black scene holding `objects` and a WaterSystem with full-resolution targets. */
function renderWith(objects: THREE.Object3D[], clipMode: ClipMode) {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0, 0, 0);
  const water = new WaterSystem({ size: 60, level: 0, resolutionScale: 1, clipMode, clipBias: 0, skipEmptyPasses: false, refraction: 'separate' });
  scene.add(water, ...objects);
  const cam = camera();
  kit.renderer.render(scene, cam);
  const reflection = kit.readPixels(water.reflectionTarget);
  const refraction = kit.readPixels(water.refractionTarget);
  disposeMeshes(scene);
  water.dispose();
  return { reflection, refraction, camera: cam };
}

describe.each(['oblique', 'clipPlane'] as const)('reflection and refraction geometry (%s clipping)', (clipMode) => {
  it('a marker above the water appears in the reflection where the mirrored projection predicts, not in the refraction', () => {
    const centre = new THREE.Vector3(2, 1.5, -3);
    const { reflection, refraction, camera: cam } = renderWith([marker([centre.x, centre.y, centre.z], [0.5, 0.5, 0.5])], clipMode);
    // The mirror camera sees the marker where the scene camera would see its mirror image
    // (x, 2·level − y, z), mirrored left-right (see mirrorCamera.ts).
    const [px, py] = projectToPixel(new THREE.Vector3(centre.x, -centre.y, centre.z), cam, W, H, true);
    const found = brightCentroid(reflection, 300);
    expect(found.count).toBeGreaterThan(4);
    expect(Math.abs(found.x - px)).toBeLessThan(1);
    expect(Math.abs(found.y - py)).toBeLessThan(1);
    expect(brightCentroid(refraction, 300).count).toBe(0);
  });

  it('a marker below the water appears in the refraction where the camera sees it, not in the reflection', () => {
    const centre = new THREE.Vector3(-2, -1.5, -2);
    const { reflection, refraction, camera: cam } = renderWith([marker([centre.x, centre.y, centre.z], [0.5, 0.5, 0.5])], clipMode);
    const [px, py] = projectToPixel(centre, cam, W, H);
    const found = brightCentroid(refraction, 300);
    expect(found.count).toBeGreaterThan(4);
    expect(Math.abs(found.x - px)).toBeLessThan(1);
    expect(Math.abs(found.y - py)).toBeLessThan(1);
    expect(brightCentroid(reflection, 300).count).toBe(0);
  });

  it('an object straddling the plane is cut at it: only its upper part reflects, only its lower part refracts', () => {
    // a post from y = −2 to 2; sample its image 1 unit above and 1 unit below the water
    const post = marker([1, 0, -4], [0.4, 4, 0.4]);
    const { reflection, refraction, camera: cam } = renderWith([post], clipMode);
    const upper = new THREE.Vector3(1, 1, -4);
    const lower = new THREE.Vector3(1, -1, -4);
    const bright = (c: [number, number, number]): boolean => c[0] + c[1] + c[2] > 600;
    // reflection: the upper part is seen at the mirror image of upper (= lower), mirrored
    expect(bright(pixel(reflection, ...projectToPixel(lower, cam, W, H, true)))).toBe(true);
    expect(bright(pixel(reflection, ...projectToPixel(upper, cam, W, H, true)))).toBe(false);
    // refraction: the lower part is there, the upper part is clipped away
    expect(bright(pixel(refraction, ...projectToPixel(lower, cam, W, H)))).toBe(true);
    expect(bright(pixel(refraction, ...projectToPixel(upper, cam, W, H)))).toBe(false);
  });
});
