// Transparent objects above and below the water. three draws them after every opaque object, the
// water included, so the copy of the opaque pass (which 'reuse' refracts and 'screenSpace' finds
// its reflection in) lacks them: a frame with one beyond the surface draws the separate refraction
// pass, a frame with one on the camera's side the planar reflection, and each shows it. Above the
// water they blend over it as over any surface.
import * as THREE from 'three';
import { createHeadlessRenderer, type HeadlessRenderer, type RGBA8Image } from '@shoal/testkit';
import { WaterSystem, type WaterSystemOptions } from '@shoal/three';

const W = 96;
let kit: HeadlessRenderer;
// a target of the view's size (headless-gl's canvas gives no depth to the screen-space reflection)
let view: THREE.WebGLRenderTarget;
beforeAll(() => {
  kit = createHeadlessRenderer({ width: W, height: W });
  view = new THREE.WebGLRenderTarget(W, W, { depthBuffer: true });
});
afterAll(() => {
  view.dispose();
  kit.dispose();
});

const FLAT = { rippleStrength: 0, normalStrength: 0 };

function ghost(y: number): THREE.Mesh<THREE.BoxGeometry, THREE.MeshBasicMaterial> {
  const box = new THREE.Mesh(new THREE.BoxGeometry(4, 2, 4), new THREE.MeshBasicMaterial({ color: 0xff2020, transparent: true, opacity: 0.6 }));
  box.position.set(0, y, -8);
  return box;
}

const camera = new THREE.PerspectiveCamera(55, 1, 0.1, 100);
camera.position.set(0, 5, 6);
camera.lookAt(0, -1, -8);
camera.updateMatrixWorld();

function frame(options: WaterSystemOptions, objects: THREE.Object3D[]): { image: RGBA8Image; water: WaterSystem } {
  const water = new WaterSystem({ size: 60, ...FLAT, ...options });
  const floor = new THREE.Mesh(new THREE.PlaneGeometry(60, 60).rotateX(-Math.PI / 2), new THREE.MeshBasicMaterial({ color: 0x406040 }));
  floor.position.y = -4; // the lake bed: the refraction has something opaque behind the ghost
  const scene = new THREE.Scene().add(water, floor, ...objects);
  scene.background = new THREE.Color(0x6080a0);
  kit.renderer.setRenderTarget(view);
  kit.renderer.render(scene, camera);
  const image = kit.readPixels(view);
  kit.renderer.setRenderTarget(null);
  floor.geometry.dispose();
  floor.material.dispose();
  return { image, water };
}

/** Mean red excess (r − g) over the image: how much of the red ghost shows. */
function redness(image: RGBA8Image): number {
  let sum = 0;
  for (let k = 0; k < W * W; k++) sum += Math.max(0, image.data[k * 4]! - image.data[k * 4 + 1]!);
  return sum / (W * W);
}

describe('transparent objects', () => {
  it("below the water: 'reuse' draws the separate refraction pass that frame, and shows the object as 'separate' does", () => {
    const below = ghost(-2);
    const reused = frame({ refraction: 'reuse' }, [below]);
    const separate = frame({ refraction: 'separate' }, [below]);
    const without = frame({ refraction: 'reuse' }, []);
    expect(without.water.lastFrame.reusedOpaque).toBe(true); // nothing transparent: the copy serves
    expect(reused.water.lastFrame).toMatchObject({ reusedOpaque: false, refraction: true });
    expect(redness(reused.image)).toBeGreaterThan(redness(without.image) + 3); // seen through the water
    expect(Array.from(reused.image.data)).toEqual(Array.from(separate.image.data));
    for (const f of [reused, separate, without]) f.water.dispose();
    below.geometry.dispose();
    below.material.dispose();
  });

  it("above the water: 'screenSpace' draws the planar reflection that frame, and the object shows in it", () => {
    const above = ghost(2.5);
    const screen = frame({ reflectionMethod: 'screenSpace' }, [above]);
    const planar = frame({ reflectionMethod: 'planar' }, [above]);
    expect(screen.water.lastFrame.screenSpaceReflection).toBe(false);
    expect(Array.from(screen.image.data)).toEqual(Array.from(planar.image.data));
    // the ghost shows in the water: where its mirror image's centre projects, the water is redder than without it
    const without = frame({ reflectionMethod: 'screenSpace' }, []);
    const ndc = new THREE.Vector3(0, -2.5, -8).project(camera);
    const k = Math.floor((0.5 - ndc.y * 0.5) * W) * W + Math.floor((ndc.x * 0.5 + 0.5) * W);
    const excess = (image: RGBA8Image) => image.data[k * 4]! - image.data[k * 4 + 1]!;
    expect(excess(screen.image) - excess(without.image)).toBeGreaterThan(10);
    without.water.dispose();
    // an opaque object there is found on screen (the fallback is for transparent ones only)
    above.material.transparent = false;
    const opaque = frame({ reflectionMethod: 'screenSpace' }, [above]);
    expect(opaque.water.lastFrame.screenSpaceReflection).toBe(true);
    for (const f of [screen, planar, opaque]) f.water.dispose();
    above.geometry.dispose();
    above.material.dispose();
  });

  it("counts only what the camera draws after the opaque pass: another layer or outside the view does not matter, transmission does", () => {
    const reuses = (object: THREE.Object3D): boolean => {
      const { water } = frame({ refraction: 'reuse' }, [object]);
      const reused = water.lastFrame.reusedOpaque;
      water.dispose();
      return reused;
    };
    const below = ghost(-2);
    below.layers.set(3); // the camera sees layer 0 only
    expect(reuses(below)).toBe(true);
    below.layers.set(0);
    below.position.x = 500; // far outside the view
    expect(reuses(below)).toBe(true);
    below.position.x = 0;
    expect(reuses(below)).toBe(false);
    const glass = new THREE.Mesh(below.geometry, new THREE.MeshPhysicalMaterial({ color: 0xff2020, transmission: 1 }));
    glass.position.copy(below.position);
    expect(reuses(glass)).toBe(false);
    below.geometry.dispose();
    below.material.dispose();
    glass.material.dispose();
  });

  it('above the water: blends over it in both refraction modes, and keeps the copy in use', () => {
    const above = ghost(0.5);
    above.scale.y = 0.2; // y 0.3–0.7: wholly above the water
    const reused = frame({ refraction: 'reuse' }, [above]);
    const separate = frame({ refraction: 'separate' }, [above]);
    const without = frame({ refraction: 'reuse' }, []);
    expect(reused.water.lastFrame.reusedOpaque).toBe(true);
    expect(redness(reused.image)).toBeGreaterThan(redness(without.image) + 3);
    expect(redness(separate.image)).toBeGreaterThan(redness(without.image) + 3);
    for (const f of [reused, separate, without]) f.water.dispose();
    above.geometry.dispose();
    above.material.dispose();
  });
});
