// Terrain.heightAt and Terrain.raycast: the displaced surface on the CPU, for placement, physics
// and picking, held against what the GPU draws (the baked vertex heights) and the mirror-free
// facts of a raycast (the hit lies on the surface, nothing crossed before it).
import * as THREE from 'three';
import { createHeadlessRenderer, type HeadlessRenderer } from '@shoal/testkit';
import { createTerrain, type Terrain } from '@shoal/three';
import { terrainHeight } from '@shoal/reference';
import { terrainParameters } from '../../packages/three/src/terrainSurface';
import { terrainHeightBound } from '../helpers/tolerance';

let kit: HeadlessRenderer;
beforeAll(() => {
  kit = createHeadlessRenderer({ width: 64, height: 64 });
});
afterAll(() => kit.dispose());

/** The heights the GPU displaced each vertex to: the bake's float target, one texel per vertex. */
function gpuHeights(terrain: Terrain): Float32Array {
  const scene = new THREE.Scene().add(terrain);
  const camera = new THREE.PerspectiveCamera(50, 1, 0.5, 1000);
  camera.position.set(0, 80, 120);
  camera.lookAt(0, 0, 0);
  kit.renderer.render(scene, camera);
  const { width, height, data } = kit.readPixels(terrain.heightBake!.target, 'float32');
  scene.remove(terrain);
  // the image is top-down; vertex k is texel (k mod width, k div width) counted from the bottom row
  return Float32Array.from({ length: width * height }, (_, k) => data[((height - 1 - Math.floor(k / width)) * width + (k % width)) * 4]!);
}

describe('Terrain.heightAt', () => {
  it("is the GPU's vertex heights within float32 bounds, at every vertex of the grid", () => {
    const terrain = createTerrain({ size: 120, segments: 48, seed: 3, noiseStrength: 0.8 });
    const gpu = gpuHeights(terrain);
    const shape = terrainParameters(terrain.material.uniforms);
    const position = terrain.geometry.attributes.position!;
    let worst = 0;
    for (let v = 0; v < position.count; v++) {
      const [x, z] = [position.getX(v), position.getZ(v)];
      // the bake holds the displacement h(x, z) of each vertex (as read by the vertex shader)
      const ratio = Math.abs(terrain.heightAt(x, z) - gpu[v]!) / terrainHeightBound(x, z, shape);
      worst = Math.max(worst, ratio);
    }
    expect(worst).toBeLessThanOrEqual(1);
    expect(gpu.length).toBe(49 * 49);
    terrain.dispose();
  });

  it("follows the terrain's transform (moved, scaled, turned about the vertical) and live shape changes", () => {
    const terrain = createTerrain({ size: 100, segments: 16 });
    const shape = terrainParameters(terrain.material.uniforms);
    terrain.position.set(30, -2, -12);
    terrain.scale.set(2, 0.5, 2);
    terrain.rotation.y = 0.6;
    // the world point (x, z) is the local point R⁻¹((x, z) − p)/s
    const [x, z] = [45, 3];
    const [dx, dz] = [(x - 30) / 2, (z + 12) / 2];
    const [c, s] = [Math.cos(0.6), Math.sin(0.6)];
    const [lx, lz] = [c * dx - s * dz, s * dx + c * dz];
    expect(terrain.heightAt(x, z)).toBeCloseTo(-2 + 0.5 * terrainHeight(lx, lz, shape), 10);
    terrain.material.uniforms.amplitude.value = -12;
    expect(terrain.heightAt(x, z)).toBeCloseTo(-2 + 0.5 * terrainHeight(lx, lz, { ...shape, amplitude: -12 }), 10);
    terrain.dispose();
  });

  it('is NaN outside the square, and rejects non-finite input and a tilted terrain with errors that say why', () => {
    const terrain = createTerrain({ size: 100, segments: 8 });
    expect(terrain.heightAt(50, 0)).toBeCloseTo(terrainHeight(50, 0, terrainParameters(terrain.material.uniforms)), 12); // the edge is on it
    expect(terrain.heightAt(50.01, 0)).toBeNaN();
    expect(() => terrain.heightAt(Number.NaN, 0)).toThrow(/Terrain\.heightAt: x and z must be finite/);
    terrain.rotation.x = 0.2;
    expect(() => terrain.heightAt(0, 0)).toThrow(/Terrain\.heightAt: the terrain is tilted/);
    terrain.dispose();
  });
});

describe('Terrain.raycast', () => {
  it('hits the displaced surface, not the flat grid: the first crossing, with its normal', () => {
    const terrain = createTerrain({ size: 160, segments: 64, seed: 2 });
    terrain.position.set(5, 1, 0);
    terrain.updateMatrixWorld();
    const raycaster = new THREE.Raycaster();
    // straight down onto the valley floor, and a slanting ray from a bank across the lake
    for (const [origin, target] of [[[10, 40, -6], [10, -40, -6]], [[-70, 12, 30], [40, -8, -20]]] as const) {
      const from = new THREE.Vector3(...origin);
      raycaster.set(from, new THREE.Vector3(...target).sub(from).normalize());
      const hits = raycaster.intersectObject(terrain);
      expect(hits).toHaveLength(1);
      const hit = hits[0]!;
      expect(hit.object).toBe(terrain);
      expect(hit.point.y).toBeCloseTo(terrain.heightAt(hit.point.x, hit.point.z), 6);
      expect(hit.distance).toBeCloseTo(hit.point.distanceTo(from), 9);
      // nothing of the surface before it: every earlier point along the ray is above the ground
      for (let k = 1; k < 400; k++) {
        const p = raycaster.ray.at((hit.distance * k) / 400, new THREE.Vector3());
        const ground = terrain.heightAt(p.x, p.z);
        if (Number.isFinite(ground)) expect(p.y).toBeGreaterThan(ground - 1e-9);
      }
      // the normal is the surface's: perpendicular to its slope along x and z
      const e = 1e-3;
      const along = new THREE.Vector3(2 * e, terrain.heightAt(hit.point.x + e, hit.point.z) - terrain.heightAt(hit.point.x - e, hit.point.z), 0);
      expect(Math.abs(hit.normal!.dot(along.normalize()))).toBeLessThan(1e-5);
      expect(hit.normal!.y).toBeGreaterThan(0);
    }
    // the valley floor lies well below the flat grid (at the terrain's y = 1), where three's own raycast would stop
    raycaster.set(new THREE.Vector3(5, 40, 0), new THREE.Vector3(0, -1, 0));
    expect(raycaster.intersectObject(terrain)[0]!.point.y).toBeLessThan(0);
    terrain.dispose();
  });

  it('marches on past a crossing from the wrong side, sees live shape changes, and steps over no feature of a coarse grid', () => {
    const terrain = createTerrain({ size: 160, segments: 64 });
    const raycaster = new THREE.Raycaster();
    // from inside the west bank, level at y = 1: out of the ground into the valley (from below:
    // not a front face), then into the east bank from above
    raycaster.set(new THREE.Vector3(-75, 1, 0), new THREE.Vector3(1, 0, 0));
    const hits = raycaster.intersectObject(terrain);
    expect(hits).toHaveLength(1);
    expect(hits[0]!.point.x).toBeGreaterThan(0);
    expect(hits[0]!.point.y).toBeCloseTo(terrain.heightAt(hits[0]!.point.x, 0), 6);
    // a deeper valley, set live (the geometry's bounds not updated): the ray finds its new floor
    terrain.material.uniforms.amplitude.value = -25;
    raycaster.set(new THREE.Vector3(0, 40, 0), new THREE.Vector3(0, -1, 0));
    const floor = raycaster.intersectObject(terrain)[0]!;
    expect(floor.point.y).toBeCloseTo(terrain.heightAt(0, 0), 6);
    expect(floor.point.y).toBeLessThan(-10);
    terrain.dispose();
    // a narrow hill on a two-cell grid: the level ray at half its height still meets it
    // (centred between where half-cell steps from x = −39 would sample: −19 and 1)
    const hill = createTerrain({ size: 80, segments: 2, amplitude: 9, base: 0, sigma: [3, 3], center: [-9, 0], noiseStrength: 0 });
    raycaster.set(new THREE.Vector3(-39, 4.5, 0), new THREE.Vector3(1, 0, 0));
    const side = raycaster.intersectObject(hill)[0]!;
    expect(side.point.x).toBeLessThan(0);
    expect(side.point.y).toBeCloseTo(hill.heightAt(side.point.x, 0), 6);
    hill.dispose();
  });

  it("keeps to the raycaster's near and far, the square's edges and the material's side", () => {
    const terrain = createTerrain({ size: 100, segments: 16 });
    const raycaster = new THREE.Raycaster(new THREE.Vector3(0, 30, 0), new THREE.Vector3(0, -1, 0));
    const ground = terrain.heightAt(0, 0);
    raycaster.far = 30 - ground - 0.01;
    expect(raycaster.intersectObject(terrain)).toHaveLength(0);
    raycaster.far = Infinity;
    expect(raycaster.intersectObject(terrain)).toHaveLength(1);
    // outside the square: no surface
    raycaster.set(new THREE.Vector3(51, 30, 0), new THREE.Vector3(0, -1, 0));
    expect(raycaster.intersectObject(terrain)).toHaveLength(0);
    // from below: the front side faces up, so a ray from underneath passes, unless the material is double-sided
    raycaster.set(new THREE.Vector3(0, -40, 0), new THREE.Vector3(0, 1, 0));
    expect(raycaster.intersectObject(terrain)).toHaveLength(0);
    terrain.material.side = THREE.DoubleSide;
    expect(raycaster.intersectObject(terrain)[0]!.point.y).toBeCloseTo(ground, 6);
    terrain.dispose();
  });
});
