// @shoal/three/webgpu's objects in node, without a GPU: the same option errors as the WebGL
// classes (terrain, sky, lake), the same ripple clock, and the terrain's height and ray queries,
// which are the WebGL terrain's own (terrainQueries.ts) on uniforms of the same names.
import * as THREE from 'three';
import * as webgl from '@shoal/three';
import * as webgpu from '@shoal/three/webgpu';
import { SceneSignature } from '../../packages/three/src/passes/SceneSignature';

const errorOf = (make: () => unknown): string => {
  try {
    make();
    return 'no error';
  } catch (error) {
    return `${(error as Error).name}: ${(error as Error).message}`;
  }
};

it.each([
  ['createTerrain', { seed: 5000 }], ['createTerrain', { segments: 0.5 }], ['createTerrain', { sigma: [0, 1] }], ['createTerrain', { grassColor: 'green-ish' }],
  ['createTerrain', { octaves: 9 }], ['createTerrain', { reflectionSegments: 4096 }], ['createTerrain', { environment: new webgl.WaterEnvironment(), sunColor: 0xffffff }], ['createTerrain', { colour: 1 }],
  ['Sky', { horizon: 'nope' }], ['Sky', { sunDirection: [0, 0, 0] }], ['Sky', { zenith: 1, extra: true }],
  ['createLakeScene', { preset: 'stormy' }], ['createLakeScene', { view: 'sideways' }], ['createLakeScene', { aspect: 0 }], ['createLakeScene', { water: { ior: 9 } }], ['createLakeScene', { terrain: { size: -1 } }],
] as const)('%s(%j) throws what the WebGL path throws', (name, options) => {
  const make = (api: Record<string, unknown>) => () => {
    const f = api[name] as (o: unknown) => unknown;
    return name === 'Sky' ? new (f as unknown as new (o: unknown) => unknown)(options) : f(options);
  };
  const expected = errorOf(make(webgl as unknown as Record<string, unknown>));
  expect(expected).not.toBe('no error');
  expect(errorOf(make(webgpu as unknown as Record<string, unknown>))).toBe(expected);
});

it('the terrain\'s heights and raycasts are the WebGL terrain\'s, following live shape changes', () => {
  const gpu = webgpu.createTerrain({ seed: 3, noiseStrength: 0.8 });
  const gl = webgl.createTerrain({ seed: 3, noiseStrength: 0.8, bakeHeights: false });
  for (const [x, z] of [[0, 0], [3.3, -7.1], [-40, 22.5], [79, -79]] as const) expect(gpu.heightAt(x, z)).toBe(gl.heightAt(x, z));
  expect(gpu.heightAt(0, 81)).toBeNaN();
  gpu.material.uniforms.seed.value = 9;
  gl.material.uniforms.seed.value = 9;
  expect(gpu.heightAt(3.3, -7.1)).toBe(gl.heightAt(3.3, -7.1));
  expect(gpu.heightAt(3.3, -7.1)).not.toBe(webgl.createTerrain({ seed: 3, noiseStrength: 0.8, bakeHeights: false }).heightAt(3.3, -7.1));
  const ray = new THREE.Raycaster(new THREE.Vector3(0, 30, 0), new THREE.Vector3(0.2, -1, 0.1).normalize());
  const [a, b] = [ray.intersectObject(gpu)[0]!, ray.intersectObject(gl)[0]!];
  expect(a.distance).toBeCloseTo(b.distance, 9);
  expect(a.point.y).toBeCloseTo(gpu.heightAt(a.point.x, a.point.z), 4);
  expect(() => gpu.heightAt(Number.NaN, 0)).toThrow(/heightAt: x and z must be finite numbers/);
});

it('the water keeps the WebGL water\'s ripple clock, and checks update()', () => {
  const [gpu, gl] = [new webgpu.WaterSystem({ ripplePeriod: 10 }), new webgl.WaterSystem({ ripplePeriod: 10 })];
  for (const dt of [3, 4.5, 6]) {
    gpu.update(dt);
    gl.update(dt);
  }
  expect(gpu.material.uniforms.time.value).toBeCloseTo(gl.material.uniforms.time.value, 12);
  expect(gpu.material.uniforms.time.value).toBeCloseTo(3.5, 12);
  expect(errorOf(() => gpu.update(-1))).toBe(errorOf(() => gl.update(-1)));
  gpu.dispose();
  gl.dispose();
});

it('the lake is the WebGL lake: the same views, terrain and water placement', () => {
  const [gpu, gl] = [webgpu.createLakeScene({ view: 'grazing', time: 2 }), webgl.createLakeScene({ view: 'grazing', time: 2 })];
  expect(gpu.camera.position.toArray()).toEqual(gl.camera.position.toArray());
  expect(gpu.terrain.size).toBe(gl.terrain.size);
  expect(gpu.water.size).toBe(gl.water.size);
  expect(gpu.water.material.uniforms.time.value).toBe(gl.water.material.uniforms.time.value);
  // one sun for the three, as in the WebGL lake
  expect(gpu.water.environment).toBe(gpu.sky.environment);
  expect(gpu.terrain.environment).toBe(gpu.sky.environment);
  gpu.dispose();
  gl.dispose();
});

it.each([['WebGL', webgl.createTerrain], ['WebGPU', webgpu.createTerrain]] as const)('a %s terrain\'s clone is its source: shape, size, sun and reflection stand-in', (_path, create) => {
  const environment = new webgl.WaterEnvironment();
  const source = create({ size: 50, segments: 8, reflectionSegments: 4, seed: 7, environment, bakeHeights: false });
  const clone = source.clone();
  expect([clone.size, clone.segments, clone.environment]).toEqual([50, 8, environment]);
  expect(clone.geometry).toBe(source.geometry);
  expect(clone.material).toBe(source.material);
  // outside its 50-unit square there is no surface (the default terrain is 160 across)
  expect(clone.heightAt(60, 0)).toBeNaN();
  expect(clone.heightAt(3, -4)).toBe(source.heightAt(3, -4));
  // the stand-in is the clone's own child, and is what the mirror swaps in (not its JSON)
  expect(clone.reflectionProxy).not.toBeNull();
  expect(clone.reflectionProxy).not.toBe(source.reflectionProxy);
  expect(clone.reflectionProxy!.parent).toBe(clone);
  expect(clone.userData.shoalReflectionProxy).toBe(clone.reflectionProxy);
  expect(source.userData.shoalReflectionProxy).toBe(source.reflectionProxy);
  expect(clone.children.filter((c) => c.name === 'ShoalTerrain.reflection')).toHaveLength(1);
  // a shallow copy has no stand-in: marked to be drawn whole (null), not thinned as a user's grid (its heights are read per vertex)
  const shallow = (create() as typeof source).copy(source as never, false);
  expect([shallow.reflectionProxy, shallow.userData.shoalReflectionProxy]).toEqual([null, null]);
  // the stand-in's material (its own, for baked heights) shares the terrain's uniforms: a live
  // change reaches the reflection too
  const baked = create({ segments: 96 }) as typeof source;
  const proxyUniforms = (baked.reflectionProxy!.material as { uniforms: Record<string, unknown> }).uniforms;
  expect(baked.reflectionProxy!.material).not.toBe(baked.material);
  for (const name of ['amplitude', 'seed', 'noiseScale', 'grassColor']) expect(proxyUniforms[name]).toBe((baked.material.uniforms as Record<string, unknown>)[name]);
  // a clone begins as a default terrain, which has a stand-in of its own ('auto'): the source's
  // replaces it, and a source without one leaves the clone without one, still marked to be drawn
  // whole (null: no mirror thins it as a user's grid, reflectionGrids)
  expect(create().reflectionProxy).not.toBeNull();
  const whole = create({ size: 50, segments: 96, reflectionSegments: null, bakeHeights: false });
  const wholeClone = whole.clone();
  expect([wholeClone.reflectionProxy, wholeClone.userData.shoalReflectionProxy, wholeClone.children.length]).toEqual([null, null, 0]);
});

it('an older three, or the other kind of renderer, gets an error naming what to use', async () => {
  const { checkWebGPURevision } = await import('../../packages/three/src/rendererCheck');
  expect(errorOf(() => checkWebGPURevision('186'))).toBe('Error: @shoal/three/webgpu needs three r187 or later (its WebGPURenderer and TSL), found r186: upgrade three, or draw with WebGLRenderer and @shoal/three');
  expect(errorOf(() => checkWebGPURevision('dev'))).toMatch(/found rdev/);
  expect(errorOf(() => checkWebGPURevision(THREE.REVISION))).toBe('no error');
  // each water's first step of a draw: the other renderer is named before three fails in its own terms
  const scene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera();
  const draw = (water: THREE.Object3D, renderer: object) => () => {
    const surface = water.children.find((c) => c.name === 'ShoalWater.surface')!;
    surface.onBeforeRender(renderer as never, scene, camera, (surface as THREE.Mesh).geometry, (surface as THREE.Mesh).material as THREE.Material, null as never);
  };
  const [gl, gpu] = [new webgl.WaterSystem(), new webgpu.WaterSystem()];
  expect(errorOf(draw(gl, { isWebGPURenderer: true }))).toBe('TypeError: WaterSystem from @shoal/three is drawn by WebGLRenderer: for WebGPURenderer, import WaterSystem from @shoal/three/webgpu');
  expect(errorOf(draw(gpu, { isWebGLRenderer: true }))).toBe('TypeError: WaterSystem from @shoal/three/webgpu is drawn by WebGPURenderer: for WebGLRenderer, import WaterSystem from @shoal/three');
  gl.dispose();
  gpu.dispose();
});

it("with three's reflector() the WebGPU water refuses reflectionLayers, as an option and as a member", () => {
  const water = new webgpu.WaterSystem({ reflectionPass: 'reflector' });
  const message = "RangeError: WaterSystem: reflectionLayers needs reflectionPass 'mirror' (the default): three's reflector() has no layers of its own";
  expect(errorOf(() => new webgpu.WaterSystem({ reflectionPass: 'reflector', reflectionLayers: new THREE.Layers() }))).toBe(message);
  expect(errorOf(() => water.reflectionLayers.disable(1))).toBe(message);
  // Shoal's own mirror draws them
  const mirrored = new webgpu.WaterSystem();
  mirrored.reflectionLayers.disable(1);
  expect(mirrored.reflectionLayers.isEnabled(1)).toBe(false);
  water.dispose();
  mirrored.dispose();
});

it("the WebGPU water thins users' plane grids as the WebGL one does (reflectionGrids), and with three's reflector() refuses the option", () => {
  const water = new webgpu.WaterSystem();
  expect(water.reflectionGrids).toBe('auto');
  water.reflectionGrids = null;
  expect(water.reflectionGrids).toBeNull();
  expect(errorOf(() => (water.reflectionGrids = 'on' as never))).toBe(errorOf(() => new webgl.WaterSystem({ reflectionGrids: 'on' as never })));
  const message = "RangeError: WaterSystem: reflectionGrids needs reflectionPass 'mirror' (the default): three's reflector() has no stand-ins of its own";
  expect(errorOf(() => new webgpu.WaterSystem({ reflectionPass: 'reflector', reflectionGrids: null }))).toBe(message);
  const reflector = new webgpu.WaterSystem({ reflectionPass: 'reflector' });
  expect(errorOf(() => reflector.reflectionGrids)).toBe(message);
  water.dispose();
  reflector.dispose();
});

it('the WebGPU water takes absorption, turned on and off through its material, and checks it as the WebGL one does', () => {
  expect(errorOf(() => new webgpu.WaterSystem({ absorption: -1 }))).toBe(errorOf(() => new webgl.WaterSystem({ absorption: -1 })));
  expect(errorOf(() => new webgpu.WaterSystem({ absorption: [0.1, 'x', 0] as never }))).toBe(errorOf(() => new webgl.WaterSystem({ absorption: [0.1, 'x', 0] as never })));
  const water = new webgpu.WaterSystem({ absorption: 0.3 });
  expect([water.material.absorbs, water.material.absorption.toArray()]).toEqual([true, [0.3, 0.3, 0.3]]);
  water.material.absorption.set(1, 1, 1); // a copy: changes nothing
  expect(water.material.absorption.toArray()).toEqual([0.3, 0.3, 0.3]);
  const shading = water.material.colorNode;
  water.material.absorption = [0.2, 0.4, 0.8]; // on already: the same shading, a new value
  expect(water.material.colorNode).toBe(shading);
  expect(water.material.uniforms.absorption.value.toArray()).toEqual([0.2, 0.4, 0.8]);
  water.material.absorption = 0; // off: the shading is built again, without the path
  expect([water.material.absorbs, water.material.colorNode === shading]).toEqual([false, false]);
  expect(errorOf(() => { water.material.absorption = [0.2, -1, 0]; })).toBe(errorOf(() => { new webgl.WaterSystem().material.absorption = [0.2, -1, 0]; }));
  water.dispose();
});

it('the WebGPU water takes the soft shoreline and its foam, through its material too, and checks them as the WebGL one does', () => {
  expect(errorOf(() => new webgpu.WaterSystem({ shorelineWidth: -1 }))).toBe(errorOf(() => new webgl.WaterSystem({ shorelineWidth: -1 })));
  expect(errorOf(() => new webgpu.WaterSystem({ shoreFoam: 2 }))).toBe(errorOf(() => new webgl.WaterSystem({ shoreFoam: 2 })));
  // with either refraction: 'reuse' (the default, from the copy of the opaque pass's depth), the
  // material alone, and a switch between them keeps it
  const reusing = new webgpu.WaterSystem({ shorelineWidth: 0.5 });
  expect([reusing.refraction, reusing.material.softensShore, reusing.material.shorelineWidth]).toEqual(['reuse', true, 0.5]);
  reusing.dispose();
  const alone = new webgpu.WaterNodeMaterial({ shorelineWidth: 0.3 });
  expect([alone.softensShore, alone.shorelineWidth]).toEqual([true, 0.3]);
  alone.dispose();
  const water = new webgpu.WaterSystem({ refraction: 'separate', shorelineWidth: 0.5, shoreFoam: 0.4 });
  water.refraction = 'reuse';
  expect([water.refraction, water.material.softensShore]).toEqual(['reuse', true]);
  water.refraction = 'separate';
  // foam alone (no width) is taken and does nothing, as on WebGL
  const foamOnly = new webgpu.WaterSystem({ shoreFoam: 0.5 });
  expect([foamOnly.material.softensShore, foamOnly.material.shoreFoam]).toEqual([false, 0.5]);
  foamOnly.dispose();
  expect([water.material.softensShore, water.material.shorelineWidth, water.material.shoreFoam]).toEqual([true, 0.5, 0.4]);
  const shading = water.material.colorNode;
  water.material.shorelineWidth = 0.8; // on already: the same shading, a new value
  water.material.shoreFoam = 0.1;
  expect([water.material.colorNode === shading, water.material.uniforms.shorelineWidth.value, water.material.uniforms.shoreFoam.value]).toEqual([true, 0.8, 0.1]);
  water.material.shorelineWidth = 0; // off: the shading is built again, without the fade
  expect([water.material.softensShore, water.material.colorNode === shading]).toEqual([false, false]);
  expect(errorOf(() => { water.material.shorelineWidth = Number.NaN; })).toBe(errorOf(() => { new webgl.WaterSystem().material.shorelineWidth = Number.NaN; }));
  expect(errorOf(() => { water.material.shoreFoam = -0.5; })).toBe(errorOf(() => { new webgl.WaterSystem().material.shoreFoam = -0.5; }));
  water.dispose();
});

it('the WebGPU water switched between refractions hands its shading the straight lookup of the separate pass, not the rippled one', () => {
  // (the pass's node takes the rippled lookup when the shading samples it; the shoreline's depth, the absorption's point and the refraction start from the straight one)
  const water = new webgpu.WaterSystem({ refraction: 'separate' });
  const straight = (water.material as unknown as { refractionSampler: { uvNode: unknown } }).refractionSampler.uvNode;
  water.refraction = 'reuse';
  water.refraction = 'separate';
  expect((water.material as unknown as { refractionSampler: { uvNode: unknown } }).refractionSampler.uvNode).toBe(straight);
  water.dispose();
});

it('the WebGPU terrain takes a WebGPU water for caustics, composes them with its octaves, and checks as the WebGL one does', () => {
  const terrain = new webgpu.Terrain({ segments: 4 });
  const lit = new webgl.Terrain({ segments: 4 });
  const water = new webgpu.WaterSystem({ size: 10, octaves: 2 });
  const webglWater = new webgl.WaterSystem({ size: 10 });
  const plain = terrain.material.colorNode;
  expect(errorOf(() => terrain.setCaustics(water, 0.5))).toBe('no error');
  expect(terrain.material.caustics.strength.value).toBe(0.5);
  const withCaustics = terrain.material.colorNode;
  expect(withCaustics).not.toBe(plain);
  // the water's octaves, followed at the draw: a change composes the shading again
  water.material.octaves = 4;
  (terrain as unknown as { followCaustics(camera: object): void }).followCaustics(new THREE.PerspectiveCamera());
  expect(terrain.material.colorNode).not.toBe(withCaustics);
  expect(terrain.material.caustics.halfSize.value).toBe(5);
  // the WebGL water, and anything else, are refused by name; a bad strength as on WebGL
  expect(errorOf(() => terrain.setCaustics(webglWater as never))).toBe("TypeError: Terrain.setCaustics: water must be a WaterSystem of '@shoal/three/webgpu' (WebGPURenderer's) or null, got WebGLRenderer's WaterSystem (import it from '@shoal/three/webgpu')");
  expect(errorOf(() => lit.setCaustics(water as never))).toBe("TypeError: Terrain.setCaustics: water must be a WaterSystem of '@shoal/three' (WebGLRenderer's) or null, got WebGPURenderer's WaterSystem (its terrain is @shoal/three/webgpu's)");
  expect(errorOf(() => terrain.setCaustics({} as never))).toBe("TypeError: Terrain.setCaustics: water must be a WaterSystem of '@shoal/three/webgpu' (WebGPURenderer's) or null, got object");
  expect(errorOf(() => terrain.setCaustics(null, 2))).toBe(errorOf(() => lit.setCaustics(null, 2)));
  expect(errorOf(() => terrain.setCaustics(water, Number.NaN))).toBe(errorOf(() => lit.setCaustics(null, Number.NaN)));
  expect((terrain.material as unknown as { causticsOctaves: number }).causticsOctaves).toBe(4);
  expect(errorOf(() => terrain.material.useCaustics(7))).toBe('RangeError: TerrainNodeMaterial.useCaustics: octaves must be an integer in [1, 6], got 7');
  // a clone shares the material, and with it the caustics and their water: turned off through
  // either, they stay off for both at the source's next draw
  const clone = terrain.clone();
  expect(clone.material.causticsWater).toBe(water);
  clone.setCaustics(null);
  (terrain as unknown as { followCaustics(camera: object): void }).followCaustics(new THREE.PerspectiveCamera());
  expect((terrain.material as unknown as { causticsLight: unknown }).causticsLight).toBeNull();
  // null turns them off: the shading without caustics again, the one it began with
  terrain.setCaustics(water);
  terrain.setCaustics(null);
  expect(terrain.material.colorNode).toBe(plain);
  expect((terrain.material as unknown as { causticsLight: unknown }).causticsLight).toBeNull();
  for (const t of [terrain, lit]) {
    t.geometry.dispose();
    t.material.dispose();
  }
  water.dispose();
  webglWater.dispose();
});

it("the WebGPU water refuses 'traced' lookups and samples above 1 (WebGL's so far), and checks them as the WebGL one does", () => {
  expect(errorOf(() => new webgpu.WaterSystem({ lookups: 'traced' }))).toBe("RangeError: WaterMaterial: lookups 'traced' is not on WebGPURenderer yet (WebGLRenderer's WaterSystem has it): leave it 'offset' here");
  expect(errorOf(() => new webgpu.WaterSystem({ samples: 2 }))).toBe("RangeError: WaterMaterial: samples 2 is not on WebGPURenderer yet (WebGLRenderer's WaterSystem has it): leave it 1 here");
  expect(errorOf(() => new webgpu.WaterSystem({ samples: 9 }))).toBe(errorOf(() => new webgl.WaterSystem({ samples: 9 })));
  expect(errorOf(() => new webgpu.WaterSystem({ lookups: 'offset', samples: 1 }))).toBe('no error');
});

// The underwater view's holder is an LOD (three calls its update with each render's camera): a
// clone of the water clones it without its triangle (LOD.copy copies no children), and rendering
// the clone asks it to update; it must not throw there, and it decides per camera in the original
it('the WebGPU water clones with its underwater view\'s holder, which shows the view only to an eye in the water', () => {
  const water = new webgpu.WaterSystem({ size: 10, absorption: 0.2 });
  water.updateMatrixWorld(true);
  const holder = water.getObjectByName('ShoalWater.underwaterHolder') as THREE.LOD;
  const triangle = water.getObjectByName('ShoalWater.underwater')!;
  const camera = new THREE.PerspectiveCamera();
  const at = (x: number, y: number) => {
    camera.position.set(x, y, 0);
    camera.updateMatrixWorld();
    holder.update(camera);
    return triangle.visible;
  };
  expect([at(0, -1), at(0, 1), at(8, -1), at(4.9, -0.01)]).toEqual([true, false, false, true]);
  const copy = water.clone();
  const holders: THREE.LOD[] = [];
  copy.traverse((object) => {
    if (object.name === 'ShoalWater.underwaterHolder') holders.push(object as THREE.LOD);
  });
  // whatever clone() carries over (today the clone's own holder and an empty copy of the
  // original's), updating each with a camera in the water does not throw
  expect(holders.length).toBeGreaterThan(0);
  camera.position.set(0, -1, 0);
  camera.updateMatrixWorld();
  copy.updateMatrixWorld(true);
  for (const h of holders) expect(() => h.update(camera)).not.toThrow();
  copy.dispose();
  water.dispose();
});

it("a scene's signature sees the WebGPU sky's environment ('onChange' keeps the opaque pass's copy only while nothing it shows changed)", () => {
  const sky = new webgpu.Sky();
  const scene = new THREE.Scene().add(sky);
  const camera = new THREE.PerspectiveCamera(50, 1, 0.1, 100);
  camera.updateMatrixWorld();
  const plane = new THREE.Plane(new THREE.Vector3(0, 1, 0), 0);
  const signature = new SceneSignature();
  expect(signature.changed(scene, camera, plane)).toBe(true);
  expect(signature.changed(scene, camera, plane)).toBe(false);
  // the sky draws with the environment's values (TSL uniforms, outside any ShaderMaterial's uniforms)
  sky.environment.sunDirection.set(0.3, 0.5, -0.8).normalize();
  expect(signature.changed(scene, camera, plane)).toBe(true);
  sky.environment.skyZenith.set(0x102040);
  expect(signature.changed(scene, camera, plane)).toBe(true);
  expect(signature.changed(scene, camera, plane)).toBe(false);
  sky.dispose();
});
