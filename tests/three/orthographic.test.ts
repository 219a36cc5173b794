// An OrthographicCamera (a minimap, an isometric game): every pixel is seen along the same
// direction, so flat water reflects one sky colour with one Fresnel reflectance everywhere, and a
// reflected object appears where the mirror law puts its mirror image under that projection.
import * as THREE from 'three';
import { createHeadlessRenderer, type HeadlessRenderer, type RGBA8Image } from '@shoal/testkit';
import { createTerrain, WaterSystem } from '@shoal/three';
import { maxDiff } from '../helpers/images';

const W = 96;
let kit: HeadlessRenderer;
beforeAll(() => {
  kit = createHeadlessRenderer({ width: W, height: W });
});
afterAll(() => kit.dispose());

const FLAT = { rippleStrength: 0, normalStrength: 0 };

/** Looking down at 40°, the whole view on the water (a perspective camera would see it at many angles). */
function ortho(): THREE.OrthographicCamera {
  const camera = new THREE.OrthographicCamera(-12, 12, 12, -12, 0.1, 200);
  camera.position.set(0, 30, 35);
  camera.lookAt(0, 0, 0);
  camera.updateMatrixWorld();
  return camera;
}

function pixelOf(camera: THREE.Camera, point: THREE.Vector3): { x: number; y: number } {
  const ndc = point.clone().project(camera);
  return { x: (ndc.x * 0.5 + 0.5) * W, y: (0.5 - ndc.y * 0.5) * W };
}

function spread(image: RGBA8Image, pixels: number[]): number {
  let worst = 0;
  for (let c = 0; c < 3; c++) {
    const values = pixels.map((k) => image.data[k * 4 + c]!);
    worst = Math.max(worst, Math.max(...values) - Math.min(...values));
  }
  return worst;
}

describe('OrthographicCamera', () => {
  it('flat water is one colour: one view direction, one Fresnel reflectance, one reflected sky', () => {
    const water = new WaterSystem({ size: 400, ...FLAT });
    const scene = new THREE.Scene().add(water);
    kit.renderer.render(scene, ortho());
    const image = kit.readPixels();
    const all = [...Array(W * W).keys()];
    expect(water.lastFrame.reflection).toBe(false); // nothing above the water to reflect: the sky
    // within 8-bit rounding (a perspective camera this close spans tens of levels: see below)
    expect(spread(image, all)).toBeLessThanOrEqual(1);
    const perspective = new THREE.PerspectiveCamera(60, 1, 0.1, 200);
    perspective.position.copy(ortho().position);
    perspective.lookAt(0, 0, 0);
    kit.renderer.render(scene, perspective);
    expect(spread(kit.readPixels(), all.filter((k) => k >= W * (W / 2)))).toBeGreaterThan(10);
    water.dispose();
  });

  it("shows a box's reflection where its mirror image projects", () => {
    const water = new WaterSystem({ size: 400, ...FLAT, waterColor: 0x000000 });
    const box = new THREE.Mesh(new THREE.BoxGeometry(2, 2, 2), new THREE.MeshBasicMaterial({ color: 0xff2020 }));
    box.position.set(3, 4, -2);
    const scene = new THREE.Scene().add(water, box);
    const camera = ortho();
    kit.renderer.render(scene, camera);
    const withBox = kit.readPixels();
    expect(water.lastFrame.reflection).toBe(true);
    scene.remove(box);
    kit.renderer.render(scene, camera);
    const without = kit.readPixels();
    // the reflection's pixels: reddened water below the box's own image
    const mirrored = pixelOf(camera, new THREE.Vector3(3, -4, -2));
    const direct = pixelOf(camera, box.position);
    let [sx, sy, n] = [0, 0, 0];
    for (let y = 0; y < W; y++) {
      for (let x = 0; x < W; x++) {
        const k = (y * W + x) * 4;
        const reddened = withBox.data[k]! - without.data[k]! > 4 && withBox.data[k + 1]! - without.data[k + 1]! < 2;
        if (reddened && withBox.data[k]! < 200 && Math.hypot(x - direct.x, y - direct.y) > 6) {
          sx += x + 0.5;
          sy += y + 0.5;
          n++;
        }
      }
    }
    expect(n).toBeGreaterThan(20);
    // the centroid of the mirrored box's faces seen: within a pixel or two of its centre's image
    expect(Math.hypot(sx / n - mirrored.x, sy / n - mirrored.y)).toBeLessThan(2.5);
    water.dispose();
    box.geometry.dispose();
    box.material.dispose();
  });

  it("lights Shoal's terrain along the one view direction: its image does not change as the camera backs away along it", () => {
    const terrain = createTerrain({ size: 300, segments: 32, amplitude: -3 });
    const scene = new THREE.Scene().add(terrain);
    const near = ortho();
    const far = ortho();
    far.position.multiplyScalar(4); // along the same line through the origin: the same view
    far.far = 1000;
    far.updateProjectionMatrix();
    far.updateMatrixWorld();
    kit.renderer.render(scene, near);
    const a = kit.readPixels();
    kit.renderer.render(scene, far);
    expect(maxDiff(a, kit.readPixels())).toBeLessThanOrEqual(1);
    terrain.dispose();
  });
});
