// The reflection draws no more than it shows (Novén 2017: render only what the texture samples):
// objects wholly below the plane are left out of the reflection and objects wholly above out of a
// separate refraction, reflectionLayers leaves out what a user names, and reflectionUpdate
// 'onChange' renders the reflection again only when what it shows changed.
import * as THREE from 'three';
import { compareImages, createHeadlessRenderer, type HeadlessRenderer, type RGBA8Image } from '@shoal/testkit';
import { createTerrain, WaterSystem } from '@shoal/three';
import { maxDiff } from '../helpers/images';

const SIZE = 96;
let kit: HeadlessRenderer;
beforeAll(() => {
  kit = createHeadlessRenderer({ width: SIZE, height: SIZE });
});
afterAll(() => kit.dispose());

const camera = new THREE.PerspectiveCamera(50, 1, 0.1, 200);
camera.position.set(0, 6, 18);
camera.lookAt(0, 0, 0);
camera.updateMatrixWorld();

/** A lit box of three's standard material, centred at (x, y, 0). */
function box(x: number, y: number, size = 2, color = 0xcc3322): THREE.Mesh<THREE.BoxGeometry, THREE.MeshStandardMaterial> {
  const mesh = new THREE.Mesh(new THREE.BoxGeometry(size, size, size), new THREE.MeshStandardMaterial({ color }));
  mesh.position.set(x, y, 0);
  return mesh;
}

/** Which cameras each mesh was drawn for, in the order of its draws. */
function watchDraws(meshes: THREE.Mesh[]): Map<THREE.Mesh, THREE.Camera[]> {
  const seen = new Map<THREE.Mesh, THREE.Camera[]>();
  for (const mesh of meshes) {
    seen.set(mesh, []);
    mesh.onBeforeRender = (_renderer, _scene, drawnFor) => seen.get(mesh)!.push(drawnFor);
  }
  return seen;
}

function sceneWith(water: WaterSystem, ...objects: THREE.Object3D[]): THREE.Scene {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0.5, 0.6, 0.8);
  const sun = new THREE.DirectionalLight(0xffffff, 2);
  sun.position.set(3, 10, 4);
  scene.add(new THREE.AmbientLight(0xffffff, 0.4), sun, water, ...objects);
  return scene;
}

function dispose(...objects: THREE.Object3D[]): void {
  for (const object of objects) {
    object.traverse((o) => {
      const mesh = o as THREE.Mesh;
      if (mesh.isMesh && !(o.parent instanceof WaterSystem)) {
        mesh.geometry.dispose();
        (mesh.material as THREE.Material).dispose();
      }
    });
    if (object instanceof WaterSystem) object.dispose();
  }
}

// With the oblique near plane on the water, three's own frustum test leaves out what lies wholly
// beyond it; clipping with a plane (clipMode 'clipPlane', or an eye nearer the water than its
// near plane) does not cull, so the passes hide those objects themselves (SideCull). Both ways.
describe.each(['oblique', 'clipPlane'] as const)('what lies wholly beyond the plane is not drawn into the pass (clipMode %s)', (clipMode) => {
  it('a box wholly below the water is left out of the reflection (no draw for the mirror), one above or across it is drawn', () => {
    const water = new WaterSystem({ size: 40, refraction: 'separate', clipMode });
    const below = box(-4, -3);
    const above = box(0, 3);
    const across = box(4, 0);
    const scene = sceneWith(water, below, above, across);
    const draws = watchDraws([below, above, across]);
    kit.renderer.render(scene, camera);
    expect(water.lastFrame).toMatchObject({ reflection: true, refraction: true, reflectionDrawn: true, reflectionCulled: clipMode === 'oblique' ? 0 : 1 });
    // main view + reflection for the box above, main view + refraction for the one below, all three for the one across
    expect(draws.get(above)).toHaveLength(2);
    expect(draws.get(below)).toHaveLength(2);
    expect(draws.get(across)).toHaveLength(3);
    // the mirror is the camera that drew the box above but not the box below
    const mirror = draws.get(above)!.find((c) => c !== camera)!;
    const refractionView = draws.get(below)!.find((c) => c !== camera)!;
    expect(draws.get(below)).not.toContain(mirror);
    expect(draws.get(above)).not.toContain(refractionView);
    expect(draws.get(across)).toEqual(expect.arrayContaining([camera, mirror, refractionView]));
    // and their layers are as they were
    for (const mesh of [below, above, across]) expect(mesh.layers.mask).toBe(1);
    dispose(water, below, above, across);
  });

  it('the reflection draws as many calls with boxes below the water as without, and the same image', () => {
    const render = (withBelow: boolean) => {
      const water = new WaterSystem({ size: 40, clipMode });
      const objects = [box(0, 3), ...(withBelow ? [box(-4, -3), box(4, -2.5, 1)] : [])];
      const scene = sceneWith(water, ...objects);
      kit.renderer.render(scene, camera);
      const frame = { ...water.lastFrame };
      const image = kit.readPixels(water.reflectionTarget as THREE.WebGLRenderTarget);
      dispose(water, ...objects);
      return { frame, image };
    };
    const without = render(false);
    const withBelow = render(true);
    expect(withBelow.frame.reflectionCulled).toBe(clipMode === 'oblique' ? 0 : 2);
    expect(withBelow.frame.reflectionDrawCalls).toBe(without.frame.reflectionDrawCalls);
    expect(maxDiff(withBelow.image, without.image)).toBeLessThanOrEqual(1);
  });

  it("a parent below the water is left out, its child above is still drawn; frustumCulled = false is always drawn", () => {
    const water = new WaterSystem({ size: 40, clipMode });
    const parent = box(-4, -3);
    const child = box(0, 7); // at (−4, 4, 0)
    parent.add(child);
    const unculled = box(4, -3);
    unculled.frustumCulled = false; // may draw outside its bounds (a displacing shader): never left out
    const scene = sceneWith(water, parent, unculled);
    const draws = watchDraws([parent, child, unculled]);
    kit.renderer.render(scene, camera);
    expect(draws.get(parent)).toHaveLength(1);
    expect(draws.get(child)).toHaveLength(2);
    expect(draws.get(unculled)).toHaveLength(2);
    dispose(water, parent, unculled);
  });

  it('an InstancedMesh is judged by its instances: one above the water is reflected though the mesh sits below', () => {
    const water = new WaterSystem({ size: 40, clipMode });
    const instances = new THREE.InstancedMesh(new THREE.BoxGeometry(1, 1, 1), new THREE.MeshStandardMaterial({ color: 0x33aa55 }), 2);
    instances.position.y = -6;
    instances.setMatrixAt(0, new THREE.Matrix4().makeTranslation(-2, 0, 0)); // below
    instances.setMatrixAt(1, new THREE.Matrix4().makeTranslation(2, 9, 0)); // above
    instances.computeBoundingBox();
    instances.computeBoundingSphere();
    const allBelow = new THREE.InstancedMesh(new THREE.BoxGeometry(1, 1, 1), new THREE.MeshStandardMaterial({ color: 0x3355aa }), 2);
    allBelow.setMatrixAt(0, new THREE.Matrix4().makeTranslation(-2, -4, 2));
    allBelow.setMatrixAt(1, new THREE.Matrix4().makeTranslation(2, -5, 2));
    allBelow.computeBoundingBox();
    allBelow.computeBoundingSphere();
    const scene = sceneWith(water, instances, allBelow);
    const draws = watchDraws([instances, allBelow]);
    kit.renderer.render(scene, camera);
    expect(draws.get(instances)).toHaveLength(2);
    expect(draws.get(allBelow)).toHaveLength(1);
    dispose(water, instances, allBelow);
  });
});

it('an eye nearer the water than its near plane (no oblique fit): the separate refraction leaves out a box wholly above', () => {
  const low = new THREE.PerspectiveCamera(50, 1, 0.1, 200);
  low.position.set(0, 0.05, 18);
  low.lookAt(0, 0.05, 0);
  low.updateMatrixWorld();
  const water = new WaterSystem({ size: 40, refraction: 'separate' });
  const above = box(0, 3);
  const below = box(3, -3);
  const scene = sceneWith(water, above, below);
  const draws = watchDraws([above, below]);
  kit.renderer.render(scene, low);
  expect(water.lastFrame).toMatchObject({ refraction: true, refractionCulled: 1, reflectionCulled: 1 });
  expect(draws.get(above)).toHaveLength(2); // the view and the reflection
  expect(draws.get(below)).toHaveLength(2); // the view and the refraction
  dispose(water, above, below);
});

describe('reflectionLayers', () => {
  it('leaves out of the reflection the layers it disables, and nothing else', () => {
    const layers = new THREE.Layers();
    layers.enableAll();
    layers.disable(3);
    const water = new WaterSystem({ size: 40, reflectionLayers: layers });
    const prop = box(-3, 2);
    prop.layers.set(3); // on layer 3 alone: the camera (0 and 3) sees it, the reflection (all but 3) does not
    camera.layers.enable(3);
    const kept = box(3, 2);
    const scene = sceneWith(water, prop, kept);
    const draws = watchDraws([prop, kept]);
    try {
      kit.renderer.render(scene, camera);
    } finally {
      camera.layers.disable(3);
    }
    expect(draws.get(prop)).toEqual([camera]);
    expect(draws.get(kept)).toHaveLength(2);
    // and as a property
    water.reflectionLayers.enable(3);
    camera.layers.enable(3);
    for (const list of draws.values()) list.length = 0;
    try {
      kit.renderer.render(scene, camera);
    } finally {
      camera.layers.disable(3);
    }
    expect(draws.get(prop)).toHaveLength(2);
    dispose(water, prop, kept);
  });

  it('refuses what is not a THREE.Layers, naming the option', () => {
    expect(() => new WaterSystem({ reflectionLayers: 5 as never })).toThrow(/reflectionLayers must be a THREE\.Layers/);
    expect(() => new WaterSystem({ reflectionUpdate: 'sometimes' as never })).toThrow(/reflectionUpdate/);
  });
});

describe("reflectionUpdate 'onChange'", () => {
  function setup() {
    const water = new WaterSystem({ size: 40, reflectionUpdate: 'onChange' });
    const mover = box(0, 3);
    const scene = sceneWith(water, mover);
    const frame = () => {
      kit.renderer.render(scene, camera);
      return water.lastFrame.reflectionDrawn;
    };
    return { water, mover, scene, frame };
  }

  it('renders the first frame, then not again while nothing changes — the ripples\' clock included', () => {
    const { water, mover, frame } = setup();
    expect(frame()).toBe(true);
    expect(frame()).toBe(false);
    water.update(0.5);
    expect(frame()).toBe(false);
    expect(water.lastFrame.reflection).toBe(true); // the reflection is still used, from the image it has
    dispose(water, mover);
  });

  it('renders again after a moved object, a material or uniform change, a moved camera, and after invalidate()', () => {
    const { water, mover, frame } = setup();
    frame();
    mover.position.x += 0.5;
    expect(frame()).toBe(true);
    expect(frame()).toBe(false);
    mover.material.color.set(0x2244ff); // a uniform value, no version bump
    expect(frame()).toBe(true);
    mover.material.needsUpdate = true;
    expect(frame()).toBe(true);
    camera.position.x += 0.1;
    camera.updateMatrixWorld();
    try {
      expect(frame()).toBe(true);
      expect(frame()).toBe(false);
    } finally {
      camera.position.x -= 0.1;
      camera.updateMatrixWorld();
    }
    expect(frame()).toBe(true);
    water.invalidate();
    expect(frame()).toBe(true);
    expect(frame()).toBe(false);
    dispose(water, mover);
  });

  it("keeps the same image as 'always' would draw (the kept image is the current one)", () => {
    const { water, mover, frame } = setup();
    frame();
    mover.position.y += 1;
    frame();
    water.update(1);
    frame();
    const kept = kit.readPixels(water.reflectionTarget as THREE.WebGLRenderTarget);
    water.reflectionUpdate = 'always';
    frame();
    expect(water.lastFrame.reflectionDrawn).toBe(true);
    const fresh = kit.readPixels(water.reflectionTarget as THREE.WebGLRenderTarget);
    expect(maxDiff(kept, fresh)).toBeLessThanOrEqual(1);
    dispose(water, mover);
  });
});

describe('the tightened reflection frustum', () => {
  /** A small pond right of centre, red and green markers above it, a blue one far to its left (outside what the pond can reflect). */
  function pondFrame(tightFrustum: boolean) {
    const water = new WaterSystem({ size: 6, resolutionScale: 1 });
    water.position.set(5, 0, 2);
    water.reflection.tightFrustum = tightFrustum;
    const markers = [box(4, 1.5, 1, 0xff2020), box(6.5, 2.5, 1.2, 0x20ff20), box(-8, 2, 1.5, 0x2020ff)];
    markers[1]!.position.z = 0;
    const scene = sceneWith(water, ...markers);
    const draws = watchDraws(markers);
    kit.renderer.render(scene, camera);
    const image = kit.readPixels();
    const frame = { ...water.lastFrame };
    const far = draws.get(markers[2]!)!.length;
    dispose(water, ...markers);
    return { image, frame, far };
  }

  it('leaves the frame within 1/255 of the whole-target reflection, drawing a fraction of its texels and not what lies outside', () => {
    const whole = pondFrame(false);
    const tight = pondFrame(true);
    expect(whole.frame.reflectionTexels).toBe(SIZE * SIZE);
    expect(tight.frame.reflectionTexels).toBeLessThan(0.5 * SIZE * SIZE);
    expect(whole.far).toBe(2); // the view and the whole reflection
    expect(tight.far).toBe(1); // the view only: outside the tightened frustum
    expect(maxDiff(tight.image, whole.image)).toBeLessThanOrEqual(1);
  });
});

describe("a reflection proxy (Terrain's reflectionSegments)", () => {
  function terrainFrame(reflectionSegments: number | null, eye: THREE.Camera = camera) {
    const water = new WaterSystem({ size: 60, resolutionScale: 1 });
    const terrain = createTerrain({ size: 60, segments: 96, reflectionSegments, amplitude: -4, sigma: [14, 12], base: 2 });
    const scene = sceneWith(water, terrain);
    const draws = watchDraws([terrain, ...(terrain.reflectionProxy ? [terrain.reflectionProxy] : [])]);
    kit.renderer.render(scene, eye);
    const reflection = kit.readPixels(water.reflectionTarget as THREE.WebGLRenderTarget);
    const result = { reflection, terrainDraws: [...draws.get(terrain)!], proxyDraws: terrain.reflectionProxy ? [...draws.get(terrain.reflectionProxy)!] : [], masks: [terrain.layers.mask, terrain.reflectionProxy?.layers.mask] };
    water.dispose();
    terrain.dispose();
    return result;
  }

  it('the mirror draws the coarse copy, the view the terrain itself; layers as they were', () => {
    const proxied = terrainFrame(16);
    expect(proxied.terrainDraws).toEqual([camera]);
    expect(proxied.proxyDraws).toHaveLength(1);
    expect(proxied.proxyDraws[0]).not.toBe(camera);
    expect(proxied.masks).toEqual([1, 0]);
    // the reflection is the same terrain, coarser: close to the full-detail one
    const full = terrainFrame(null);
    expect(full.terrainDraws).toHaveLength(2);
    const similarity = compareImages(proxied.reflection, full.reflection, { threshold: 0.1 }).ssim;
    expect(similarity).toBeGreaterThan(0.8);
    expect(similarity).toBeLessThan(1); // and it is a different mesh
  });

  it("the coarse copy is drawn with the terrain's receiveShadow and castShadow, and gives them back", () => {
    const water = new WaterSystem({ size: 60, resolutionScale: 1 });
    const terrain = createTerrain({ size: 60, segments: 96, reflectionSegments: 16, amplitude: -4, sigma: [14, 12], base: 2 });
    terrain.receiveShadow = true;
    terrain.castShadow = true;
    const proxy = terrain.reflectionProxy!;
    const atDraw: boolean[][] = [];
    proxy.onBeforeRender = () => atDraw.push([proxy.receiveShadow, proxy.castShadow]);
    kit.renderer.render(sceneWith(water, terrain), camera);
    expect(atDraw).toEqual([[true, true]]);
    expect([proxy.receiveShadow, proxy.castShadow]).toEqual([false, false]);
    water.dispose();
    terrain.dispose();
  });

  it('the mirror from below (the bed it totally reflects) draws the terrain itself, not the coarse copy', () => {
    const below = new THREE.PerspectiveCamera(50, 1, 0.1, 200);
    below.position.set(0, -1, 12);
    below.lookAt(0, -0.5, 0);
    below.updateMatrixWorld();
    const frame = terrainFrame(16, below);
    expect(frame.terrainDraws).toHaveLength(2);
    expect(frame.terrainDraws[0]).toBe(below); // the view's draw, then the mirror's (the water draws last)
    expect(frame.terrainDraws[1]).not.toBe(below);
    expect(frame.proxyDraws).toEqual([]);
    expect(frame.masks).toEqual([1, 0]);
  });

  it('reflectionSegments is checked against segments', () => {
    expect(() => createTerrain({ segments: 32, reflectionSegments: 64 })).toThrow(/reflectionSegments must be 'auto', null or an integer in \[1, 32\]/);
    expect(() => createTerrain({ segments: 32, reflectionSegments: 2.5 })).toThrow(/reflectionSegments/);
    expect(() => createTerrain({ segments: 32, reflectionSegments: 'half' as never })).toThrow(/reflectionSegments must be 'auto'.*got 'half'/);
    // as every option: named undefined is an error, not a silent choice
    expect(() => createTerrain({ segments: 32, reflectionSegments: undefined })).toThrow(/reflectionSegments must be 'auto'.*got undefined$/);
  });

  it("'auto' (the default) draws a quarter of the grid in the mirror from 64 cells, the grid itself below that", () => {
    const cells = (options: Parameters<typeof createTerrain>[0]) => {
      const terrain = createTerrain(options);
      const proxy = terrain.reflectionProxy?.geometry.parameters.widthSegments ?? null;
      terrain.dispose();
      return proxy;
    };
    expect([cells({}), cells({ segments: 192 }), cells({ segments: 255, reflectionSegments: 'auto' }), cells({ segments: 64 }), cells({ segments: 63 }), cells({ segments: 16 })]).toEqual([48, 48, 64, 16, null, null]);
    expect([cells({ segments: 192, reflectionSegments: null }), cells({ segments: 192, reflectionSegments: 100 })]).toEqual([null, 100]);
  });
});
