// Shoal inside three's EffectComposer: RenderPass draws the scene into the composer's half-float
// target (the water's passes and its opaque copy then work on that target), OutputPass tone-maps
// and encodes, UnrealBloomPass adds its glow. The reference for each chain is the same scene drawn
// straight to the canvas, which three encodes in each material's shader.
import * as THREE from 'three';
import { EffectComposer } from 'three/examples/jsm/postprocessing/EffectComposer.js';
import { RenderPass } from 'three/examples/jsm/postprocessing/RenderPass.js';
import { OutputPass } from 'three/examples/jsm/postprocessing/OutputPass.js';
import { UnrealBloomPass } from 'three/examples/jsm/postprocessing/UnrealBloomPass.js';
import { createHeadlessRenderer, type HeadlessRenderer, type RGBA8Image } from '@shoal/testkit';
import { createLakeScene, type LakeScene } from '@shoal/three';

const W = 96;
let kit: HeadlessRenderer;
let lake: LakeScene;
beforeAll(() => {
  kit = createHeadlessRenderer({ width: W, height: W });
  lake = createLakeScene({ time: 2 });
});
afterAll(() => {
  lake.dispose();
  kit.dispose();
});

/** Mean and largest channel difference, over the pixels `of` marks. */
function difference(a: RGBA8Image, b: RGBA8Image, of: (k: number) => boolean = () => true): { mean: number; max: number } {
  let [sum, max, n] = [0, 0, 0];
  for (let k = 0; k < W * W; k++) {
    if (!of(k)) continue;
    for (let c = 0; c < 3; c++) {
      const d = Math.abs(a.data[k * 4 + c]! - b.data[k * 4 + c]!);
      sum += d;
      max = Math.max(max, d);
      n++;
    }
  }
  return { mean: sum / n, max };
}

function direct(): RGBA8Image {
  kit.renderer.setRenderTarget(null);
  kit.renderer.render(lake.scene, lake.camera);
  return kit.readPixels();
}

function composed(...extra: Array<UnrealBloomPass>): { image: RGBA8Image; composer: EffectComposer } {
  const composer = new EffectComposer(kit.renderer);
  composer.setSize(W, W);
  composer.addPass(new RenderPass(lake.scene, lake.camera));
  for (const pass of extra) composer.addPass(pass);
  composer.addPass(new OutputPass());
  composer.render();
  return { image: kit.readPixels(), composer };
}

/** Where the water is: the pixels the lake with water and without differ in. */
function waterPixels(): (k: number) => boolean {
  const withWater = direct();
  lake.water.visible = false;
  const without = direct();
  lake.water.visible = true;
  return (k) => [0, 1, 2].some((c) => withWater.data[k * 4 + c] !== without.data[k * 4 + c]);
}

describe('EffectComposer', () => {
  it('RenderPass + OutputPass: the lake as drawn to the canvas, water included (the opaque copy taken from the composer’s target)', () => {
    const water = waterPixels();
    const reference = direct();
    const { image, composer } = composed();
    expect(lake.water.lastFrame).toMatchObject({ reflection: true, reusedOpaque: true });
    // the composer keeps linear half-float colour until OutputPass encodes it once; the canvas
    // path encodes per material into 8 bits, and its copy is decoded from them: a level or two apart
    const onWater = difference(image, reference, water);
    expect(onWater.mean).toBeLessThan(0.75);
    expect(onWater.max).toBeLessThanOrEqual(4);
    expect(difference(image, reference).mean).toBeLessThan(0.75);
    composer.dispose();
  });

  it('with UnrealBloomPass: the glow adds light only (nothing darker than without bloom) and leaves the water drawn', () => {
    const water = waterPixels();
    const plain = composed();
    const bloom = new UnrealBloomPass(new THREE.Vector2(W, W), 0.6, 0.4, 0.3);
    const glowing = composed(bloom);
    let darker = 0;
    let brighter = 0;
    for (let k = 0; k < W * W * 4; k++) {
      if (k % 4 === 3) continue;
      if (glowing.image.data[k]! < plain.image.data[k]! - 1) darker++;
      if (glowing.image.data[k]! > plain.image.data[k]! + 2) brighter++;
    }
    expect(darker).toBe(0);
    expect(brighter).toBeGreaterThan(50); // the bright sky and glints do glow
    // and the water is drawn under the glow: the same chain without it differs there
    lake.water.visible = false;
    const dry = composed(bloom);
    lake.water.visible = true;
    expect(difference(glowing.image, dry.image, water).mean).toBeGreaterThan(10);
    dry.composer.dispose();
    bloom.dispose();
    plain.composer.dispose();
    glowing.composer.dispose();
  });
});
