import { mkdirSync, writeFileSync } from 'node:fs';
import * as THREE from 'three';
import { compareImages, createHeadlessRenderer, type HeadlessRenderer } from '@shoal/testkit';
import { createLakeScene, WaterSystem } from '@shoal/three';
import { disposeMeshes, marker } from '../helpers/scenes';

let kit: HeadlessRenderer;
beforeAll(() => {
  kit = createHeadlessRenderer({ width: 192, height: 192 });
  kit.renderer.info.autoReset = false;
});
afterAll(() => kit.dispose());

/** Renders once, counting draw calls and renderer.render invocations (the passes included). */
function renderCounted(scene: THREE.Scene, camera: THREE.Camera) {
  const renderer = kit.renderer;
  const original = renderer.render.bind(renderer);
  let renders = 0;
  renderer.render = (s, c) => {
    renders++;
    original(s, c);
  };
  renderer.info.reset();
  try {
    renderer.render(scene, camera);
  } finally {
    renderer.render = original;
  }
  return { calls: renderer.info.render.calls, renders, image: kit.readPixels() };
}

function saveDiff(name: string, png: Buffer): void {
  mkdirSync('test-output', { recursive: true });
  writeFileSync(`test-output/${name}.png`, png);
}

describe('refraction by reuse of the opaque pass', () => {
  it('gives the paper\'s image within SSIM 0.97 / 1% of pixels, with fewer draw calls and no second scene pass', () => {
    const separate = createLakeScene({ time: 2, water: { refraction: 'separate' } });
    const reuse = createLakeScene({ time: 2, water: { refraction: 'reuse' } });
    const a = renderCounted(separate.scene, separate.camera);
    const b = renderCounted(reuse.scene, reuse.camera);
    expect(separate.water.lastFrame).toMatchObject({ reflection: true, refraction: true, reusedOpaque: false });
    expect(reuse.water.lastFrame).toMatchObject({ reflection: true, refraction: false, reusedOpaque: true });
    expect(b.renders).toBe(a.renders - 1);
    expect(b.calls).toBeLessThan(a.calls);
    // The two differ where a ripple-distorted lookup reaches the banks: the paper's target holds
    // the lake bed there (banks are clipped), the reused frame the bank itself; and in 8-bit
    // sRGB rounding of the reused copy. Measured on llvmpipe: 0.5% of pixels, SSIM 0.987.
    const comparison = compareImages(a.image, b.image, { threshold: 0.1 });
    saveDiff('refraction-reuse-vs-separate', comparison.diffPNG);
    expect(comparison.ssim).toBeGreaterThan(0.97);
    expect(comparison.ratio).toBeLessThan(0.01);
    separate.dispose();
    reuse.dispose();
  });

  it('falls back to the separate pass where a copy cannot be reused (a custom tone mapping the shader cannot undo)', () => {
    const lake = createLakeScene({ water: { refraction: 'reuse' } });
    kit.renderer.toneMapping = THREE.CustomToneMapping;
    try {
      kit.renderer.render(lake.scene, lake.camera);
      expect(lake.water.lastFrame).toMatchObject({ refraction: true, reusedOpaque: false });
    } finally {
      kit.renderer.toneMapping = THREE.NoToneMapping;
      lake.dispose();
    }
  });
});

describe('clipping methods', () => {
  it('oblique near plane and clip plane give the same reflection away from the waterline', () => {
    const images = (['oblique', 'clipPlane'] as const).map((clipMode) => {
      const lake = createLakeScene({ time: 1, water: { clipMode, resolutionScale: 1 } });
      kit.renderer.render(lake.scene, lake.camera);
      const image = kit.readPixels(lake.water.reflectionTarget);
      lake.dispose();
      return image;
    });
    // Only depth differs (the oblique projection moves the far plane too); colours may differ only
    // in the rasterisation of the clipped edge, along the waterline: at most 0.1% of pixels
    // (measured on llvmpipe: none).
    const comparison = compareImages(images[0]!, images[1]!, { threshold: 0.1 });
    saveDiff('reflection-oblique-vs-clipplane', comparison.diffPNG);
    expect(comparison.ratio).toBeLessThan(0.001);
    expect(comparison.ssim).toBeGreaterThan(0.999);
  });
});

describe('passes the frame does not need are skipped', () => {
  const floorScene = (withAbove: boolean, withBelow: boolean) => {
    const scene = new THREE.Scene();
    scene.background = new THREE.Color(0.5, 0.6, 0.8);
    const water = new WaterSystem({ size: 50, refraction: 'separate' });
    scene.add(water);
    if (withBelow) scene.add(marker([0, -2, 0], [40, 0.5, 40], 0x806040));
    if (withAbove) scene.add(marker([3, 2, -3], [1, 1, 1], 0xff0000));
    const camera = new THREE.PerspectiveCamera(50, 1, 0.1, 200);
    camera.position.set(0, 8, 20);
    camera.lookAt(0, 0, 0);
    camera.updateMatrixWorld();
    return { scene, water, camera };
  };

  it.each([
    [true, true, { reflection: true, refraction: true }, 3],
    [false, true, { reflection: false, refraction: true }, 2], // only sky above: shaded analytically
    [true, false, { reflection: true, refraction: false }, 2], // nothing below
    [false, false, { reflection: false, refraction: false }, 1],
  ])('above: %s, below: %s → %o, %i renders', (above, below, passes, renders) => {
    const { scene, water, camera } = floorScene(above, below);
    expect(renderCounted(scene, camera).renders).toBe(renders);
    expect(water.lastFrame).toMatchObject(passes);
    disposeMeshes(scene);
    water.dispose();
  });

  it('runs no pass when the water is out of view (camera facing away)', () => {
    const { scene, water, camera } = floorScene(true, true);
    camera.lookAt(0, 30, 60); // up and away
    camera.updateMatrixWorld();
    water.lastFrame.reflection = false;
    expect(renderCounted(scene, camera).renders).toBe(1);
    expect(water.lastFrame.reflection).toBe(false);
    disposeMeshes(scene);
    water.dispose();
  });

  it('renders the reflection when the background cannot be shaded analytically (a texture)', () => {
    const { scene, water, camera } = floorScene(false, true);
    const texture = new THREE.DataTexture(new Uint8Array([255, 0, 0, 255]), 1, 1);
    texture.needsUpdate = true;
    scene.background = texture;
    renderCounted(scene, camera);
    expect(water.lastFrame.reflection).toBe(true);
    texture.dispose();
    disposeMeshes(scene);
    water.dispose();
  });
});

describe('render targets', () => {
  it('follow the drawing buffer (pixel ratio included) times resolutionScale, and renderer resizes', () => {
    const lake = createLakeScene({ water: { resolutionScale: 0.5, refraction: 'separate' } });
    kit.renderer.render(lake.scene, lake.camera);
    expect([lake.water.reflectionTarget.width, lake.water.reflectionTarget.height]).toEqual([96, 96]);
    kit.renderer.setPixelRatio(2);
    kit.renderer.setSize(150, 100, false);
    kit.renderer.render(lake.scene, lake.camera);
    expect([lake.water.reflectionTarget.width, lake.water.refractionTarget.height]).toEqual([150, 100]);
    kit.renderer.setPixelRatio(1);
    kit.renderer.setSize(192, 192, false);
    lake.water.resolutionScale = 0.25;
    kit.renderer.render(lake.scene, lake.camera);
    expect(lake.water.reflectionTarget.width).toBe(48);
    expect(lake.water.reflectionTarget.texture.type).toBe(THREE.HalfFloatType);
    lake.dispose();
  });

  it('two WaterSystems in one scene each render their passes once, never into their own targets', () => {
    const scene = new THREE.Scene();
    scene.background = new THREE.Color(0.5, 0.6, 0.8);
    const a = new WaterSystem({ size: 20, refraction: 'separate' });
    const b = new WaterSystem({ size: 20, level: -0.5, refraction: 'separate' });
    a.position.x = -12;
    b.position.x = 12;
    scene.add(a, b, marker([0, 2, 0], [2, 2, 2], 0xff0000), marker([0, -3, 0], [60, 1, 60], 0x806040));
    const camera = new THREE.PerspectiveCamera(60, 1, 0.1, 200);
    camera.position.set(0, 15, 30);
    camera.lookAt(0, 0, 0);
    camera.updateMatrixWorld();
    const gl = kit.gl;
    while (gl.getError() !== gl.NO_ERROR);
    const { renders } = renderCounted(scene, camera);
    // the main render and two passes per system; b's surface is drawn inside a's passes with
    // b's previous textures, not with passes of its own (the guard), so no feedback loop
    expect(renders).toBe(1 + 2 + 2);
    expect(gl.getError()).toBe(gl.NO_ERROR);
    expect(a.lastFrame).toMatchObject({ reflection: true, refraction: true });
    expect(b.lastFrame).toMatchObject({ reflection: true, refraction: true });
    disposeMeshes(scene);
    a.dispose();
    b.dispose();
  });
});

describe('resources', () => {
  it('dispose() returns renderer.info.memory to where it was before the system existed', () => {
    const scene = new THREE.Scene();
    const floor = marker([0, -2, 0], [40, 0.5, 40], 0x806040);
    scene.add(floor);
    const camera = new THREE.PerspectiveCamera(50, 1, 0.1, 200);
    camera.position.set(0, 8, 20);
    camera.lookAt(0, 0, 0);
    kit.renderer.render(scene, camera);
    const before = { ...kit.renderer.info.memory };
    for (const refraction of ['separate', 'reuse'] as const) {
      const water = new WaterSystem({ size: 50, refraction });
      scene.add(marker([1, 1, 1], [1, 1, 1]));
      scene.add(water);
      kit.renderer.render(scene, camera);
      expect(kit.renderer.info.memory.textures).toBeGreaterThan(before.textures);
      water.dispose();
      expect(water.parent).toBeNull();
      const extra = scene.children[scene.children.length - 1] as THREE.Mesh;
      extra.geometry.dispose();
      (extra.material as THREE.Material).dispose();
      scene.remove(extra);
      kit.renderer.render(scene, camera);
      expect(kit.renderer.info.memory).toEqual(before);
    }
    disposeMeshes(scene);
  });

  it('50 resizes leak nothing', () => {
    const lake = createLakeScene({ water: { refraction: 'reuse' } });
    kit.renderer.render(lake.scene, lake.camera);
    const before = { ...kit.renderer.info.memory };
    for (let i = 0; i < 50; i++) {
      kit.renderer.setSize(64 + ((i * 37) % 200), 64 + ((i * 53) % 150), false);
      kit.renderer.render(lake.scene, lake.camera);
    }
    expect(kit.renderer.info.memory).toEqual(before);
    kit.renderer.setSize(192, 192, false);
    lake.dispose();
  });
});

describe('update()', () => {
  it('advances the ripple clock and rejects bad steps', () => {
    const water = new WaterSystem();
    water.update(0.5);
    water.update(0.25);
    expect(water.material.uniforms.time.value).toBeCloseTo(0.75, 12);
    // kept modulo the ripple period (3600 s by default), in double precision
    water.update(3600);
    expect(water.material.uniforms.time.value).toBeCloseTo(0.75, 9);
    expect(() => water.update(-1)).toThrow(/update\(deltaSeconds\) must be a finite number in \[0, 1000000\], got -1/);
    expect(() => water.update(Number.NaN)).toThrow(RangeError);
    water.dispose();
  });
});
