// reflectionUpdate 'onChange' keeps the copy of the opaque pass ('reuse' refraction, the
// screen-space reflection) while nothing it shows changed: a still camera over a still scene
// copies once, the ripples' clock moving on; what it shows changing, or the renderer's settings for
// it, or invalidate(), takes it again. The kept copy must be the current one: the frame equals the
// one 'always' draws.
import * as THREE from 'three';
import { createHeadlessRenderer, type HeadlessRenderer } from '@shoal/testkit';
import { WaterSystem, type WaterSystemOptions } from '@shoal/three';
import { maxDiff } from '../helpers/images';

const SIZE = 64;
let kit: HeadlessRenderer;
beforeAll(() => {
  kit = createHeadlessRenderer({ width: SIZE, height: SIZE });
});
afterAll(() => kit.dispose());

/** A water over a bed, a box above it and one under it (seen through it: in the copy the refraction samples), drawn into a target with a depth the copy can take. */
function setup(options: WaterSystemOptions = {}) {
  const water = new WaterSystem({ size: 30, reflectionUpdate: 'onChange', resolutionScale: 1, ...options });
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0.5, 0.6, 0.8);
  const sun = new THREE.DirectionalLight(0xffffff, 2);
  sun.position.set(3, 10, 4);
  const material = (color: number) => new THREE.MeshStandardMaterial({ color });
  const bed = new THREE.Mesh(new THREE.PlaneGeometry(40, 40).rotateX(-Math.PI / 2), material(0xb09060));
  bed.position.y = -3;
  const above = new THREE.Mesh(new THREE.BoxGeometry(2, 2, 2), material(0xcc3322));
  above.position.set(-3, 2, 0);
  const under = new THREE.Mesh(new THREE.BoxGeometry(3, 1, 3), material(0x22cc44));
  under.position.set(1, -1.5, 1);
  scene.add(new THREE.AmbientLight(0xffffff, 0.4), sun, bed, above, under, water);
  const camera = new THREE.PerspectiveCamera(50, 1, 0.1, 200);
  camera.position.set(0, 7, 14);
  camera.lookAt(0, -1, 0);
  camera.updateMatrixWorld();
  const view = new THREE.WebGLRenderTarget(SIZE, SIZE, { depthBuffer: true });
  const frame = (): boolean => {
    kit.renderer.setRenderTarget(view);
    kit.renderer.render(scene, camera);
    kit.renderer.setRenderTarget(null);
    return water.lastFrame.opaqueCopyKept;
  };
  const image = () => kit.readPixels(view);
  const dispose = () => {
    water.dispose();
    for (const mesh of [bed, above, under]) {
      mesh.geometry.dispose();
      mesh.material.dispose();
    }
    view.dispose();
  };
  return { water, scene, camera, under, above, frame, image, dispose };
}

describe("reflectionUpdate 'onChange' keeps the opaque pass's copy", () => {
  it("copies the first frame, then not again while nothing changes — the ripples' clock included", () => {
    const { water, frame, dispose } = setup();
    try {
      expect(frame()).toBe(false);
      expect(water.lastFrame.reusedOpaque).toBe(true);
      expect(frame()).toBe(true);
      water.update(0.5);
      expect(frame()).toBe(true);
    } finally {
      dispose();
    }
  });

  it('copies again after a moved object, a moved camera, a renderer setting, invalidate(); every frame without the clear', () => {
    const { water, camera, under, above, frame, dispose } = setup();
    try {
      frame();
      under.position.x += 0.5;
      expect(frame()).toBe(false);
      expect(frame()).toBe(true);
      above.material.color.set(0x2244ff); // a uniform value, no version bump
      expect(frame()).toBe(false);
      camera.position.x += 0.1;
      camera.updateMatrixWorld();
      expect(frame()).toBe(false);
      expect(frame()).toBe(true);
      kit.renderer.toneMappingExposure = 1.5;
      try {
        expect(frame()).toBe(false);
      } finally {
        kit.renderer.toneMappingExposure = 1;
      }
      expect(frame()).toBe(false);
      expect(frame()).toBe(true);
      water.invalidate();
      expect(frame()).toBe(false);
      expect(frame()).toBe(true);
      // a renderer that does not clear holds what earlier renders left: copied every frame
      kit.renderer.autoClear = false;
      try {
        expect(frame()).toBe(false);
        expect(frame()).toBe(false);
      } finally {
        kit.renderer.autoClear = true;
      }
      water.reflectionUpdate = 'always';
      expect(frame()).toBe(false);
      expect(frame()).toBe(false);
    } finally {
      dispose();
    }
  });

  // the plain copy; with absorption, colour and depth; the screen-space reflection, which takes both before the passes
  it.each<[string, WaterSystemOptions, 'reusedOpaque' | 'absorbed' | 'screenSpaceReflection']>([
    ['the colour copy', {}, 'reusedOpaque'],
    ['colour and depth (absorption)', { absorption: [0.4, 0.15, 0.08], waterOpacity: 0 }, 'absorbed'],
    ['colour and depth (screen-space reflection)', { reflectionMethod: 'screenSpace' }, 'screenSpaceReflection'],
  ])("the kept copy is the current one: %s gives the frame 'always' draws", (_name, options, used) => {
    const { water, under, frame, image, dispose } = setup(options);
    try {
      frame();
      under.position.x -= 1.5; // taken again
      frame();
      water.update(0.7);
      expect(frame()).toBe(true);
      expect(water.lastFrame[used]).toBe(true);
      const kept = image();
      water.reflectionUpdate = 'always';
      expect(frame()).toBe(false);
      expect(maxDiff(kept, image())).toBe(0);
      // and the box's move shows: the frame is not the one before it
      under.position.x += 1.5;
      frame();
      expect(maxDiff(kept, image())).toBeGreaterThan(20);
    } finally {
      dispose();
    }
  });
});
