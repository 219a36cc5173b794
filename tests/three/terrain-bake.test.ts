// A static terrain's heights computed once (createTerrain's bakeHeights, TerrainHeightBake) instead
// of three noise evaluations per vertex in every pass: the same image as per-vertex noise, baked
// values that agree with the float64 oracle at their own vertices, baked again after a change.
import * as THREE from 'three';
import { createHeadlessRenderer, type HeadlessRenderer, type RGBA8Image } from '@shoal/testkit';
import { createLakeScene, createTerrain } from '@shoal/three';
import { terrainGradient, terrainHeight, type TerrainParameters } from '@shoal/reference';
import { compiledCode, maxDiff } from '../helpers/images';

const SIZE = 96;
let kit: HeadlessRenderer;
beforeAll(() => {
  kit = createHeadlessRenderer({ width: SIZE, height: SIZE });
});
afterAll(() => kit.dispose());

/** The lake drawn `frames` times (water, reflection and all), then its image. */
function lakeImage(bakeHeights: boolean, frames = 1, seed = 1) {
  const lake = createLakeScene({ time: 2, terrain: { bakeHeights, seed } });
  for (let k = 0; k < frames; k++) kit.renderer.render(lake.scene, lake.camera);
  return { lake, image: kit.readPixels() };
}

/** How the vertex shader three compiled for a material gets a vertex's height (its shoal_terrainAtVertex, preprocessed). */
function vertexHeight(material: THREE.Material): string {
  const code = compiledCode(kit, material, 'vertex');
  const start = code.indexOf('shoal_terrainAtVertex(vec2');
  return code.slice(start, code.indexOf('}', start));
}

describe("the terrain's heights, baked once", () => {
  it('draw the same lake as per-vertex noise, bit for bit, baking once over several frames (mirror pass included)', () => {
    const baked = lakeImage(true, 3);
    const perVertex = lakeImage(false);
    expect(baked.lake.terrain.heightBake?.bakes).toBe(1);
    expect(perVertex.lake.terrain.heightBake).toBeNull();
    expect(baked.lake.water.lastFrame.reflection).toBe(true);
    expect(maxDiff(baked.image, perVertex.image)).toBe(0);
    // the baked program fetches; the per-vertex one evaluates the noise
    expect(vertexHeight(baked.lake.terrain.material)).not.toMatch(/shoal_terrainHeight/);
    expect(vertexHeight(baked.lake.terrain.material)).toMatch(/texelFetch\(\s*shoalHeights/);
    expect(vertexHeight(perVertex.lake.terrain.material)).toMatch(/shoal_terrainHeight/);
    baked.lake.dispose();
    perVertex.lake.dispose();
  });

  it('are baked again after a shape uniform changes (and only then), matching a fresh terrain of that shape', () => {
    const { lake, image: before } = lakeImage(true, 1);
    const bake = lake.terrain.heightBake!;
    const ambient = lake.terrain.material.uniforms.ambientColor.value;
    const kept = ambient.clone();
    ambient.setRGB(1, 0, 0); // a colour: nothing moves, no new bake
    kit.renderer.render(lake.scene, lake.camera);
    expect(bake.bakes).toBe(1);
    ambient.copy(kept);
    lake.terrain.material.uniforms.seed.value = 4;
    kit.renderer.render(lake.scene, lake.camera);
    expect(bake.bakes).toBe(2);
    const changed = kit.readPixels();
    const fresh = lakeImage(false, 1, 4);
    expect(maxDiff(changed, fresh.image)).toBe(0);
    expect(maxDiff(changed, before)).toBeGreaterThan(10); // the seed did change the look
    lake.dispose();
    fresh.lake.dispose();
  });

  it('hold, texel by texel, the float64 height and gradient at their own vertex (the grid mapping is right)', () => {
    const terrain = createTerrain({ segments: 32, size: 80 });
    const scene = new THREE.Scene().add(terrain);
    const camera = new THREE.PerspectiveCamera(50, 1, 0.1, 500);
    camera.position.set(0, 60, 60);
    camera.lookAt(0, 0, 0);
    kit.renderer.render(scene, camera);
    const target = terrain.heightBake!.target;
    const texels = kit.readPixels(target, 'float32');
    const u = terrain.material.uniforms;
    const t: TerrainParameters = { center: [u.center.value.x, u.center.value.y], sigma: [u.sigma.value.x, u.sigma.value.y], amplitude: u.amplitude.value, base: u.base.value, noiseStrength: u.noiseStrength.value, noiseScale: u.noiseScale.value, seed: u.seed.value };
    const position = terrain.geometry.attributes.position!;
    let worstHeight = 0;
    let worstGradient = 0;
    for (let v = 0; v < position.count; v++) {
      const column = v % 33;
      const row = Math.floor(v / 33);
      // readPixels returns rows top-down: texel row r is image row (rows − 1 − r)
      const k = ((32 - row) * 33 + column) * 4;
      const [x, z] = [position.getX(v), position.getZ(v)];
      worstHeight = Math.max(worstHeight, Math.abs(texels.data[k]! - terrainHeight(x, z, t)));
      const [gx, gz] = terrainGradient(x, z, t);
      worstGradient = Math.max(worstGradient, Math.abs(texels.data[k + 1]! - gx), Math.abs(texels.data[k + 2]! - gz));
    }
    // float32 noise at |q| ≤ a few units: heights to ~1e-5 of their size (tests/shaders/terrain.test.ts)
    expect(worstHeight).toBeLessThan(2e-4);
    expect(worstGradient).toBeLessThan(2e-4);
    terrain.dispose();
  });

  describe('where the bake would not hold', () => {
    const camera = new THREE.PerspectiveCamera(50, 1, 0.1, 500);
    camera.position.set(0, 50, 70);
    camera.lookAt(0, -2, 0);
    camera.updateMatrixWorld();
    const options = { seed: 7, segments: 24, size: 80, amplitude: -12 };
    const draw = (on: HeadlessRenderer, ...objects: THREE.Object3D[]): RGBA8Image => {
      const scene = new THREE.Scene().add(...objects);
      on.renderer.render(scene, camera);
      return on.readPixels();
    };
    const perVertex = (o: object = options): RGBA8Image => {
      const terrain = createTerrain({ ...o, bakeHeights: false });
      const image = draw(kit, terrain);
      terrain.dispose();
      return image;
    };

    it('a clone draws as its source, and its source as before, baking or not', () => {
      for (const bakeHeights of [true, false]) {
        const source = createTerrain({ ...options, bakeHeights });
        const before = draw(kit, source);
        const clone = source.clone();
        expect(clone.heightBake).toBe(source.heightBake);
        expect(maxDiff(draw(kit, clone), before)).toBe(0);
        expect(maxDiff(draw(kit, source), before)).toBe(0);
        source.dispose();
      }
    });

    it('moved vertices bake again; a replaced geometry draws per vertex', () => {
      const terrain = createTerrain(options);
      draw(kit, terrain);
      const position = terrain.geometry.attributes.position!;
      for (let v = 0; v < position.count; v++) position.setX(v, position.getX(v) * 0.8);
      position.needsUpdate = true;
      const moved = draw(kit, terrain);
      expect(terrain.heightBake!.bakes).toBe(2);
      const reference = createTerrain({ ...options, bakeHeights: false });
      const refPosition = reference.geometry.attributes.position!;
      for (let v = 0; v < refPosition.count; v++) refPosition.setX(v, refPosition.getX(v) * 0.8);
      refPosition.needsUpdate = true;
      expect(maxDiff(moved, draw(kit, reference))).toBe(0);
      reference.dispose();
      terrain.geometry = new THREE.PlaneGeometry(80, 80, 48, 48).rotateX(-Math.PI / 2);
      const replaced = draw(kit, terrain);
      expect(terrain.heightBake).toBeNull();
      expect(maxDiff(replaced, perVertex({ ...options, segments: 48 }))).toBe(0);
      terrain.dispose();
    });

    it('after a lost context is restored the heights are baked again', () => {
      const restoring = createHeadlessRenderer({ width: SIZE, height: SIZE });
      try {
        const terrain = createTerrain(options);
        const before = draw(restoring, terrain);
        restoring.simulateContextLoss();
        expect(maxDiff(draw(restoring, terrain), before)).toBe(0);
        expect(terrain.heightBake!.bakes).toBe(2);
        terrain.dispose();
      } finally {
        restoring.dispose();
      }
    });

    it('a second renderer without float targets makes the terrain compute per vertex, for both', () => {
      const second = createHeadlessRenderer({ width: SIZE, height: SIZE });
      try {
        const terrain = createTerrain(options);
        draw(kit, terrain);
        const has = second.renderer.extensions.has.bind(second.renderer.extensions);
        second.renderer.extensions.has = (name: string) => name !== 'EXT_color_buffer_float' && has(name);
        const onSecond = draw(second, terrain);
        expect(terrain.heightBake).toBeNull();
        expect(maxDiff(draw(kit, terrain), perVertex())).toBe(0);
        expect(maxDiff(onSecond, perVertex())).toBe(0);
        terrain.dispose();
      } finally {
        second.dispose();
      }
    });

    it("on a bake frame, an ArrayCamera's second view draws in its own viewport", () => {
      const views = [0, 1].map((i) => {
        const view = camera.clone();
        view.viewport = new THREE.Vector4(i * (SIZE / 2), 0, SIZE / 2, SIZE);
        view.aspect = 0.5;
        view.updateProjectionMatrix();
        return view;
      });
      const pair = new THREE.ArrayCamera(views);
      pair.position.copy(camera.position);
      pair.quaternion.copy(camera.quaternion);
      pair.updateMatrixWorld();
      const frame = () => {
        const terrain = createTerrain(options);
        const late = new THREE.Mesh(new THREE.BoxGeometry(6, 6, 6), new THREE.MeshBasicMaterial({ color: 0xff00ff }));
        late.renderOrder = 10; // drawn after the terrain: after the bake, on the first frame
        const scene = new THREE.Scene().add(terrain, late);
        kit.renderer.render(scene, pair);
        const first = kit.readPixels();
        kit.renderer.render(scene, pair);
        terrain.dispose();
        late.geometry.dispose();
        late.material.dispose();
        return { first, second: kit.readPixels() };
      };
      const { first, second } = frame();
      expect(maxDiff(first, second)).toBe(0);
    });
  });

  it('free their target with the terrain; a reflection proxy computes its own coarser grid; bad input is refused', () => {
    const before = kit.renderer.info.memory.textures;
    const terrain = createTerrain({ segments: 16, reflectionSegments: 8 });
    expect(terrain.reflectionProxy!.material).not.toBe(terrain.material);
    expect(terrain.reflectionProxy!.material.uniforms).toBe(terrain.material.uniforms);
    const scene = new THREE.Scene().add(terrain);
    kit.renderer.render(scene, new THREE.PerspectiveCamera());
    expect(kit.renderer.info.memory.textures).toBe(before + 1);
    terrain.dispose();
    expect(kit.renderer.info.memory.textures).toBe(before);
    expect(() => createTerrain({ bakeHeights: 'yes' as never })).toThrow(/bakeHeights.*boolean/);
  });
});
