// No shading work for water pixels hidden behind the scene: the surface draws after every opaque
// object (renderOrder), with the depth test on, and its program neither discards nor writes
// depth, so the GPU's early depth test rejects a hidden fragment before its shader runs — the
// noise, the lookups and the march are never evaluated there.
import * as THREE from 'three';
import { createHeadlessRenderer, type HeadlessRenderer } from '@shoal/testkit';
import { createLakeScene, WaterSystem } from '@shoal/three';
import { compiledCode } from '../helpers/images';

let kit: HeadlessRenderer;
beforeAll(() => {
  kit = createHeadlessRenderer({ width: 64, height: 64 });
});
afterAll(() => kit.dispose());

describe.each(['planar', 'screenSpace'] as const)('hidden water costs nothing to shade (reflectionMethod %s)', (reflectionMethod) => {
  it('the surface draws after every opaque object of the main view, depth-tested', () => {
    const lake = createLakeScene({ time: 1, water: { reflectionMethod } });
    // far behind the water: three sorts opaque objects front to back, so by distance it would draw last
    const far = new THREE.Mesh(new THREE.BoxGeometry(4, 4, 4), new THREE.MeshBasicMaterial({ color: 0x808080 }));
    far.position.copy(lake.camera.position).addScaledVector(lake.camera.getWorldDirection(new THREE.Vector3()), 150);
    lake.scene.add(far);
    const order: THREE.Object3D[] = [];
    lake.scene.traverse((o) => {
      if ((o as THREE.Mesh).isMesh) o.onBeforeRender = (_r, _s, camera) => void (camera === lake.camera && order.push(o));
    });
    kit.renderer.render(lake.scene, lake.camera);
    expect(order[order.length - 1]).toBe(lake.water.surface);
    expect(order.length).toBeGreaterThan(1);
    expect(lake.water.material.depthTest).toBe(true);
    expect(lake.water.material.transparent).toBe(false);
    expect(order).toContain(far);
    far.geometry.dispose();
    far.material.dispose();
    lake.dispose();
  });

  it('its program neither discards nor writes depth (without user clipping planes or a logarithmic depth buffer)', () => {
    const water = new WaterSystem({ size: 20, reflectionMethod });
    const scene = new THREE.Scene();
    scene.add(water);
    const camera = new THREE.PerspectiveCamera(50, 1, 0.1, 100);
    camera.position.set(0, 4, 10);
    camera.lookAt(0, 0, 0);
    kit.renderer.render(scene, camera);
    // what the compiler keeps (three's chunks hold a discard behind #if NUM_CLIPPING_PLANES > 0)
    const code = compiledCode(kit, water.material, 'fragment');
    expect(code).toMatch(/void\s+main/);
    expect(code).not.toMatch(/\bdiscard\b/);
    expect(code).not.toMatch(/gl_FragDepth/);
    water.dispose();
  });
});
