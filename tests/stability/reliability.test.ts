import * as THREE from 'three';
import { compareImages, createHeadlessRenderer, type HeadlessRenderer } from '@shoal/testkit';
import { createLakeScene } from '@shoal/three';
import { seededRandom } from '../helpers/random';
import { recordStability } from '../helpers/stability';

let kit: HeadlessRenderer;
beforeAll(() => {
  kit = createHeadlessRenderer({ width: 48, height: 48 });
});
afterAll(() => kit.dispose());

it('10,000 frames with a moving camera and changing options: memory and program count stay flat', () => {
  // a light terrain (16² cells) keeps 10,000 frames of three passes inside a minute on llvmpipe
  const lake = createLakeScene({ terrain: { segments: 16 } });
  const random = seededRandom(5);
  const snapshot = () => ({ ...kit.renderer.info.memory, programs: kit.renderer.info.programs!.length });
  let warm: ReturnType<typeof snapshot> | null = null;
  for (let frame = 0; frame < 10_000; frame++) {
    const angle = frame * 0.003;
    lake.camera.position.set(Math.cos(angle) * 70, 8 + 12 * Math.sin(angle * 0.7), Math.sin(angle) * 70);
    lake.camera.lookAt(0, 0, 0);
    lake.camera.updateMatrixWorld();
    if (frame % 250 === 0) {
      // every option a GUI offers, in rotation; the Fresnel define recompiles (a second program)
      lake.water.refraction = frame % 500 === 0 ? 'reuse' : 'separate';
      lake.water.resolutionScale = [0.25, 0.5, 1][frame % 3]!;
      lake.water.material.fresnel = frame % 1000 < 500 ? 'exact' : 'schlick';
      lake.water.material.uniforms.rippleStrength.value = random() * 0.05;
      lake.terrain.material.uniforms.seed.value = Math.floor(random() * 100);
    }
    lake.water.update(1 / 60);
    kit.renderer.render(lake.scene, lake.camera);
    if (frame === 2000) warm = snapshot();
  }
  const end = snapshot();
  expect(warm).not.toBeNull();
  expect(end).toEqual(warm);
  lake.dispose();
  recordStability({
    id: '10',
    case: '10,000 frames, moving camera, options changing every 250 frames',
    breaks: 'per-frame allocation, targets or programs created on every change',
    naive: '—',
    shoal: 'targets resized in place, one program per Fresnel variant, nothing allocated per frame',
    measured: `renderer.info after 2,000 frames and after 10,000: ${JSON.stringify(warm)} and ${JSON.stringify(end)}`,
  });
}, 600_000);

it('200 random resizes, 1×1 included: no leak, no error, and the final image equals a fresh render', () => {
  const lake = createLakeScene({ time: 1, terrain: { segments: 32 } });
  kit.setSize(64, 64);
  kit.renderer.render(lake.scene, lake.camera);
  const before = { ...kit.renderer.info.memory };
  const random = seededRandom(9);
  const sizes: Array<[number, number]> = [[1, 1], [1, 64], [64, 1]];
  for (let i = 0; i < 200; i++) {
    const [w, h] = sizes[i] ?? [1 + Math.floor(random() * 200), 1 + Math.floor(random() * 200)];
    kit.setSize(w, h);
    lake.camera.aspect = w / h;
    lake.camera.updateProjectionMatrix();
    kit.renderer.render(lake.scene, lake.camera);
  }
  kit.setSize(64, 64);
  lake.camera.aspect = 1;
  lake.camera.updateProjectionMatrix();
  kit.renderer.render(lake.scene, lake.camera);
  // before the read, which clears what earlier calls left
  expect(kit.gl.getError()).toBe(kit.gl.NO_ERROR);
  const after = kit.readPixels();
  expect(kit.renderer.info.memory).toEqual(before);
  const fresh = createHeadlessRenderer({ width: 64, height: 64 });
  const again = createLakeScene({ time: 1, terrain: { segments: 32 } });
  fresh.renderer.render(again.scene, again.camera);
  const comparison = compareImages(after, fresh.readPixels(), { threshold: 0 });
  again.dispose();
  fresh.dispose();
  lake.dispose();
  expect(comparison.mismatched).toBe(0);
  recordStability({
    id: '11',
    case: '200 random resizes, 1×1 included',
    breaks: 'targets that follow the drawing buffer: zero-sized or stale targets, leaked textures',
    naive: '—',
    shoal: 'targets follow every size down to 1×1 and back; memory unchanged; the final frame is pixel-identical to a fresh renderer\'s',
    measured: `textures/geometries before and after: ${JSON.stringify(before)}; ${comparison.mismatched} pixels differ from the fresh render`,
  });
});

void THREE;
