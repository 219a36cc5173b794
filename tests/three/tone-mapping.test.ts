// Tone mapping × output colour space: the water reflects a bright (HDR) object as three would draw
// that object's light scaled by the Fresnel reflectance: the mirror's target holds linear,
// unclipped colour (half-float, not tone-mapped), and the water tone-maps and encodes once, at the
// end. The expected colour is independent of the water's code: three draws a plain quad of the
// reflected radiance F·L (F from the float64 exact Fresnel at that pixel's angle) with the same
// tone mapping and output colour space.
import * as THREE from 'three';
import { createHeadlessRenderer, type HeadlessRenderer } from '@shoal/testkit';
import { createLakeScene, WaterSystem } from '@shoal/three';
import { fresnelExact } from '@shoal/reference';
import { compareImages, savePNG } from '@shoal/testkit';
import { mkdirSync } from 'node:fs';
import { useEvaluator } from '../helpers/gpu';
import { randomInputs } from '../helpers/random';
import { glsl } from '../../packages/three/src/glsl.generated';

const gpu = useEvaluator();

const W = 96;
let kit: HeadlessRenderer;
beforeAll(() => {
  kit = createHeadlessRenderer({ width: W, height: W });
});
afterAll(() => {
  kit.renderer.toneMapping = THREE.NoToneMapping;
  kit.renderer.outputColorSpace = THREE.SRGBColorSpace;
  kit.dispose();
});

// far above one: an 8-bit or tone-mapped mirror target would clip it before the Fresnel scale
const RADIANCE = new THREE.Color().setRGB(9, 2.5, 0.6, THREE.LinearSRGBColorSpace);
const IOR = 1.333;

const cases: Array<[string, THREE.ToneMapping, THREE.ColorSpace]> = [
  ['ACES filmic, sRGB', THREE.ACESFilmicToneMapping, THREE.SRGBColorSpace],
  ['AgX, sRGB', THREE.AgXToneMapping, THREE.SRGBColorSpace],
  ['Neutral, sRGB', THREE.NeutralToneMapping, THREE.SRGBColorSpace],
  ['ACES filmic, linear output', THREE.ACESFilmicToneMapping, THREE.LinearSRGBColorSpace],
  ['none, sRGB', THREE.NoToneMapping, THREE.SRGBColorSpace],
];

describe('tone mapping and output colour space', () => {
  it.each(cases)("%s: the water's reflection of a bright object is three's own drawing of its light × F", (_name, toneMapping, colorSpace) => {
    kit.renderer.toneMapping = toneMapping;
    kit.renderer.outputColorSpace = colorSpace;
    // flat, black, opaque water with no glint: the pixel is the reflection alone, F·L
    const water = new WaterSystem({ size: 200, rippleStrength: 0, normalStrength: 0, waterColor: 0x000000, waterOpacity: 1, specularStrength: 0, ior: IOR });
    const panel = new THREE.Mesh(new THREE.PlaneGeometry(40, 12), new THREE.MeshBasicMaterial({ color: RADIANCE }));
    panel.position.set(0, 6, -40);
    const scene = new THREE.Scene().add(water, panel);
    const camera = new THREE.PerspectiveCamera(50, 1, 0.5, 300);
    camera.position.set(0, 3, 10);
    camera.lookAt(0, -1, -30);
    camera.updateMatrixWorld();
    kit.renderer.render(scene, camera);
    expect(water.lastFrame.reflection).toBe(true);
    const image = kit.readPixels();
    // the panel's mirror image centre, and the water point that shows it
    const mirrored = new THREE.Vector3(0, -6, -40);
    const ndc = mirrored.clone().project(camera);
    const [px, py] = [Math.floor((ndc.x * 0.5 + 0.5) * W), Math.floor((0.5 - ndc.y * 0.5) * W)];
    // the view ray through that pixel's centre, and the reflectance at its angle to the flat water
    const centre = new THREE.Vector3(((px + 0.5) / W) * 2 - 1, 1 - ((py + 0.5) / W) * 2, 0.5).unproject(camera);
    const direction = centre.sub(camera.position).normalize();
    const F = fresnelExact(-direction.y, 1, IOR);
    expect(F).toBeGreaterThan(0.05); // a glancing view: the reflection is bright enough to measure
    // the expected colour: a quad of radiance F·L filling the view, drawn by three the same way
    const quad = new THREE.Mesh(new THREE.PlaneGeometry(2, 2), new THREE.ShaderMaterial({
      uniforms: { radiance: { value: RADIANCE.clone().multiplyScalar(F) } },
      vertexShader: 'void main() { gl_Position = vec4(position.xy, 0.0, 1.0); }',
      fragmentShader: 'uniform vec3 radiance; void main() { gl_FragColor = vec4(radiance, 1.0);\n#include <tonemapping_fragment>\n#include <colorspace_fragment>\n}',
    }));
    quad.frustumCulled = false;
    kit.renderer.render(new THREE.Scene().add(quad), camera);
    const expected = kit.readPixels();
    for (let c = 0; c < 3; c++) {
      const k = (py * W + px) * 4 + c;
      // half-float targets (11-bit mantissa) and two 8-bit roundings
      expect(Math.abs(image.data[k]! - expected.data[k]!)).toBeLessThanOrEqual(2);
    }
    // red is far out of range: clipped before the Fresnel scale, it would show as F·1 instead
    water.dispose();
    panel.geometry.dispose();
    panel.material.dispose();
    quad.geometry.dispose();
    quad.material.dispose();
  });
});

// three's curves the water undoes on a copy of a tone-mapped canvas ('reuse', 'screenSpace')
// [name, three's constant, its GLSL function, the light range sampled, the round trip's bound]:
// float32 through the curve and back, relative to the value plus 0.05 (measured on llvmpipe: Linear
// 7e-8, Reinhard 5e-7, Cineon 7e-6, ACES 5e-5, AgX 1.5e-3 (its bisection and three Newton steps),
// Neutral 6e-3 (undoing its desaturation subtracts nearly equal numbers)), allowed 2–3 times that
const invertible: Array<[string, THREE.ToneMapping, string, number, number]> = [
  ['Linear', THREE.LinearToneMapping, 'LinearToneMapping', 0.7, 2e-7],
  ['Reinhard', THREE.ReinhardToneMapping, 'ReinhardToneMapping', 3, 1.5e-6],
  ['Cineon', THREE.CineonToneMapping, THREE.REVISION === '163' ? 'OptimizedCineonToneMapping' : 'CineonToneMapping', 3, 2e-5],
  ['ACES filmic', THREE.ACESFilmicToneMapping, 'ACESFilmicToneMapping', 3, 1.5e-4],
  ['AgX', THREE.AgXToneMapping, 'AgXToneMapping', 3, 4e-3],
  ['Neutral', THREE.NeutralToneMapping, 'NeutralToneMapping', 3, 1.5e-2],
];

describe('the inverse tone mappings (glsl/inverse-tone-mapping.glsl)', () => {
  it.each(invertible)("%s: undoes three's own curve, on the GPU, wherever the curve does not clip", (_name, toneMapping, forward, range, bound) => {
    const exposure = 1.3;
    const source = ['#define TONE_MAPPING', `#define SHOAL_INVERSE_TONE_MAPPING ${toneMapping}`,
      THREE.ShaderChunk.tonemapping_pars_fragment.replace('uniform float toneMappingExposure;', `const float toneMappingExposure = ${exposure.toFixed(2)};`),
      glsl['inverse-tone-mapping.glsl']].join('\n');
    const x = randomInputs(4000, [[0, range], [0, range], [0, range], [0, 0]], 7);
    const mapped = gpu.evaluate({ source, expression: `${forward}(x.rgb)`, inputs: x });
    const back = gpu.evaluate({ source, expression: `shoal_inverseToneMapping(${forward}(x.rgb))`, inputs: x });
    let worst = 0;
    let compared = 0;
    for (let i = 0; i < 4000; i++) {
      const y = [0, 1, 2].map((c) => mapped[i * 4 + c]!);
      // where the curve clips (or flattens into black) the light it had is gone: not compared
      if (Math.max(...y) > 0.98 || Math.min(...y) < 0.02) continue;
      compared++;
      for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(back[i * 4 + c]! - x[i * 4 + c]!) / (x[i * 4 + c]! + 0.05));
    }
    expect(compared).toBeGreaterThan(300);
    expect(worst).toBeLessThan(bound);
  });

  it.each(invertible)("%s: 'reuse' works on a tone-mapped canvas, as the separate pass draws it", (_name, toneMapping) => {
    kit.renderer.toneMapping = toneMapping;
    kit.renderer.toneMappingExposure = 1.6; // well into each curve's bend (Linear: a scale)
    kit.renderer.outputColorSpace = THREE.SRGBColorSpace;
    const images = (['separate', 'reuse', 'dry'] as const).map((refraction) => {
      const lake = createLakeScene({ time: 2, water: { refraction: refraction === 'dry' ? 'separate' : refraction } });
      lake.water.visible = refraction !== 'dry';
      // the steady frame (the second): the first also makes the copy and the programs
      kit.renderer.render(lake.scene, lake.camera);
      kit.renderer.render(lake.scene, lake.camera);
      const frame = { image: kit.readPixels(), reused: lake.water.lastFrame.reusedOpaque };
      lake.dispose();
      return frame;
    });
    kit.renderer.toneMappingExposure = 1;
    expect(images[1]!.reused).toBe(true);
    // as on an untone-mapped canvas (water-system.test.ts): the copy's 8 bits, and the banks a ripple reaches
    const comparison = compareImages(images[0]!.image, images[1]!.image, { threshold: 0.1 });
    // This comparison has failed twice in about forty full runs (SSIM 0.71 with ACES on three
    // 0.163, 0.56 with Cineon on the latest), never reproduced alone: the frames of a failure
    // are kept to see which of them is wrong.
    if (comparison.ssim <= 0.97) {
      mkdirSync('test-output', { recursive: true });
      images.forEach((frame, i) => savePNG(`test-output/tone-mapping-${_name}-${['separate', 'reuse', 'dry'][i]}.png`, frame.image));
    }
    expect(comparison.ssim).toBeGreaterThan(0.97);
    expect(comparison.ratio).toBeLessThan(0.01);
    // and on the water itself: the mean difference where the water is drawn (measured on llvmpipe
    // 1.1–1.6 levels, the 8-bit copy's rounding blown up where the curve is flat; a copy refracted
    // without undoing its curve is 4.0–8.8 levels off)
    const [a, b, dry] = [images[0]!.image.data, images[1]!.image.data, images[2]!.image.data];
    let sum = 0;
    let count = 0;
    for (let k = 0; k < a.length; k += 4) {
      if (a[k] === dry[k] && a[k + 1] === dry[k + 1] && a[k + 2] === dry[k + 2]) continue;
      for (let c = 0; c < 3; c++) sum += Math.abs(a[k + c]! - b[k + c]!);
      count += 3;
    }
    expect(sum / count).toBeLessThan(2.5);
  });
});
