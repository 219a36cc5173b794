// Beer–Lambert absorption (issue 17): over a ramp bed seen straight down through flat, still water
// (refracted from the opaque pass's copy and from a separate pass, each with its own depth),
// each pixel is the bed's light times exp(−σ·d) for the depth d of water above the bed there,
// times the share (1 − F) the surface lets through: the expected colour is computed here in
// float64 from the ramp's geometry and the exact Fresnel, independently of the water's code.
import * as THREE from 'three';
import { createHeadlessRenderer, type HeadlessRenderer } from '@shoal/testkit';
import { WaterSystem } from '@shoal/three';
import { floatFrame } from '../helpers/images';
import { fresnelExact } from '@shoal/reference';
import { absorptionShoreMiss } from '../helpers/absorptionShore';

const W = 96;
const HALF = 16; // the orthographic view's half-width in world units
const SIGMA = [0.1, 0.3, 0.6] as const; // per world unit
/** The bed's depth below the water at world x: 0.2 at x = −20, falling 0.25 a unit. */
const depthAt = (x: number) => 0.2 + 0.25 * (x + 20);
/** sRGB's encoding of a linear value, in [0, 1]. */
const encode = (v: number) => (v <= 0.0031308 ? 12.92 * v : 1.055 * v ** (1 / 2.4) - 0.055);

let kit: HeadlessRenderer;
beforeAll(() => {
  kit = createHeadlessRenderer({ width: W, height: W });
});
afterAll(() => kit.dispose());

function rampFrame(absorption: number | readonly number[], refraction: 'reuse' | 'separate' = 'reuse', resolutionScale = 1, depthAtOrigin = depthAt(0)) {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x000000); // reflects black: the pixel is the refraction alone
  const bed = new THREE.Mesh(new THREE.PlaneGeometry(40, 40).rotateX(-Math.PI / 2), new THREE.MeshBasicMaterial({ color: 0xffffff }));
  bed.geometry.rotateZ(-Math.atan(0.25));
  bed.position.set(0, -depthAtOrigin, 0);
  const water = new WaterSystem({ size: 40, resolutionScale, rippleStrength: 0, normalStrength: 0, specularStrength: 0, waterColor: 0x000000, waterOpacity: 0, fresnel: 'exact', refraction, absorption: absorption as never });
  scene.add(bed, water);
  const camera = new THREE.OrthographicCamera(-HALF, HALF, HALF, -HALF, 0.1, 100);
  camera.position.set(0, 30, 0);
  camera.up.set(0, 0, -1);
  camera.lookAt(0, 0, 0);
  camera.updateMatrixWorld();
  // into a target, as a post-processing chain draws (headless-gl's canvas cannot hand over its depth)
  const view = new THREE.WebGLRenderTarget(W, W, { depthBuffer: true });
  view.texture.colorSpace = THREE.SRGBColorSpace;
  kit.renderer.setRenderTarget(view);
  kit.renderer.render(scene, camera);
  kit.renderer.render(scene, camera);
  const image = kit.readPixels(view);
  kit.renderer.setRenderTarget(null);
  view.dispose();
  const lastFrame = { ...water.lastFrame };
  water.dispose();
  bed.geometry.dispose();
  bed.material.dispose();
  return { image, lastFrame };
}

describe('Beer–Lambert absorption at the shore (WebGL, a separate refraction at half size)', () => {
  const F = fresnelExact(1, 1, 1.333);
  // The bed rising out of the water at x = −8: a separate pass at half size clips away the land
  // above the water, so its texels at the shore hold nothing: their far plane made the water
  // there absorb as if deep (black, 232 levels off), and their clear colour dimmed the bed's (20
  // levels with the path mended alone). Both are read over the texels that hold a bed, whose
  // centres lie within a texel of the pixel's: so each pixel lies between its own depth's colour
  // and that of the water a texel further out, to 8-bit rounding (measured: within, in every channel)
  it('at the shore, at half the view\'s resolution: no ring of deep water where the bed leaves the water', () => {
    const { image, lastFrame } = rampFrame([...SIGMA], 'separate', 0.5, 2);
    expect(lastFrame).toMatchObject({ refraction: true, absorbed: true });
    const { worst, compared } = absorptionShoreMiss(image.data, W, HALF, SIGMA, 1 - F);
    expect(compared).toBe(204);
    expect(worst).toBeLessThanOrEqual(0);
  });
});

describe.each(['reuse', 'separate'] as const)('Beer–Lambert absorption (WebGL, %s refraction)', (refraction) => {
  const F = fresnelExact(1, 1, 1.333);

  it('each pixel over a ramp bed is exp(−σ·d) of the bed\'s light, through the surface\'s 1 − F', () => {
    const { image, lastFrame } = rampFrame([...SIGMA], refraction);
    expect(lastFrame).toMatchObject({ reusedOpaque: refraction === 'reuse', refraction: refraction === 'separate', absorbed: true });
    const row = W >> 1;
    let worst = 0;
    let compared = 0;
    for (let column = 4; column < W - 4; column++) {
      const x = -HALF + (2 * HALF * (column + 0.5)) / W;
      for (let c = 0; c < 3; c++) {
        const expected = 255 * encode((1 - F) * Math.exp(-SIGMA[c]! * depthAt(x)));
        worst = Math.max(worst, Math.abs(image.data[(row * W + column) * 4 + c]! - expected));
        compared++;
      }
    }
    expect(compared).toBe(264);
    // two 8-bit roundings (the copy's and the target's) and the 24-bit depth (measured: 0.62 levels at worst)
    expect(worst).toBeLessThanOrEqual(1.5);
  });

  // measured 0.62 levels, as at full resolution; the nearest depth texel's point (beside the pixel's) gave 2.0
  it('at half the view\'s resolution too (the separate pass\'s default): the depth is filtered as the colour is, no steps', () => {
    const { image } = rampFrame([...SIGMA], refraction, 0.5);
    const row = W >> 1;
    let worst = 0;
    for (let column = 4; column < W - 4; column++) {
      const x = -HALF + (2 * HALF * (column + 0.5)) / W;
      for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(image.data[(row * W + column) * 4 + c]! - 255 * encode((1 - F) * Math.exp(-SIGMA[c]! * depthAt(x)))));
    }
    expect(worst).toBeLessThanOrEqual(1.5);
  });

  it('the colour falls as exp(−σ d) along the ramp: its logarithm\'s slope against depth is −σ, per channel', () => {
    const { image } = rampFrame([...SIGMA], refraction);
    const row = W >> 1;
    const decode = (v: number) => { const s = v / 255; return s <= 0.04045 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4; };
    for (let c = 0; c < 3; c++) {
      // least squares of ln(linear value) on depth, over the columns still well above black
      const points: Array<[number, number]> = [];
      for (let column = 4; column < W - 4; column++) {
        const v = image.data[(row * W + column) * 4 + c]!;
        if (v < 40) continue;
        points.push([depthAt(-HALF + (2 * HALF * (column + 0.5)) / W), Math.log(decode(v))]);
      }
      expect(points.length).toBeGreaterThan(10);
      const n = points.length;
      const [sx, sy] = points.reduce(([a, b], [x, y]) => [a + x, b + y], [0, 0]);
      const sxx = points.reduce((a, [x]) => a + x * x, 0);
      const sxy = points.reduce((a, [x, y]) => a + x * y, 0);
      const slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
      expect(Math.abs(slope + SIGMA[c]!) / SIGMA[c]!).toBeLessThan(0.03);
    }
  });

  it('the material\'s absorption turns on and off by setting it, and reads give a copy', () => {
    const water = new WaterSystem();
    expect(water.material.absorbs).toBe(false);
    water.material.absorption.set(1, 1, 1); // a copy: changes nothing
    expect([water.material.absorbs, water.material.absorption.toArray()]).toEqual([false, [0, 0, 0]]);
    water.material.absorption = [0.2, 0.4, 0.8];
    expect([water.material.absorbs, water.material.absorption.toArray()]).toEqual([true, [0.2, 0.4, 0.8]]);
    expect(() => { water.material.absorption = [0.2, -1, 0]; }).toThrow('WaterMaterial: absorption[1] must be a finite number in [0, 1000], got -1');
    water.material.absorption = 0;
    expect(water.material.absorbs).toBe(false);
    water.dispose();
  });

  it('dispose() frees the depth it kept', () => {
    const before = { ...kit.renderer.info.memory };
    rampFrame([...SIGMA], refraction);
    expect(kit.renderer.info.memory).toEqual(before);
  });

  it('without absorption the ramp is one colour (waterOpacity\'s constant share), and bad values name the range', () => {
    const { image, lastFrame } = rampFrame(0, refraction);
    expect(lastFrame.absorbed).toBe(false);
    const row = W >> 1;
    const [near, far] = [8, W - 8].map((column) => image.data[(row * W + column) * 4]!);
    expect(near).toBe(far);
    expect(() => new WaterSystem({ absorption: -1 })).toThrow("WaterMaterial: absorption must be a finite number in [0, 1000], got -1");
    expect(() => new WaterSystem({ absorption: [0.1, 'x', 0] as never })).toThrow(/absorption\[1\] must be a finite number in \[0, 1000\]/);
    expect(() => new WaterSystem({ absorption: { r: 1 } as never })).toThrow('WaterMaterial: absorption must be a number or [r, g, b] per world unit, each in [0, 1000], got {"r":1}');
  });
});

describe('Beer–Lambert absorption seen from below', () => {
  it('all the surface shows is dimmed by exp(−σ L) over the eye\'s distance L below it, and it reflects deep water', () => {
    const frame = (absorption: number | readonly number[]) => {
      const scene = new THREE.Scene();
      scene.background = new THREE.Color(0xffffff); // the sky seen up through the surface
      const water = new WaterSystem({ size: 40, rippleStrength: 0, normalStrength: 0, specularStrength: 0, waterColor: 0x000000, waterOpacity: 0, fresnel: 'exact', absorption: absorption as never });
      scene.add(water);
      const camera = new THREE.OrthographicCamera(-HALF, HALF, HALF, -HALF, 0.1, 100);
      camera.position.set(0, -3, 0); // 3 units of water between the eye and the surface
      camera.up.set(0, 0, 1);
      camera.lookAt(0, 0, 0);
      camera.updateMatrixWorld();
      const image = { data: floatFrame(kit, scene, camera, 2) };
      const lastFrame = { ...water.lastFrame };
      const ior = water.material.uniforms.ior.value as number;
      water.dispose();
      return { image, lastFrame, ior };
    };
    const clear = frame(0);
    const absorbed = frame([...SIGMA]);
    expect(absorbed.lastFrame).toMatchObject({ absorbed: true, reflection: false });
    const k = ((W >> 1) * W + (W >> 1)) * 4;
    // Straight up, the surface reflects F₀ = ((n − 1)/(n + 1))² of the water's own side, where
    // nothing stands (no mirror drawn): the clear water reflects the background there (white, as
    // the sky it transmits), the absorbing one deep water (its colour, black). So the ratio of the
    // two frames (linear float targets) is the transmitted share times the transmittance,
    // (1 − F₀) exp(−σ·3); measured within 1.3e-7 of it on llvmpipe (float32), held to 2e-6. Taking
    // the reflected share as the sky's, as before deep water was reflected, is 2% off (shown).
    const f0 = ((absorbed.ior - 1) / (absorbed.ior + 1)) ** 2;
    for (let c = 0; c < 3; c++) {
      const ratio = absorbed.image.data[k + c]! / clear.image.data[k + c]!;
      const expected = (1 - f0) * Math.exp(-SIGMA[c]! * 3);
      expect(Math.abs(ratio - expected) / expected).toBeLessThan(2e-6);
    }
  });
});

describe('Beer–Lambert absorption with a depth it cannot undo', () => {
  it('a logarithmic depth buffer: the frame says it had no path, and draws the constant opacity', () => {
    const logKit = createHeadlessRenderer({ width: 16, height: 16, renderer: { logarithmicDepthBuffer: true } });
    try {
      const scene = new THREE.Scene();
      const bed = new THREE.Mesh(new THREE.PlaneGeometry(40, 40).rotateX(-Math.PI / 2), new THREE.MeshBasicMaterial({ color: 0xffffff }));
      bed.position.y = -3;
      const water = new WaterSystem({ size: 40, absorption: 0.5 });
      scene.add(bed, water);
      const camera = new THREE.PerspectiveCamera(50, 1, 0.5, 100);
      camera.position.set(0, 10, 10);
      camera.lookAt(0, 0, 0);
      camera.updateMatrixWorld();
      const view = new THREE.WebGLRenderTarget(16, 16, { depthBuffer: true });
      logKit.renderer.setRenderTarget(view);
      logKit.renderer.render(scene, camera);
      expect(water.lastFrame).toMatchObject({ reusedOpaque: true, absorbed: false });
      const withAbsorption = logKit.readPixels(view);
      water.material.absorption = 0;
      logKit.renderer.render(scene, camera);
      // the frame the constant opacity draws
      expect(Array.from(withAbsorption.data)).toEqual(Array.from(logKit.readPixels(view).data));
      logKit.renderer.setRenderTarget(null);
      view.dispose();
      water.dispose();
      bed.geometry.dispose();
      bed.material.dispose();
    } finally {
      logKit.dispose();
    }
  });
});
