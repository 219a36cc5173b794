// reflectionGrids 'auto' (issue 13): a user's heightfield — a three PlaneGeometry of many segments,
// its vertices moved in JavaScript, under three's MeshStandardMaterial — is drawn by the mirror
// from above with every fourth row and column of its own vertices; the view draws it whole, and
// the frame's water barely changes. The stand-in follows the grid's updates and is freed with it.
import * as THREE from 'three';
import { createHeadlessRenderer, type HeadlessRenderer, type RGBA8Image } from '@shoal/testkit';
import { createTerrain, WaterSystem } from '@shoal/three';

const SIZE = 96;
let kit: HeadlessRenderer;
beforeAll(() => {
  kit = createHeadlessRenderer({ width: SIZE, height: SIZE });
});
afterAll(() => kit.dispose());

const camera = new THREE.PerspectiveCamera(50, 1, 0.1, 200);
camera.position.set(0, 6, 22);
camera.lookAt(0, 0, 0);
camera.updateMatrixWorld();

/** A hilly heightfield across the water: a PlaneGeometry of `segments` a side, its heights set here. */
function heightfield(segments: number, lift = 0): THREE.Mesh<THREE.PlaneGeometry, THREE.MeshStandardMaterial> {
  const geometry = new THREE.PlaneGeometry(50, 50, segments, segments).rotateX(-Math.PI / 2);
  raise(geometry, lift);
  return new THREE.Mesh(geometry, new THREE.MeshStandardMaterial({ color: 0x5d8a3a, roughness: 0.9 }));
}

function raise(geometry: THREE.BufferGeometry, lift: number): void {
  const p = geometry.attributes.position!;
  for (let i = 0; i < p.count; i++) {
    const x = p.getX(i);
    const z = p.getZ(i);
    p.setY(i, lift + 2.5 * Math.sin(x * 0.35) * Math.cos(z * 0.3) + 1.5 * Math.sin(x * 1.7 + z * 1.3) - 0.5);
  }
  p.needsUpdate = true;
  geometry.computeVertexNormals();
  geometry.computeBoundingSphere();
  geometry.computeBoundingBox();
}

function sceneWith(...objects: THREE.Object3D[]): THREE.Scene {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0.5, 0.6, 0.8);
  const sun = new THREE.DirectionalLight(0xffffff, 2);
  sun.position.set(3, 10, 4);
  scene.add(new THREE.AmbientLight(0xffffff, 0.4), sun, ...objects);
  return scene;
}

/** One frame: the geometries the mesh was drawn with, per camera (view or mirror), and the triangles of the frame. */
function frame(water: WaterSystem, mesh: THREE.Mesh, eye: THREE.Camera = camera) {
  const drawnWith: Array<{ mirror: boolean; geometry: THREE.BufferGeometry }> = [];
  mesh.onBeforeRender = (_r, _s, drawnFor, geometry) => drawnWith.push({ mirror: drawnFor !== eye, geometry });
  kit.renderer.info.autoReset = false;
  kit.renderer.info.reset();
  kit.renderer.render(sceneWith(water, mesh), eye);
  const triangles = kit.renderer.info.render.triangles;
  kit.renderer.info.autoReset = true;
  mesh.onBeforeRender = () => {};
  return { drawnWith, triangles, image: kit.readPixels() };
}

/** The mean channel difference over all pixels of two images. */
function meanDifference(a: RGBA8Image, b: RGBA8Image): number {
  let sum = 0;
  for (let i = 0; i < a.data.length; i++) if (i % 4 !== 3) sum += Math.abs(a.data[i]! - b.data[i]!);
  return sum / ((a.data.length * 3) / 4);
}

describe("reflectionGrids 'auto': a user's plane grid, thinned in the mirror", () => {
  it('the mirror draws a quarter of its rows and columns, the view the grid itself, and the mesh keeps its geometry', () => {
    const mesh = heightfield(128);
    const source = mesh.geometry;
    const water = new WaterSystem({ size: 60 });
    const thinned = frame(water, mesh);
    const mirrorDraw = thinned.drawnWith.find((d) => d.mirror)!;
    const viewDraw = thinned.drawnWith.find((d) => !d.mirror)!;
    expect(viewDraw.geometry).toBe(source);
    expect(mirrorDraw.geometry).not.toBe(source);
    expect(mirrorDraw.geometry.index!.count / 3).toBe(32 * 32 * 2);
    expect(mesh.geometry).toBe(source);
    // the stand-in's vertices are the grid's own, every fourth row and column
    const p = mirrorDraw.geometry.attributes.position!;
    expect(p.count).toBe(33 * 33);
    for (const [r, c] of [[0, 0], [5, 7], [32, 32], [17, 3]] as const) {
      const i = r * 4 * 129 + c * 4;
      expect([p.getX(r * 33 + c), p.getY(r * 33 + c), p.getZ(r * 33 + c)]).toEqual([source.attributes.position!.getX(i), source.attributes.position!.getY(i), source.attributes.position!.getZ(i)]);
      expect(mirrorDraw.geometry.attributes.normal!.getY(r * 33 + c)).toBe(source.attributes.normal!.getY(i));
      expect(mirrorDraw.geometry.attributes.uv!.getX(r * 33 + c)).toBe(source.attributes.uv!.getX(i));
    }
    // the frame draws fewer triangles by the difference
    water.reflectionGrids = null;
    const whole = frame(water, mesh);
    expect(whole.drawnWith.filter((d) => d.mirror).every((d) => d.geometry === source)).toBe(true);
    expect(whole.triangles - thinned.triangles).toBe(128 * 128 * 2 - 32 * 32 * 2);
    // and the water shows the same hills: within 1.5 levels mean over the frame
    expect(meanDifference(thinned.image, whole.image)).toBeLessThan(1.5);
    expect(meanDifference(thinned.image, whole.image)).toBeGreaterThan(0);
    water.dispose();
    source.dispose();
    mesh.material.dispose();
  });

  it('follows the grid: moved vertices (needsUpdate) are moved in the stand-in before the next mirror', () => {
    const mesh = heightfield(64);
    const water = new WaterSystem({ size: 60 });
    const first = frame(water, mesh).drawnWith.find((d) => d.mirror)!.geometry;
    const before = first.attributes.position!.getY(10);
    raise(mesh.geometry, 0.75);
    const second = frame(water, mesh).drawnWith.find((d) => d.mirror)!.geometry;
    expect(second).toBe(first);
    expect(second.attributes.position!.getY(10)).toBeCloseTo(before + 0.75, 5);
    water.dispose();
    mesh.geometry.dispose();
    mesh.material.dispose();
  });

  it('is freed with the grid (its dispose event) and with the water', () => {
    const mesh = heightfield(64);
    const water = new WaterSystem({ size: 60 });
    const standIn = frame(water, mesh).drawnWith.find((d) => d.mirror)!.geometry;
    let freed = 0;
    standIn.addEventListener('dispose', () => freed++);
    mesh.geometry.dispose();
    expect(freed).toBe(1);
    // a new grid's stand-in goes with the water
    mesh.geometry = heightfield(64).geometry;
    const next = frame(water, mesh).drawnWith.find((d) => d.mirror)!.geometry;
    let freedWithWater = 0;
    next.addEventListener('dispose', () => freedWithWater++);
    water.dispose();
    expect(freedWithWater).toBe(1);
    mesh.geometry.dispose();
    mesh.material.dispose();
  });

  it("leaves whole what it should: a grid under 64 segments, a changed index, one marked null, Shoal's terrain with reflectionSegments null, and from below", () => {
    const water = new WaterSystem({ size: 60 });
    const drawnWhole = (mesh: THREE.Mesh, eye: THREE.Camera = camera): boolean => frame(water, mesh, eye).drawnWith.filter((d) => d.mirror).every((d) => d.geometry === mesh.geometry);
    const small = heightfield(48);
    expect(drawnWhole(small)).toBe(true);
    const edited = heightfield(64);
    edited.geometry.setIndex(Array.from(edited.geometry.index!.array).slice(0, 600));
    expect(drawnWhole(edited)).toBe(true);
    const marked = heightfield(64);
    marked.userData.shoalReflectionProxy = null;
    expect(drawnWhole(marked)).toBe(true);
    const terrain = createTerrain({ size: 50, segments: 96, reflectionSegments: null, amplitude: -4, sigma: [14, 12], base: 2 });
    expect(terrain.userData.shoalReflectionProxy).toBeNull();
    expect(terrain.clone().userData.shoalReflectionProxy).toBeNull();
    // a default terrain (a stand-in of its own) cloned without children has none: drawn whole, not thinned (its heights are read per vertex)
    const standing = createTerrain({ size: 50, segments: 96 });
    expect(standing.clone(false).userData.shoalReflectionProxy).toBeNull();
    standing.dispose();
    expect(drawnWhole(terrain)).toBe(true);
    // the mirror from below shows the bed by total reflection: drawn whole, as Shoal's terrain is
    const below = new THREE.PerspectiveCamera(50, 1, 0.1, 200);
    below.position.set(0, -1.5, 12);
    below.lookAt(0, 0, 0);
    below.updateMatrixWorld();
    const grid = heightfield(64, -3);
    expect(frame(water, grid, below).drawnWith.some((d) => d.mirror)).toBe(true);
    expect(drawnWhole(grid, below)).toBe(true);
    // and the same grid from above is thinned (the checks above can fail)
    expect(drawnWhole(grid)).toBe(false);
    water.dispose();
    for (const m of [small, edited, marked, grid]) {
      m.geometry.dispose();
      m.material.dispose();
    }
    terrain.dispose();
  });

  it('makes the stand-in again when an attribute is replaced or added, and drops it when the index changes', () => {
    const mesh = heightfield(64);
    const water = new WaterSystem({ size: 60 });
    const mirrorGeometry = () => frame(water, mesh).drawnWith.find((d) => d.mirror)!.geometry;
    const first = mirrorGeometry();
    // a colour attribute added after the first frame
    const count = mesh.geometry.attributes.position!.count;
    mesh.geometry.setAttribute('color', new THREE.BufferAttribute(new Float32Array(count * 3).fill(0.5), 3));
    const coloured = mirrorGeometry();
    expect(coloured).not.toBe(first);
    expect(coloured.attributes.color!.getX(7)).toBe(0.5);
    // and taken away again
    mesh.geometry.deleteAttribute('color');
    const plain = mirrorGeometry();
    expect(plain).not.toBe(coloured);
    expect(plain.attributes.color).toBeUndefined();
    // a new position attribute (its version 0 again, as the one it replaces may be)
    const moved = mesh.geometry.attributes.position!.clone();
    for (let i = 0; i < moved.count; i++) moved.setY(i, moved.getY(i) + 2);
    mesh.geometry.setAttribute('position', moved);
    const second = mirrorGeometry();
    expect(second).not.toBe(plain);
    expect(second.attributes.position!.getY(0)).toBe(moved.getY(0));
    // the index rewritten in place (its version moves): no longer the grid its parameters say
    const index = mesh.geometry.index!;
    index.setX(0, 5);
    index.needsUpdate = true;
    const drawn = frame(water, mesh).drawnWith.filter((d) => d.mirror);
    expect(drawn.length).toBeGreaterThan(0);
    expect(drawn.every((d) => d.geometry === mesh.geometry)).toBe(true);
    water.dispose();
    mesh.geometry.dispose();
    mesh.material.dispose();
  });

  it('draws whole what its material may read by vertex or shows as the grid: a ShaderMaterial, onBeforeCompile, wireframe, flat shading', () => {
    const water = new WaterSystem({ size: 60 });
    const grid = heightfield(64);
    const materials: THREE.Material[] = [
      new THREE.ShaderMaterial({ vertexShader: 'void main() { gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0); }', fragmentShader: 'void main() { gl_FragColor = vec4(0.3, 0.5, 0.2, 1.0); }' }),
      Object.assign(new THREE.MeshStandardMaterial(), { onBeforeCompile: () => {} }),
      new THREE.MeshStandardMaterial({ wireframe: true }),
      new THREE.MeshStandardMaterial({ flatShading: true }),
    ];
    for (const material of materials) {
      const mesh = new THREE.Mesh(grid.geometry, material);
      const mirror = frame(water, mesh).drawnWith.filter((d) => d.mirror);
      expect(mirror.length).toBeGreaterThan(0);
      expect(mirror.every((d) => d.geometry === grid.geometry)).toBe(true);
      material.dispose();
    }
    water.dispose();
    grid.geometry.dispose();
    grid.material.dispose();
  });

  it('gives the grid its geometry back when the mirror pass throws part-way, and frees its copies when turned off', () => {
    const mesh = heightfield(64);
    const source = mesh.geometry;
    const water = new WaterSystem({ size: 60 });
    const standIn = frame(water, mesh).drawnWith.find((d) => d.mirror)!.geometry;
    // while the stand-ins are swapped in: an object met after the grid whose userData throws
    const trap = new THREE.Object3D();
    Object.defineProperty(trap.userData, 'shoalReflectionProxy', { get: () => { throw new Error('a userData that throws in the swap'); } });
    const trapped = sceneWith(water, mesh, trap);
    expect(() => kit.renderer.render(trapped, camera)).toThrow('a userData that throws in the swap');
    expect(mesh.geometry).toBe(source);
    trapped.remove(trap);
    kit.renderer.setRenderTarget(null);
    // and while drawing
    mesh.onBeforeRender = (_r, _s, drawnFor) => {
      if (drawnFor !== camera) throw new Error('a user callback that throws in the mirror');
    };
    expect(() => kit.renderer.render(sceneWith(water, mesh), camera)).toThrow('a user callback that throws in the mirror');
    expect(mesh.geometry).toBe(source);
    kit.renderer.setRenderTarget(null);
    mesh.onBeforeRender = () => {};
    let freed = 0;
    standIn.addEventListener('dispose', () => freed++);
    water.reflectionGrids = null;
    expect(freed).toBe(1);
    water.dispose();
    source.dispose();
    mesh.material.dispose();
  });

  it("refuses anything but 'auto' and null, naming the option", () => {
    expect(() => new WaterSystem({ reflectionGrids: 'yes' as never })).toThrow(/WaterSystem: reflectionGrids must be 'auto' or null, got 'yes'/);
    const water = new WaterSystem();
    expect(() => {
      water.reflectionGrids = undefined as never;
    }).toThrow(/reflectionGrids must be 'auto' or null, got undefined/);
    expect(water.reflectionGrids).toBe('auto');
    water.dispose();
  });
});
