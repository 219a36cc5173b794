// Shoal's terrain in three's shadows: it casts them with its displaced shape (its depth and
// distance materials displace as its own material does) and receives them. The scene is a lone
// hill under a low sun from +x: its lee (−x) foot lies in the hill's shadow, which only a shadow
// map holding the hill (not the flat grid) can give; a box over flat ground shades what is below it.
import * as THREE from 'three';
import { createHeadlessRenderer, type HeadlessRenderer, type RGBA8Image } from '@shoal/testkit';
import { createTerrain, type Terrain, type TerrainOptions } from '@shoal/three';

const W = 128;
let kit: HeadlessRenderer;
beforeAll(() => {
  kit = createHeadlessRenderer({ width: W, height: W });
  kit.renderer.shadowMap.enabled = true;
});
afterAll(() => kit.dispose());

const ELEVATION = (20 * Math.PI) / 180;
const SUN = new THREE.Vector3(Math.cos(ELEVATION), Math.sin(ELEVATION), 0);
// one colour everywhere, no fine bump: brightness is light and shadow alone
const PLAIN: TerrainOptions = { grassColor: 0x808080, mudColor: 0x808080, sandColor: 0x808080, detailStrength: 0, noiseStrength: 0, sunDirection: [SUN.x, SUN.y, SUN.z], ambientColor: 0x202020 };

function light(kind: 'directional' | 'point' | 'spot'): THREE.DirectionalLight | THREE.PointLight | THREE.SpotLight {
  const l = kind === 'directional' ? new THREE.DirectionalLight(0xffffff, 1) : kind === 'point' ? new THREE.PointLight(0xffffff, 1, 0, 0) : new THREE.SpotLight(0xffffff, 1, 0, 0.7, 0, 0);
  l.position.copy(SUN).multiplyScalar(kind === 'point' ? 45 : 60);
  l.castShadow = true;
  l.shadow.mapSize.set(512, 512);
  if (l instanceof THREE.DirectionalLight) Object.assign(l.shadow.camera, { left: -40, right: 40, top: 40, bottom: -40, near: 1, far: 150 });
  else Object.assign(l.shadow.camera, { near: 1, far: 150 });
  l.shadow.camera.updateProjectionMatrix();
  return l;
}

function view(): THREE.PerspectiveCamera {
  const camera = new THREE.PerspectiveCamera(50, 1, 0.5, 300);
  camera.position.set(0, 70, 0.01);
  camera.lookAt(0, 0, 0);
  camera.updateMatrixWorld();
  return camera;
}

/** Mean brightness of the image around where a world point lands. */
function brightnessAt(image: RGBA8Image, camera: THREE.Camera, point: THREE.Vector3): number {
  const ndc = point.clone().project(camera);
  const [cx, cy] = [Math.floor((ndc.x * 0.5 + 0.5) * W), Math.floor((0.5 - ndc.y * 0.5) * W)];
  let sum = 0;
  for (let y = cy - 1; y <= cy + 1; y++) for (let x = cx - 1; x <= cx + 1; x++) sum += image.data[(y * W + x) * 4]!;
  return sum / 9;
}

function draw(objects: THREE.Object3D[], camera = view()): RGBA8Image {
  const scene = new THREE.Scene().add(...objects);
  kit.renderer.render(scene, camera);
  scene.remove(...objects);
  return kit.readPixels();
}

describe("the terrain's shadows", () => {
  describe.each(['directional', 'point', 'spot'] as const)('from a %s light', (kind) => {
    it.each([true, false])('the hill shades its own lee foot: cast with the displaced shape (baked heights: %s)', (bakeHeights) => {
      const hill: Terrain = createTerrain({ ...PLAIN, size: 80, segments: 96, amplitude: 9, base: 0, sigma: [5, 5], bakeHeights });
      hill.castShadow = hill.receiveShadow = true;
      const sun = light(kind);
      const camera = view();
      const lit = draw([hill, sun]);
      // the lee foot (x = −20, in the 25-unit shadow of the 9-unit hill) and the sunny foot (x = +20): both flat ground, facing the sun alike
      const lee = brightnessAt(lit, camera, new THREE.Vector3(-20, 0, 0));
      const sunny = brightnessAt(lit, camera, new THREE.Vector3(20, 0, 0));
      expect(sunny - lee).toBeGreaterThan(25);
      // not casting: no shadow there
      hill.castShadow = false;
      const unshaded = draw([hill, sun]);
      expect(Math.abs(brightnessAt(unshaded, camera, new THREE.Vector3(-20, 0, 0)) - sunny)).toBeLessThan(4);
      // the shadow program fetches the baked heights where the terrain does
      const shadowMaterial = kind === 'point' ? hill.customDistanceMaterial! : hill.customDepthMaterial!;
      expect(shadowMaterial.defines?.SHOAL_TERRAIN_BAKED !== undefined).toBe(bakeHeights);
      sun.dispose();
      hill.dispose();
    });
  });

  it('receives the shadow of an object over it, only where receiveShadow is on', () => {
    const ground = createTerrain({ ...PLAIN, size: 80, segments: 16, amplitude: 0, base: 0 });
    ground.receiveShadow = true;
    const box = new THREE.Mesh(new THREE.BoxGeometry(6, 6, 6), new THREE.MeshBasicMaterial());
    box.position.set(0, 8, 0);
    box.castShadow = true;
    const sun = light('directional');
    const camera = view();
    // the box's shadow centre: from (0, 8, 0) away from the sun down to y = 0
    const shadowAt = new THREE.Vector3(-8 / Math.tan(ELEVATION), 0, 0);
    const open = new THREE.Vector3(15, 0, 15);
    const image = draw([ground, box, sun], camera);
    expect(brightnessAt(image, camera, open) - brightnessAt(image, camera, shadowAt)).toBeGreaterThan(25);
    ground.receiveShadow = false;
    ground.material.needsUpdate = true;
    const unshaded = draw([ground, box, sun], camera);
    expect(Math.abs(brightnessAt(unshaded, camera, open) - brightnessAt(unshaded, camera, shadowAt))).toBeLessThan(3);
    sun.dispose();
    ground.dispose();
    box.geometry.dispose();
    box.material.dispose();
  });
});
