// Several water planes in one scene: coplanar waters share one reflection per camera (the first
// drawn renders the mirror over all their screen regions; the others sample it), water at another
// height gets its own. Checked by counting the mirror renders, and against each water drawn alone
// (its own reflection, its own tightened region): the shared image is the same on its pixels.
import * as THREE from 'three';
import { createHeadlessRenderer, type HeadlessRenderer, type RGBA8Image } from '@shoal/testkit';
import { WaterSystem } from '@shoal/three';
import { disposeMeshes, marker } from '../helpers/scenes';

const W = 128;
let kit: HeadlessRenderer;
beforeAll(() => {
  kit = createHeadlessRenderer({ width: W, height: W });
});
afterAll(() => kit.dispose());

const camera = new THREE.PerspectiveCamera(60, 1, 0.1, 200);
camera.position.set(0, 8, 22);
camera.lookAt(0, 0, 0);
camera.updateMatrixWorld();

function pool(x: number, y = 0): WaterSystem {
  const water = new WaterSystem({ size: 18 });
  water.position.set(x, y, 0);
  water.update(1.5);
  return water;
}

/** Renders once; how many times renderer.render ran (the frame and its passes), and the image. */
function frame(scene: THREE.Scene): { renders: number; image: RGBA8Image } {
  const original = kit.renderer.render.bind(kit.renderer);
  let renders = 0;
  kit.renderer.render = (s, c) => {
    renders++;
    original(s, c);
  };
  try {
    kit.renderer.render(scene, camera);
  } finally {
    kit.renderer.render = original;
  }
  return { renders, image: kit.readPixels() };
}

function scene(...waters: WaterSystem[]): THREE.Scene {
  const s = new THREE.Scene();
  s.background = new THREE.Color(0x7090b0);
  s.add(marker([-10, 3, -2], [2, 2, 2], 0xff3030), marker([10, 3, -2], [2, 2, 2], 0x30ff30), ...waters);
  return s;
}

/** The largest channel difference between a and b over the pixels where `alone` differs from `dry` (that water's pixels). */
function differenceOn(a: RGBA8Image, b: RGBA8Image, alone: RGBA8Image, dry: RGBA8Image): { worst: number; pixels: number } {
  let worst = 0;
  let pixels = 0;
  for (let k = 0; k < W * W; k++) {
    if (![0, 1, 2].some((c) => alone.data[k * 4 + c] !== dry.data[k * 4 + c])) continue;
    pixels++;
    for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(a.data[k * 4 + c]! - b.data[k * 4 + c]!));
  }
  return { worst, pixels };
}

describe('several water planes', () => {
  it('coplanar waters share one reflection: one mirror render, and each water looks as it does alone', () => {
    const [left, right] = [pool(-10), pool(10)];
    const both = scene(left, right);
    const shared = frame(both);
    // the frame and one mirror pass ('reuse' refraction copies the frame: no pass of its own)
    expect(shared.renders).toBe(2);
    expect(left.lastFrame).toMatchObject({ reflection: true, reflectionDrawn: true, reflectionShared: false });
    expect(right.lastFrame).toMatchObject({ reflection: true, reflectionDrawn: false, reflectionShared: true });
    // each alone: its own reflection, its own (smaller) region
    const dry = frame(scene()).image;
    both.remove(left, right);
    const leftAlone = frame(scene(left));
    const rightAlone = frame(scene(right));
    expect(leftAlone.renders).toBe(2);
    expect(rightAlone.renders).toBe(2);
    expect(right.lastFrame.reflectionShared).toBe(false);
    for (const [alone, name] of [[leftAlone.image, 'left'], [rightAlone.image, 'right']] as const) {
      const { worst, pixels } = differenceOn(shared.image, alone, alone, dry);
      expect(pixels).toBeGreaterThan(500);
      expect(worst).toBeLessThanOrEqual(1);
    }
    // the right pool samples the left's target, and frees its own
    expect(right.reflection.target.texture).not.toBe(left.reflection.target.texture);
    left.dispose();
    right.dispose();
    disposeMeshes(both);
  });

  it('a coplanar water whose surface the app hid stays hidden after the other\'s passes, as does a hidden underwater view', () => {
    const [left, right] = [pool(-10), pool(10)];
    const both = scene(left, right);
    right.surface.visible = false;
    const view = left.getObjectByName('ShoalWater.underwater')!;
    left.material.absorption = 0.1;
    view.visible = false;
    frame(both);
    // the left water's passes hid both surfaces (they lie in the mirror's plane), then gave them back
    expect(left.lastFrame.reflectionDrawn).toBe(true);
    expect(right.surface.visible).toBe(false);
    expect(left.surface.visible).toBe(true);
    expect(view.visible).toBe(false);
    view.visible = true;
    expect(view.visible).toBe(true);
    left.dispose();
    right.dispose();
    disposeMeshes(both);
  });

  it('water at another height gets its own reflection', () => {
    const [low, high] = [pool(-10), pool(10, 0.5)];
    const s = scene(low, high);
    expect(frame(s).renders).toBe(3);
    expect(low.lastFrame.reflectionShared).toBe(false);
    expect(high.lastFrame).toMatchObject({ reflectionDrawn: true, reflectionShared: false });
    low.dispose();
    high.dispose();
    disposeMeshes(s);
  });

  it('waters unlike in what their target holds (resolution) each draw their own; a disposed owner is not sampled', () => {
    const [a, b] = [pool(-10), pool(10)];
    b.resolutionScale = 1;
    const s = scene(a, b);
    expect(frame(s).renders).toBe(3);
    b.resolutionScale = a.resolutionScale;
    expect(frame(s).renders).toBe(2);
    expect(b.lastFrame.reflectionShared).toBe(true);
    // the owner gone: the other draws its own the next frame
    a.dispose();
    expect(frame(s).renders).toBe(2);
    expect(b.lastFrame).toMatchObject({ reflectionDrawn: true, reflectionShared: false });
    b.dispose();
    disposeMeshes(s);
  });
});
