// WaterSystem's passes as a user's frame sees them: renderer state put back, split screens,
// the user's clipping planes, two renderers, rotated and scaled water, instanced bounds and the
// shared environment.
import * as THREE from 'three';
import { compareImages, createHeadlessRenderer, type HeadlessRenderer, type RGBA8Image } from '@shoal/testkit';
import { createLakeScene, ReflectionPass, RendererState, Sky, WaterEnvironment, WaterSystem, type RefractionMode } from '@shoal/three';
import { centroidWhere, disposeMeshes, marker, projectToPixel } from '../helpers/scenes';

const SIZE = 128;
let kit: HeadlessRenderer;
beforeAll(() => {
  kit = createHeadlessRenderer({ width: SIZE, height: SIZE });
});
afterAll(() => kit.dispose());

/** Every piece of renderer state a water pass may touch, as plain values (the clipping planes by identity and content). */
function snapshot(renderer: THREE.WebGLRenderer) {
  const v = new THREE.Vector4();
  const c = new THREE.Color();
  return {
    target: renderer.getRenderTarget(),
    face: renderer.getActiveCubeFace(),
    mip: renderer.getActiveMipmapLevel(),
    viewport: renderer.getViewport(v).toArray(),
    scissor: renderer.getScissor(v).toArray(),
    scissorTest: renderer.getScissorTest(),
    clearColor: renderer.getClearColor(c).toArray(),
    clearAlpha: renderer.getClearAlpha(),
    autoClear: renderer.autoClear,
    clippingPlanes: renderer.clippingPlanes,
    clippingPlaneValues: renderer.clippingPlanes.map((p) => [...p.normal.toArray(), p.constant]),
    xr: renderer.xr.enabled,
    shadowAutoUpdate: renderer.shadowMap.autoUpdate,
    infoAutoReset: renderer.info.autoReset,
  };
}

/** Sets every piece of that state away from its default, so a pass that resets instead of restoring is seen. */
function unusualState(renderer: THREE.WebGLRenderer, userPlane: THREE.Plane): void {
  renderer.setViewport(10, 12, 90, 100);
  renderer.setScissor(8, 9, 80, 96);
  renderer.setScissorTest(true);
  renderer.setClearColor(new THREE.Color(0.1, 0.2, 0.3), 0.4);
  renderer.autoClear = false;
  renderer.clippingPlanes = [userPlane];
  renderer.xr.enabled = true;
  renderer.shadowMap.autoUpdate = false;
  renderer.info.autoReset = false;
}

function resetState(renderer: THREE.WebGLRenderer): void {
  renderer.setRenderTarget(null);
  renderer.setViewport(0, 0, SIZE, SIZE);
  renderer.setScissor(0, 0, SIZE, SIZE);
  renderer.setScissorTest(false);
  renderer.setClearColor(0x000000, 1);
  renderer.autoClear = true;
  renderer.clippingPlanes = [];
  renderer.xr.enabled = false;
  renderer.shadowMap.autoUpdate = true;
  renderer.info.autoReset = true;
}

describe('the renderer state after a frame with water is what it was before', () => {
  // a user plane that keeps nearly everything (so the passes still have work to do)
  const userPlane = new THREE.Plane(new THREE.Vector3(1, 0, 0), 500);
  afterEach(() => resetState(kit.renderer));

  it.each(['separate', 'reuse'] as const)('on the canvas, %s refraction', (refraction: RefractionMode) => {
    const lake = createLakeScene({ time: 2, water: { refraction } });
    const background = new THREE.Color(0.2, 0.1, 0.05); // (behind the sky; the refraction from above hides both)
    lake.scene.background = background;
    unusualState(kit.renderer, userPlane);
    kit.renderer.clear();
    const before = snapshot(kit.renderer);
    kit.renderer.render(lake.scene, lake.camera);
    expect(lake.water.lastFrame).toMatchObject({ reflection: true, refraction: refraction === 'separate', reusedOpaque: refraction === 'reuse' });
    const after = snapshot(kit.renderer);
    expect(after).toEqual(before);
    expect(after.clippingPlanes).toBe(before.clippingPlanes); // the user's own array, not a copy
    expect(lake.scene.background).toBe(background);
    expect(lake.sky.visible).toBe(true);
    lake.dispose();
  });

  it.each(['separate', 'reuse'] as const)("in a user's render target (a cube face and mip level), %s refraction", (refraction: RefractionMode) => {
    const lake = createLakeScene({ time: 2, water: { refraction } });
    const cube = new THREE.WebGLCubeRenderTarget(64, { generateMipmaps: false });
    unusualState(kit.renderer, userPlane);
    kit.renderer.setRenderTarget(cube, 3, 0);
    kit.renderer.clear();
    const before = snapshot(kit.renderer);
    const camera = lake.camera.clone();
    camera.aspect = 1;
    camera.updateProjectionMatrix();
    kit.renderer.render(lake.scene, camera);
    // an 8-bit, single-sampled target: reuse copies it
    expect(lake.water.lastFrame).toMatchObject({ reflection: true, refraction: refraction === 'separate', reusedOpaque: refraction === 'reuse' });
    expect(snapshot(kit.renderer)).toEqual(before);
    kit.renderer.setRenderTarget(null);
    cube.dispose();
    lake.dispose();
  });

  it.each(['separate', 'reuse'] as const)("in a user's scene (standard materials, shadows, fog, instances, a transparent object), %s refraction", (refraction: RefractionMode) => {
    kit.renderer.shadowMap.enabled = true;
    const scene = new THREE.Scene();
    scene.fog = new THREE.Fog(0x99aabb, 10, 80);
    const sky = new Sky();
    const water = new WaterSystem({ size: 60, environment: sky.environment, refraction });
    const standard = (color: number, extra: THREE.MeshStandardMaterialParameters = {}) => new THREE.MeshStandardMaterial({ color, ...extra });
    const ground = new THREE.Mesh(new THREE.PlaneGeometry(80, 80, 32, 32).rotateX(-Math.PI / 2), standard(0x556633));
    ground.position.y = -2;
    ground.receiveShadow = true;
    const ball = new THREE.Mesh(new THREE.SphereGeometry(2, 24, 12), standard(0xcc3322, { roughness: 0.4 }));
    ball.position.set(0, 2.5, 0);
    ball.castShadow = true;
    const boxes = new THREE.InstancedMesh(new THREE.BoxGeometry(1, 1, 1), standard(0x3366cc), 12);
    for (let i = 0; i < 12; i++) boxes.setMatrixAt(i, new THREE.Matrix4().makeTranslation(-9 + i * 1.5, i % 2 ? 1 : -1.5, -8));
    const glass = new THREE.Mesh(new THREE.BoxGeometry(2, 2, 2), standard(0x88ffcc, { transparent: true, opacity: 0.5 }));
    glass.position.set(5, 1.5, 3);
    const sun = new THREE.DirectionalLight(0xffffff, 2);
    sun.position.set(10, 20, 5);
    sun.castShadow = true;
    scene.add(sky, water, ground, ball, boxes, glass, sun, new THREE.AmbientLight(0x404040));
    const camera = new THREE.PerspectiveCamera(55, 1, 0.1, 200);
    unusualState(kit.renderer, userPlane);
    kit.renderer.shadowMap.autoUpdate = true; // this frame renders its shadows; the passes must not again
    kit.renderer.clear();
    const before = snapshot(kit.renderer);
    const gl = kit.gl;
    while (gl.getError() !== gl.NO_ERROR);
    for (let frame = 0; frame < 3; frame++) {
      camera.position.set(-20 + frame, 8, 22); // a moving camera
      camera.lookAt(0, 0, 0);
      kit.renderer.render(scene, camera);
      expect(water.lastFrame).toMatchObject({ reflection: true, refraction: refraction === 'separate', reusedOpaque: refraction === 'reuse' });
      expect(snapshot(kit.renderer)).toEqual(before);
    }
    expect(gl.getError()).toBe(gl.NO_ERROR);
    kit.renderer.shadowMap.enabled = false;
    disposeMeshes(scene);
    sun.dispose();
    sky.dispose();
    water.dispose();
  });

  it('the comparison sees a pass run without RendererState (the check can fail)', () => {
    const lake = createLakeScene({ time: 2 });
    unusualState(kit.renderer, userPlane);
    const before = snapshot(kit.renderer);
    const pass = new ReflectionPass();
    const state = new RendererState();
    // a bare pass: it binds its own target and leaves it bound
    pass.setSize(32, 32);
    pass.render(kit.renderer, lake.scene, lake.camera, new THREE.Plane(new THREE.Vector3(0, 1, 0), 0), true, state);
    expect(snapshot(kit.renderer)).not.toEqual(before);
    pass.dispose();
    lake.dispose();
  });
});

/** The left or right half of an image. */
function half(image: RGBA8Image, side: 'left' | 'right'): RGBA8Image {
  const w = image.width / 2;
  const data = new Uint8Array(w * image.height * 4);
  for (let y = 0; y < image.height; y++) data.set(image.data.subarray((y * image.width + (side === 'left' ? 0 : w)) * 4, (y * image.width + (side === 'left' ? w : image.width)) * 4), y * w * 4);
  return { width: w, height: image.height, data };
}

describe('split screen: two cameras side by side with setViewport and setScissor', () => {
  afterEach(() => {
    resetState(kit.renderer);
    kit.renderer.setSize(SIZE, SIZE, false);
  });

  it.each(['separate', 'reuse'] as const)('each half equals that camera rendered alone at the half size (%s refraction)', (refraction: RefractionMode) => {
    const lake = createLakeScene({ time: 2, aspect: 0.5, water: { refraction } });
    const other = lake.camera.clone();
    lake.setView('grazing');
    const cameras = { left: other, right: lake.camera };
    const w = SIZE / 2;
    // each camera alone, on a canvas the size of its half
    kit.renderer.setSize(w, SIZE, false);
    const alone = { left: (kit.renderer.render(lake.scene, cameras.left), kit.readPixels()), right: (kit.renderer.render(lake.scene, cameras.right), kit.readPixels()) };
    kit.renderer.setSize(SIZE, SIZE, false);
    kit.renderer.setScissorTest(true);
    for (const [side, camera] of Object.entries(cameras) as Array<['left' | 'right', THREE.PerspectiveCamera]>) {
      const x = side === 'left' ? 0 : w;
      kit.renderer.setViewport(x, 0, w, SIZE);
      kit.renderer.setScissor(x, 0, w, SIZE);
      kit.renderer.render(lake.scene, camera);
      expect(lake.water.lastFrame).toMatchObject({ reflection: true, refraction: refraction === 'separate', reusedOpaque: refraction === 'reuse' });
    }
    const split = kit.readPixels();
    for (const side of ['left', 'right'] as const) {
      // the same target sizes and the same lookups at the same pixel sizes: identical on llvmpipe
      // (measured: SSIM 1, no pixel off); a copy of the canvas's corner instead of the half's
      // viewport gives SSIM 0.982 and 0.17% of pixels off on the right half
      const comparison = compareImages(half(split, side), alone[side], { threshold: 0.1 });
      expect(comparison.ssim).toBeGreaterThan(0.995);
      expect(comparison.ratio).toBeLessThan(0.001);
    }
    lake.dispose();
  });
});

describe("the user's clipping planes", () => {
  afterEach(() => resetState(kit.renderer));

  it.each(['oblique', 'clipPlane'] as const)('clip the user\'s objects in the main pass and in the reflection, and stay the user\'s (%s)', (clipMode) => {
    const scene = new THREE.Scene();
    scene.background = new THREE.Color(0, 0, 0);
    const water = new WaterSystem({ size: 40, resolutionScale: 1, clipMode, refraction: 'separate', normalStrength: 0, rippleStrength: 0 });
    const kept = marker([-3, 2, 0], [2, 2, 2], 0x00ff00);
    const clipped = marker([3, 2, 0], [2, 2, 2], 0xff0000);
    scene.add(water, kept, clipped);
    const camera = new THREE.PerspectiveCamera(60, 1, 0.1, 100);
    camera.position.set(0, 6, 14);
    camera.lookAt(0, 0, 0);
    camera.updateMatrixWorld();
    const planes = [new THREE.Plane(new THREE.Vector3(-1, 0, 0), 0)]; // keeps x < 0
    kit.renderer.clippingPlanes = planes;
    kit.renderer.render(scene, camera);
    expect(kit.renderer.clippingPlanes).toBe(planes);
    expect(planes).toHaveLength(1);
    const count = (image: RGBA8Image, channel: 0 | 1): number => {
      let n = 0;
      for (let i = 0; i < image.data.length; i += 4) if (image.data[i + channel]! > 100 && image.data[i + (1 - channel)]! < 60) n++;
      return n;
    };
    const main = kit.readPixels();
    const reflection = kit.readPixels(water.reflectionTarget);
    expect(count(main, 1)).toBeGreaterThan(200); // the kept marker, seen directly
    expect(count(main, 0)).toBe(0); // the clipped one is not
    expect(count(reflection, 1)).toBeGreaterThan(200); // the kept marker in the mirror
    expect(count(reflection, 0)).toBe(0); // and the clipped one not there either
    disposeMeshes(scene);
    water.dispose();
  });
});

describe("a pass's own clip plane ends with the pass", () => {
  afterEach(() => {
    resetState(kit.renderer);
    kit.renderer.toneMapping = THREE.NoToneMapping;
  });

  /**
   * Pixels of two transparent boxes drawn after the water, in a frame with or without it: a red one
   * above the water, a green one below the water's level but beside the surface (so nothing hides
   * it). A pass's clip plane left on for the rest of the frame cuts one or the other.
   */
  function transparentBoxPixels(options: ConstructorParameters<typeof WaterSystem>[0] | null, eyeHeight = 6): { red: number; green: number } {
    const scene = new THREE.Scene();
    scene.background = new THREE.Color(0, 0, 0);
    const floor = marker([0, -2, 0], [16, 0.5, 16], 0x204060); // something beyond the surface, so refraction runs
    const seeThrough = (color: number) => new THREE.MeshBasicMaterial({ color, transparent: true, opacity: 0.9 });
    const above = new THREE.Mesh(new THREE.BoxGeometry(2, 2, 2), seeThrough(0xff0000));
    above.position.set(0, 1.5, 0);
    const beside = new THREE.Mesh(new THREE.BoxGeometry(2, 2, 2), seeThrough(0x00ff00));
    beside.position.set(-7, -1.5, 0);
    scene.add(floor, above, beside);
    const water = options ? new WaterSystem({ size: 8, ...options }) : null;
    if (water) scene.add(water);
    const camera = new THREE.PerspectiveCamera(70, 1, 0.1, 100);
    camera.position.set(0, eyeHeight, 12);
    camera.lookAt(-2, 0.5, 0);
    camera.updateMatrixWorld();
    kit.renderer.render(scene, camera);
    const image = kit.readPixels();
    // the red box itself only: the rows above the gap between it and the water (its reflection is below)
    const [, gapRow] = projectToPixel(new THREE.Vector3(0, 0.25, 0), camera, SIZE, SIZE);
    const count = { red: 0, green: 0 };
    for (let y = 0; y < SIZE; y++) {
      for (let x = 0; x < SIZE; x++) {
        const i = (y * SIZE + x) * 4;
        const [r, g] = [image.data[i]!, image.data[i + 1]!];
        if (r > 150 && g < 80 && y < gapRow) count.red++;
        if (g > 150 && r < 80) count.green++;
      }
    }
    disposeMeshes(scene);
    for (const box of [above, beside]) box.geometry.dispose();
    water?.dispose();
    return count;
  }

  it.each([
    ['separate refraction (oblique)', { refraction: 'separate' as const }],
    ['clip-plane reflection', { clipMode: 'clipPlane' as const }],
    ['clip-plane reflection, separate refraction', { clipMode: 'clipPlane' as const, refraction: 'separate' as const }],
  ])('%s: transparent objects drawn after the water are still drawn whole', (_, options) => {
    const without = transparentBoxPixels(null);
    expect(without.red).toBeGreaterThan(200);
    expect(without.green).toBeGreaterThan(100); // measured: 198 of each
    expect(transparentBoxPixels(options)).toEqual(without);
  });

  it('with the eye within its near distance of the water (the clip-plane fallback of both passes)', () => {
    const without = transparentBoxPixels(null, 0.05);
    expect(without.red).toBeGreaterThan(200);
    expect(transparentBoxPixels({ refraction: 'separate' }, 0.05)).toEqual(without);
  });

  it('on a tone-mapped canvas (the box beyond the water makes reuse draw the separate pass)', () => {
    kit.renderer.toneMapping = THREE.ACESFilmicToneMapping;
    expect(transparentBoxPixels({ refraction: 'reuse' })).toEqual(transparentBoxPixels(null));
  });
});

describe('two WaterSystems on two renderers in one process', () => {
  it('do not disturb each other: each frame equals the same frame rendered with one renderer alone', () => {
    const second = createHeadlessRenderer({ width: SIZE, height: SIZE });
    const lakes = [createLakeScene({ time: 2 }), createLakeScene({ time: 2, view: 'grazing' })];
    const kits = [kit, second];
    const alone = lakes.map((lake, i) => {
      kits[i]!.renderer.render(lake.scene, lake.camera);
      return kits[i]!.readPixels();
    });
    // interleaved: one renderer's frame between every two of the other's, three times
    for (let round = 0; round < 3; round++) {
      lakes.forEach((lake, i) => kits[i]!.renderer.render(lake.scene, lake.camera));
      lakes.forEach((_, i) => {
        const comparison = compareImages(kits[i]!.readPixels(), alone[i]!, { threshold: 0.05 });
        expect(comparison.ratio).toBe(0);
      });
    }
    // one renderer's frame drawn in the middle of the other's reflection pass: the pass guard is
    // per renderer, so the inner frame runs its own passes and comes out whole
    const trigger = marker([0, 4, 0], [0.5, 0.5, 0.5], 0xffffff);
    let draws = 0;
    let inner: RGBA8Image | null = null;
    trigger.onBeforeRender = () => {
      // its first draw is in the main pass (it draws before the water), its second in the reflection
      if (++draws === 2) {
        lakes[1]!.water.lastFrame.reflection = false; // set again only if its passes run
        second.renderer.render(lakes[1]!.scene, lakes[1]!.camera);
        inner = second.readPixels();
      }
    };
    lakes[0]!.scene.add(trigger);
    kit.renderer.render(lakes[0]!.scene, lakes[0]!.camera);
    expect(draws).toBeGreaterThanOrEqual(2);
    expect(lakes[1]!.water.lastFrame.reflection).toBe(true);
    expect(compareImages(inner!, alone[1]!, { threshold: 0.05 }).ratio).toBe(0);
    lakes[0]!.scene.remove(trigger);
    trigger.geometry.dispose();
    (trigger.material as THREE.Material).dispose();
    // the same scene drawn by both renderers: each keeps its own mirrored camera and pass guard
    kit.renderer.render(lakes[0]!.scene, lakes[0]!.camera);
    second.renderer.render(lakes[0]!.scene, lakes[0]!.camera);
    expect(compareImages(kit.readPixels(), alone[0]!, { threshold: 0.05 }).ratio).toBe(0);
    expect(compareImages(second.readPixels(), alone[0]!, { threshold: 0.05 }).ratio).toBe(0);
    lakes.forEach((lake) => lake.dispose());
    second.dispose();
  });
});

describe('rotated and scaled water reflects in its own plane', () => {
  /** Bright-red pixels too dim to be the marker itself: its reflection. */
  const reflectionCentroid = (image: RGBA8Image) => centroidWhere(image, (r, g, b) => r > 25 && r < 200 && g < 12 && b < 40);

  /** The world plane through the transformed surface's corners, normal towards where local +y maps: independent of WaterSystem's own. */
  function planeOfCorners(water: WaterSystem): THREE.Plane {
    const m = water.surface.matrixWorld;
    const [a, b, c] = [new THREE.Vector3(0, 0, 0), new THREE.Vector3(1, 0, 0), new THREE.Vector3(0, 0, 1)].map((p) => p.applyMatrix4(m));
    const plane = new THREE.Plane().setFromCoplanarPoints(a!, c!, b!);
    const up = new THREE.Vector3(0, 1, 0).applyMatrix4(m).sub(a!);
    if (plane.normal.dot(up) < 0) plane.negate();
    return plane;
  }

  it.each([
    ['tilted 25° about z', new THREE.Euler(0, 0, THREE.MathUtils.degToRad(25)), new THREE.Vector3(1, 1, 1), new THREE.Vector3(1, 1, 1)],
    ['tilted and scaled (2, 1, 0.5)', new THREE.Euler(THREE.MathUtils.degToRad(-20), THREE.MathUtils.degToRad(30), 0), new THREE.Vector3(2, 1, 0.5), new THREE.Vector3(1, 1, 1)],
    // a parent's non-uniform scale shears the tilted plane: its normal is no longer the rotation's
    ['tilted inside a parent scaled (1, 2.5, 1)', new THREE.Euler(0, 0, THREE.MathUtils.degToRad(20)), new THREE.Vector3(1, 1, 1), new THREE.Vector3(1, 2.5, 1)],
    // mirrored (negative determinant): the front is still where local +y maps
    ['tilted and mirrored (−1, 1, 1)', new THREE.Euler(0, 0, THREE.MathUtils.degToRad(25)), new THREE.Vector3(-1, 1, 1), new THREE.Vector3(1, 1, 1)],
  ])('%s: a marker in front of the plane appears where the mirror law puts it', (_, rotation, scale, parentScale) => {
    const scene = new THREE.Scene();
    scene.background = new THREE.Color(0, 0, 0.05);
    const water = new WaterSystem({ size: 30, level: 0, resolutionScale: 1, normalStrength: 0, rippleStrength: 0, waterColor: 0x000000, specularStrength: 0, refraction: 'separate' });
    const parent = new THREE.Group();
    parent.scale.copy(parentScale);
    water.rotation.copy(rotation);
    water.scale.copy(scale);
    parent.add(water);
    parent.updateMatrixWorld(true);
    const plane = planeOfCorners(water);
    const centre = new THREE.Vector3(1.5, 0, -1).addScaledVector(plane.normal, 2.5);
    const box = marker(centre.toArray() as [number, number, number], [0.8, 0.8, 0.8], 0xff0000);
    scene.add(parent, box);
    const camera = new THREE.PerspectiveCamera(55, 1, 0.1, 200);
    camera.position.copy(new THREE.Vector3(-3, 0, 9).addScaledVector(plane.normal, 7));
    camera.up.copy(plane.normal);
    camera.lookAt(0, 0, 0);
    camera.updateMatrixWorld();
    kit.renderer.render(scene, camera);
    expect(water.lastFrame.reflection).toBe(true);
    const image = kit.readPixels();
    const seen = reflectionCentroid(image);
    expect(seen.count).toBeGreaterThan(20);
    // the mirror law: the image of the marker's centre reflected in the plane
    const mirrored = centre.clone().addScaledVector(plane.normal, -2 * plane.distanceToPoint(centre));
    const [px, py] = projectToPixel(mirrored, camera, SIZE, SIZE);
    // a box's reflection is centred on its mirrored centre up to perspective: within 3 px
    expect(Math.hypot(seen.x - px, seen.y - py)).toBeLessThan(3);
    // and the check can fail: a mirror in the horizontal plane y = 0 puts it elsewhere
    const flat = centre.clone().setY(-centre.y);
    const [fx, fy] = projectToPixel(flat, camera, SIZE, SIZE);
    expect(Math.hypot(seen.x - fx, seen.y - fy)).toBeGreaterThan(10);
    disposeMeshes(scene);
    water.dispose();
  });

  it('a mirrored water (scale.x = −1) is shaded from above, as the same water unmirrored', () => {
    const frame = (scaleX: number): RGBA8Image => {
      const lake = createLakeScene({ time: 2, water: { normalStrength: 0, rippleStrength: 0 } });
      lake.water.scale.x = scaleX;
      lake.water.updateMatrixWorld(true);
      kit.renderer.render(lake.scene, lake.camera);
      lake.dispose();
      return kit.readPixels();
    };
    // flat water is symmetric under x → −x: the same image, up to rasterising the mirrored quad
    expect(compareImages(frame(-1), frame(1), { threshold: 0.1 }).ratio).toBeLessThan(0.002);
  });
});

describe('the pass policy', () => {
  it("counts an InstancedMesh by its instances' bounds, not its geometry's", () => {
    const scene = new THREE.Scene();
    scene.background = new THREE.Color(0.5, 0.6, 0.8);
    const water = new WaterSystem({ size: 40, refraction: 'separate' });
    // the object sits below the water; its instances stand above it
    const instances = new THREE.InstancedMesh(new THREE.BoxGeometry(1, 1, 1), new THREE.MeshBasicMaterial({ color: 0xff0000 }), 2);
    instances.position.y = -5;
    instances.setMatrixAt(0, new THREE.Matrix4().makeTranslation(-2, 8, 0));
    instances.setMatrixAt(1, new THREE.Matrix4().makeTranslation(2, 8, 0));
    instances.updateMatrixWorld();
    scene.add(water, instances);
    const camera = new THREE.PerspectiveCamera(50, 1, 0.1, 200);
    camera.position.set(0, 8, 20);
    camera.lookAt(0, 0, 0);
    camera.updateMatrixWorld();
    kit.renderer.render(scene, camera);
    expect(water.lastFrame).toMatchObject({ reflection: true, refraction: false });
    instances.geometry.dispose();
    instances.material.dispose();
    instances.dispose();
    water.dispose();
  });

  /** A scene with the water at y = 0, a camera at (0, eyeY, 20) looking at the origin, and `objects`. */
  function policyFrame(objects: THREE.Object3D[], eyeY = 8, background: THREE.Scene['background'] = new THREE.Color(0.5, 0.6, 0.8)) {
    const scene = new THREE.Scene();
    scene.background = background;
    const water = new WaterSystem({ size: 40, refraction: 'separate' });
    scene.add(water, ...objects);
    const camera = new THREE.PerspectiveCamera(50, 1, 0.1, 200);
    camera.position.set(0, eyeY, 20);
    camera.lookAt(0, 0, 0);
    camera.updateMatrixWorld();
    kit.renderer.render(scene, camera);
    const frame = { ...water.lastFrame };
    water.dispose();
    return frame;
  }

  it("counts a BatchedMesh by its instances' bounds", () => {
    const batched = new THREE.BatchedMesh(2, 100, 100, new THREE.MeshBasicMaterial({ color: 0x00ff00 }));
    const box = batched.addGeometry(new THREE.BoxGeometry(1, 1, 1));
    // three r166 split instances from geometries (addInstance); before it, each geometry is one instance of the same id
    const instance = typeof batched.addInstance === 'function' ? batched.addInstance(box) : box;
    batched.setMatrixAt(instance, new THREE.Matrix4().makeTranslation(0, 8, 0));
    batched.position.y = -5; // the object below the water, its one instance above it
    batched.updateMatrixWorld();
    expect(policyFrame([batched])).toMatchObject({ reflection: true, refraction: false });
    batched.dispose();
    batched.material.dispose();
  });

  it('counts a sprite by the sphere it turns in', () => {
    const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ color: 0xff0000 }));
    sprite.position.set(0, 3, 0);
    sprite.scale.set(2, 2, 1);
    sprite.updateMatrixWorld();
    expect(policyFrame([sprite])).toMatchObject({ reflection: true, refraction: false });
    sprite.material.dispose();
  });

  it('renders the refraction from below when the sky beyond the surface is a texture, with nothing else above', () => {
    const texture = new THREE.DataTexture(new Uint8Array([255, 0, 0, 255]), 1, 1);
    texture.needsUpdate = true;
    const floor = marker([0, -6, 0], [40, 0.5, 40], 0x806040);
    expect(policyFrame([floor], -2, texture)).toMatchObject({ refraction: true });
    // and from below with a plain colour there is nothing to render beyond
    expect(policyFrame([floor], -2)).toMatchObject({ refraction: false });
    floor.geometry.dispose();
    (floor.material as THREE.Material).dispose();
    texture.dispose();
  });

  it('can be replaced: a policy that asks for no pass gets none', () => {
    const lake = createLakeScene({ time: 2 });
    lake.water.passPolicy = { decide: (_, decision) => Object.assign(decision, { inView: true, reflection: false, refraction: false }) };
    kit.renderer.render(lake.scene, lake.camera);
    expect(lake.water.lastFrame).toMatchObject({ reflection: false, refraction: false, reusedOpaque: false });
    expect(() => (lake.water.skipEmptyPasses = false)).toThrow(/skipEmptyPasses belongs to the default pass policy/);
    lake.dispose();
  });
});

describe('the shared environment', () => {
  it("is one set of objects: the sky's, the water's and the terrain's uniforms hold the environment's own", () => {
    const lake = createLakeScene();
    const environment = lake.sky.environment;
    expect(lake.water.environment).toBe(environment);
    expect(lake.water.material.uniforms.sunDirection.value).toBe(environment.sunDirection);
    expect(lake.terrain.material.uniforms.sunDirection.value).toBe(environment.sunDirection);
    expect(lake.sky.skyUniforms.horizon.value).toBe(environment.skyHorizon);
    environment.sunDirection.set(0, 1, 0);
    expect(lake.water.material.uniforms.sunDirection.value.toArray()).toEqual([0, 1, 0]);
    lake.dispose();
  });

  it('never overwrites what the user set: a water with its own sun keeps it beside a Sky', () => {
    const scene = new THREE.Scene();
    const sky = new Sky({ sunDirection: [1, 1, 0] });
    const water = new WaterSystem({ size: 20, sunDirection: [0, 1, 0] });
    scene.add(sky, water, marker([0, -2, 0], [30, 1, 30], 0x806040));
    const camera = new THREE.PerspectiveCamera(50, 1, 0.1, 200);
    camera.position.set(0, 8, 20);
    camera.lookAt(0, 0, 0);
    kit.renderer.render(scene, camera);
    expect(water.material.uniforms.sunDirection.value.toArray()).toEqual([0, 1, 0]);
    disposeMeshes(scene);
    sky.dispose();
    water.dispose();
  });

  it("createLakeScene gives an object that sets its own sun an environment of its own, not an error", () => {
    const lake = createLakeScene({ water: { sunDirection: [0, 1, 0] }, terrain: { sunColor: 0xff0000 } });
    expect(lake.water.environment).not.toBe(lake.sky.environment);
    expect(lake.terrain.environment).not.toBe(lake.sky.environment);
    expect(lake.water.material.uniforms.sunDirection.value.toArray()).toEqual([0, 1, 0]);
    lake.dispose();
  });

  it('rejects an environment together with its own sun or sky options, naming both', () => {
    const environment = new WaterEnvironment();
    expect(() => new WaterSystem({ environment, sunColor: 0xffffff })).toThrow(/WaterSystem: give either environment or sunColor, not both/);
    expect(() => new Sky({ environment, horizon: 0xffffff })).toThrow(/Sky: give either environment or horizon, not both/);
    expect(() => new WaterSystem({ environment: {} as WaterEnvironment })).toThrow(/environment must be a WaterEnvironment/);
  });
});

describe('an ArrayCamera (split views; WebXR draws its eyes through one)', () => {
  afterEach(() => {
    resetState(kit.renderer);
    kit.renderer.setSize(SIZE, SIZE, false);
  });

  /** Two eyes `separation` apart, side by side on the canvas, as WebXR sets them up. */
  function eyes(base: THREE.PerspectiveCamera, separation: number): THREE.ArrayCamera {
    const w = SIZE / 2;
    const views = [-1, 1].map((side, i) => {
      const eye = base.clone();
      eye.aspect = 0.5;
      eye.updateProjectionMatrix();
      eye.position.add(new THREE.Vector3(side * separation * 0.5, 0, 0).applyQuaternion(base.quaternion));
      eye.updateMatrixWorld();
      (eye as THREE.PerspectiveCamera & { viewport: THREE.Vector4 }).viewport = new THREE.Vector4(i * w, 0, w, SIZE);
      return eye;
    });
    const pair = new THREE.ArrayCamera(views);
    pair.position.copy(base.position);
    pair.quaternion.copy(base.quaternion);
    pair.updateMatrixWorld();
    return pair;
  }

  it.each(['separate', 'reuse'] as const)('each eye gets its own mirror and viewport: each half equals that eye drawn alone, with the reflection\'s parallax (%s refraction)', (refraction: RefractionMode) => {
    const scene = new THREE.Scene();
    scene.background = new THREE.Color(0x6080a0);
    const water = new WaterSystem({ size: 80, refraction, rippleStrength: 0, normalStrength: 0, waterColor: 0x000000 });
    const ball = marker([0, 3, -12], [2, 2, 2], 0xff2020);
    scene.add(water, ball);
    const base = new THREE.PerspectiveCamera(60, 1, 0.1, 200);
    base.position.set(0, 1.6, 0);
    base.lookAt(0, 0, -12);
    base.updateMatrixWorld();
    const pair = eyes(base, 0.8);
    const w = SIZE / 2;
    kit.renderer.setSize(w, SIZE, false);
    const alone = pair.cameras.map((eye) => (kit.renderer.render(scene, eye), kit.readPixels()));
    kit.renderer.setSize(SIZE, SIZE, false);
    kit.renderer.render(scene, pair);
    const both = kit.readPixels();
    expect(water.lastFrame.reflection).toBe(true);
    const reflectionCentroids = (['left', 'right'] as const).map((side, i) => {
      const comparison = compareImages(half(both, side), alone[i]!, { threshold: 0.1 });
      expect(comparison.ssim).toBeGreaterThan(0.995);
      expect(comparison.ratio).toBeLessThan(0.002);
      // the marker's reflection in this eye: red below the waterline, where the mirrored marker projects
      const waterline = projectToPixel(new THREE.Vector3(0, 0, -12), pair.cameras[i]!, w, SIZE)[1];
      const seen = centroidWhere({ ...half(both, side), data: half(both, side).data.map((v, k) => (Math.floor(k / 4 / w) < waterline ? 0 : v)) }, (r, g, b) => r > g + 30 && r > b + 30);
      const predicted = projectToPixel(new THREE.Vector3(0, -3, -12), pair.cameras[i]!, w, SIZE);
      expect(seen.count).toBeGreaterThan(5);
      expect(Math.abs(seen.x - predicted[0])).toBeLessThan(1);
      return seen.x;
    });
    // the eyes see the reflection from 0.8 apart: it sits at different columns in the two halves
    expect(reflectionCentroids[0]! - reflectionCentroids[1]!).toBeGreaterThan(1.5);
    water.dispose();
    disposeMeshes(scene);
  });
});
