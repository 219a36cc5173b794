// A renderer disposed before the things it drew (a second view, a short-lived preview): freeing
// those things later must not throw. three r163 leaves the disposed renderer listening to them
// and frees them in its dead context, which headless-gl (unlike a browser) answers by throwing.
import * as THREE from 'three';
import { createHeadlessRenderer } from '@shoal/testkit';
import { WaterSystem } from '@shoal/three';

it('geometries, materials, textures and targets drawn by a disposed renderer are freed later without an error', () => {
  const kit = createHeadlessRenderer({ width: 32, height: 32 });
  const box = new THREE.Mesh(new THREE.BoxGeometry(2, 2, 2), new THREE.MeshBasicMaterial({ map: new THREE.DataTexture(new Uint8Array([255, 0, 0, 255]), 1, 1) }));
  box.material.map!.needsUpdate = true;
  box.position.set(0, 2, -6);
  const water = new WaterSystem({ size: 40 });
  const target = new THREE.WebGLRenderTarget(32, 32);
  const scene = new THREE.Scene().add(box, water);
  const camera = new THREE.PerspectiveCamera(50, 1, 0.1, 100);
  camera.position.set(0, 3, 6);
  kit.renderer.setRenderTarget(target);
  kit.renderer.render(scene, camera);
  kit.renderer.setRenderTarget(null);
  kit.dispose();
  expect(() => {
    box.geometry.dispose();
    box.material.map!.dispose();
    box.material.dispose();
    water.dispose();
    target.dispose();
  }).not.toThrow();
});
