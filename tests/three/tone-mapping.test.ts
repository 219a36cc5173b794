// Tone mapping × output colour space: the water reflects a bright (HDR) object as three would draw
// that object's light scaled by the Fresnel reflectance: the mirror's target holds linear,
// unclipped colour (half-float, not tone-mapped), and the water tone-maps and encodes once, at the
// end. The expected colour is independent of the water's code: three draws a plain quad of the
// reflected radiance F·L (F from the float64 exact Fresnel at that pixel's angle) with the same
// tone mapping and output colour space.
import * as THREE from 'three';
import { createHeadlessRenderer, type HeadlessRenderer } from '@shoal/testkit';
import { WaterSystem } from '@shoal/three';
import { fresnelExact } from '@shoal/reference';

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
