// A static terrain's heights computed once (createTerrain's bakeHeights, TerrainHeightBake) instead
// of three noise evaluations per vertex in every pass: the same image as per-vertex noise, baked
// values that agree with the float64 oracle at their own vertices, baked again after a change.
import * as THREE from 'three';
import { createHeadlessRenderer, preprocessGLSL, type HeadlessRenderer, type RGBA8Image } from '@shoal/testkit';
import { createLakeScene, createTerrain } from '@shoal/three';
import { terrainGradient, terrainHeight, type TerrainParameters } from '@shoal/reference';

const SIZE = 96;
let kit: HeadlessRenderer;
beforeAll(() => {
  kit = createHeadlessRenderer({ width: SIZE, height: SIZE });
});
afterAll(() => kit.dispose());

function maxDiff(a: RGBA8Image, b: RGBA8Image): number {
  let worst = 0;
  for (let i = 0; i < a.data.length; i++) worst = Math.max(worst, Math.abs(a.data[i]! - b.data[i]!));
  return worst;
}

/** The lake drawn `frames` times (water, reflection and all), then its image. */
function lakeImage(bakeHeights: boolean, frames = 1, seed = 1) {
  const lake = createLakeScene({ time: 2, terrain: { bakeHeights, seed } });
  for (let k = 0; k < frames; k++) kit.renderer.render(lake.scene, lake.camera);
  return { lake, image: kit.readPixels() };
}

/** The main() of the vertex shader three compiled for a material, as the compiler keeps it. */
function vertexMain(material: THREE.Material): string {
  const program = (kit.renderer.properties.get(material) as { currentProgram: { program: WebGLProgram } }).currentProgram.program;
  const gl = kit.renderer.getContext();
  const vertex = gl.getAttachedShaders(program)!.find((s) => gl.getShaderParameter(s, gl.SHADER_TYPE) === gl.VERTEX_SHADER)!;
  const code = preprocessGLSL(gl.getShaderSource(vertex)!);
  return code.slice(code.lastIndexOf('void main'));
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
    expect(vertexMain(baked.lake.terrain.material)).not.toMatch(/shoal_terrainHeight/);
    expect(vertexMain(baked.lake.terrain.material)).toMatch(/texelFetch\(\s*shoalHeights/);
    expect(vertexMain(perVertex.lake.terrain.material)).toMatch(/shoal_terrainHeight/);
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
