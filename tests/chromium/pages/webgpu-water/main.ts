// The same water scene drawn by the WebGL WaterSystem (WebGLRenderer) and by @shoal/three/webgpu's
// (WebGPURenderer, on its WebGPU backend and on its WebGL2 fallback), into render targets read
// back for tests/chromium/webgpu-water.test.ts; with the renderers' memory counts around a
// water's life, and the errors both WaterSystems give for the same bad options.
import * as THREE from 'three';
import { RenderTarget, WebGPURenderer } from 'three/webgpu';
import { ABSORPTION_TINT, ABSORPTION_VIEW, BELOW_FOV, BELOW_SLANT } from './views';
import { SHORE_SLOPE, shoreCamera } from '../../../helpers/shoreRamp';
import { createLakeScene as createGLLake, WaterSystem as GLWaterSystem, type LakeView } from '@shoal/three';
import { createLakeScene as createGPULake, createTerrain as createGPUTerrain, Sky as GPUSky, WaterSystem as GPUWaterSystem } from '@shoal/three/webgpu';

const SIZE = 96;
const water = { size: 80, rippleStrength: 0, normalStrength: 0, waterOpacity: 0.2 };
/** The same flat water with the ripples' offset of the lookups (eqs 7–8) strong, and still (time 0): the two paths must offset alike. */
const rippled = { ...water, rippleStrength: 0.06 };
/** The flat water with its reflection found in the opaque pass's image (reflectionMethod 'screenSpace'). */
const screenSpace = { ...water, reflectionMethod: 'screenSpace' as const };
type Refraction = 'reuse' | 'separate';
type Pass = 'mirror' | 'reflector';

/** A red ball above flat water (its reflection below the horizon), a green box below it, a dark bed. */
function buildScene() {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x6080a0);
  const above = new THREE.Mesh(new THREE.SphereGeometry(1.5, 32, 16), new THREE.MeshBasicMaterial({ color: 0xff2020 }));
  above.position.set(-3, 4, -10);
  const below = new THREE.Mesh(new THREE.BoxGeometry(3, 3, 3), new THREE.MeshBasicMaterial({ color: 0x20ff20 }));
  below.position.set(4, -2.5, -8);
  const bed = new THREE.Mesh(new THREE.PlaneGeometry(80, 80).rotateX(-Math.PI / 2), new THREE.MeshBasicMaterial({ color: 0x202020 }));
  bed.position.y = -6;
  scene.add(above, below, bed);
  const camera = new THREE.PerspectiveCamera(55, 1, 0.1, 200);
  camera.position.set(0, 1.5, 8);
  camera.lookAt(0, -1, -10);
  camera.updateMatrixWorld();
  const mirrored = new THREE.Vector3(-3, -4, -10).project(camera);
  return { scene, camera, mirrored: [(mirrored.x * 0.5 + 0.5) * SIZE, (0.5 - mirrored.y * 0.5) * SIZE] as [number, number] };
}

/**
 * A WebGPURenderer (its WebGL2 fallback with `forceWebGL`), initialised at size², drawing into a
 * render target of that size (sRGB-encoded with `srgb`), which is bound.
 */
async function startRenderer(options: { forceWebGL?: boolean; size?: number; srgb?: boolean } = {}) {
  const { forceWebGL = false, size = SIZE, srgb = false } = options;
  const renderer = new WebGPURenderer({ forceWebGL });
  await renderer.init();
  renderer.setSize(size, size, false);
  const isWebGPU = (renderer.backend as { isWebGPUBackend?: boolean }).isWebGPUBackend === true;
  const target = new RenderTarget(size, size);
  if (srgb) target.texture.colorSpace = THREE.SRGBColorSpace;
  renderer.setRenderTarget(target);
  return { renderer, target, isWebGPU };
}

/** Rows top-down, RGBA8. */
function flipRows(pixels: Uint8Array): number[] {
  const out: number[] = [];
  for (let y = SIZE - 1; y >= 0; y--) out.push(...pixels.subarray(y * SIZE * 4, (y + 1) * SIZE * 4));
  return out;
}

function drawWebGL(refraction: Refraction, options: Record<string, unknown> = water) {
  const renderer = new THREE.WebGLRenderer();
  renderer.setSize(SIZE, SIZE, false);
  const target = new THREE.WebGLRenderTarget(SIZE, SIZE);
  target.texture.colorSpace = THREE.SRGBColorSpace;
  const { scene, camera, mirrored } = buildScene();
  const w = new GLWaterSystem({ ...options, refraction });
  scene.add(w);
  renderer.setRenderTarget(target);
  renderer.render(scene, camera);
  renderer.render(scene, camera);
  const pixels = new Uint8Array(SIZE * SIZE * 4);
  renderer.readRenderTargetPixels(target, 0, 0, SIZE, SIZE, pixels);
  w.dispose();
  target.dispose();
  renderer.dispose();
  return { backend: 'WebGLRenderer', refraction, rippled: options === rippled, lastFrame: { ...w.lastFrame }, pixels: flipRows(pixels), mirrored };
}

/**
 * On the WebGPU backend the frame is drawn into a render target and read back (a screenshot of a
 * WebGPU canvas can come back blank here). On the WebGL2 fallback it is drawn on the canvas and
 * read through a 2D canvas: in three r187 that backend's copy of a render target's opaque pass
 * comes out empty (measured; the canvas's is right), so a render target there refracts nothing.
 */
async function drawWebGPU(forceWebGL: boolean, refraction: Refraction, reflectionPass: Pass = 'mirror', options: Record<string, unknown> = water) {
  const renderer = new WebGPURenderer({ forceWebGL });
  await renderer.init();
  renderer.setSize(SIZE, SIZE, false);
  const isWebGPU = (renderer.backend as { isWebGPUBackend?: boolean }).isWebGPUBackend === true;
  const target = isWebGPU ? new RenderTarget(SIZE, SIZE) : null;
  if (target) target.texture.colorSpace = THREE.SRGBColorSpace;
  const { scene, camera, mirrored } = buildScene();
  const settle = async () => {
    if (target) await renderer.readRenderTargetPixelsAsync(target, 0, 0, 1, 1);
  };
  renderer.setRenderTarget(target);
  renderer.render(scene, camera);
  await settle();
  const memoryBefore = { ...renderer.info.memory };
  const w = new GPUWaterSystem({ ...options, refraction, reflectionPass });
  scene.add(w);
  renderer.render(scene, camera);
  // the second frame, a frame later (three draws its reflector once an animation frame)
  await new Promise(requestAnimationFrame);
  renderer.render(scene, camera);
  let pixels: number[];
  if (target) {
    pixels = Array.from((await renderer.readRenderTargetPixelsAsync(target, 0, 0, SIZE, SIZE)) as Uint8Array);
  } else {
    const copy = document.createElement('canvas');
    copy.width = copy.height = SIZE;
    const context = copy.getContext('2d')!;
    context.drawImage(renderer.domElement, 0, 0);
    pixels = Array.from(context.getImageData(0, 0, SIZE, SIZE).data);
  }
  const memoryWith = { ...renderer.info.memory };
  // ten frames more: nothing grows per frame
  for (let k = 0; k < 10; k++) renderer.render(scene, camera);
  await settle();
  const memoryLater = { ...renderer.info.memory };
  const lastFrame = { ...w.lastFrame };
  w.dispose();
  renderer.render(scene, camera);
  await settle();
  const memoryAfter = { ...renderer.info.memory };
  target?.dispose();
  renderer.dispose();
  return { backend: isWebGPU ? 'WebGPU' : 'WebGL2 fallback', refraction, reflectionPass, rippled: options === rippled, pixels, mirrored, lastFrame, memoryBefore, memoryWith, memoryLater, memoryAfter };
}

/**
 * What Shoal's mirror draws, on either backend: its draw calls as objects are added below and
 * above the plane (and with the eye on the plane, where it leaves them out itself); on the WebGPU
 * backend, the frame with the narrowed frustum and with the whole target, and with the ball's
 * layer left out of reflectionLayers.
 */
async function mirrorPass(forceWebGL: boolean) {
  const { renderer, target, isWebGPU } = await startRenderer({ forceWebGL, srgb: true });
  const { scene, camera } = buildScene();
  const w = new GPUWaterSystem({ ...water, refraction: 'separate' });
  scene.add(w);
  const frame = async (view: THREE.Camera = camera) => {
    renderer.render(scene, view);
    const pixels = isWebGPU ? Array.from((await renderer.readRenderTargetPixelsAsync(target, 0, 0, SIZE, SIZE)) as Uint8Array) : [];
    return { pixels, lastFrame: { ...w.lastFrame } };
  };
  const counts: Record<string, Record<string, unknown>> = {};
  counts.scene = (await frame()).lastFrame;
  const box = new THREE.BoxGeometry(1, 1, 1);
  const grey = new THREE.MeshBasicMaterial({ color: 0x808080 });
  for (let k = 0; k < 5; k++) {
    const under = new THREE.Mesh(box, grey);
    under.position.set(-6 + 3 * k, -1.5, -6);
    scene.add(under);
  }
  counts['five boxes below'] = (await frame()).lastFrame;
  const over = new THREE.Mesh(box, grey);
  over.position.set(2, 2, -6);
  scene.add(over);
  counts['one box above'] = (await frame()).lastFrame;
  // an eye nearer the plane than its near distance: no room for the oblique plane, so the mirror leaves out what lies beyond
  const low = camera.clone();
  low.position.y = 0.05;
  low.updateMatrixWorld();
  counts['eye on the plane'] = (await frame(low)).lastFrame;
  scene.remove(over);
  const images: Record<string, { pixels: number[]; lastFrame: Record<string, unknown> }> = {};
  if (isWebGPU) {
    images.tight = await frame();
    w.mirror!.tightFrustum = false;
    images.whole = await frame();
    w.mirror!.tightFrustum = true;
    const ball = scene.children[0]!;
    ball.layers.set(1);
    camera.layers.enable(1);
    images.ballOnLayer1 = await frame();
    w.reflectionLayers.disable(1);
    images.layer1LeftOut = await frame();
  }
  w.dispose();
  box.dispose();
  grey.dispose();
  target.dispose();
  renderer.dispose();
  return { backend: isWebGPU ? 'WebGPU' : 'WebGL2 fallback', counts, images };
}

/** reflectionMethod 'screenSpace' with the camera under the water: the frame it cannot serve draws the mirror. */
async function screenSpaceBelow() {
  const { renderer, target } = await startRenderer();
  const { scene, camera } = buildScene();
  camera.position.set(0, -1.5, 8);
  camera.lookAt(0, 1, -10);
  camera.updateMatrixWorld();
  const w = new GPUWaterSystem(screenSpace);
  scene.add(w);
  renderer.render(scene, camera);
  await renderer.readRenderTargetPixelsAsync(target, 0, 0, 1, 1);
  const lastFrame = { ...w.lastFrame };
  w.dispose();
  target.dispose();
  renderer.dispose();
  return lastFrame;
}

/**
 * The terrain on either backend, its heights computed once (bakeHeights, the default) and per
 * vertex: the frames, how often the compute ran, the frame after a shape change beside a fresh
 * per-vertex terrain of that shape, and the memory counts around its life.
 */
async function terrainHeights(forceWebGL: boolean) {
  const { renderer, target, isWebGPU } = await startRenderer({ forceWebGL });
  const camera = new THREE.PerspectiveCamera(50, 1, 0.5, 400);
  camera.position.set(-60, 35, 60);
  camera.lookAt(0, 0, 0);
  camera.updateMatrixWorld();
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x304050);
  const draw = async () => {
    renderer.render(scene, camera);
    return Array.from((await renderer.readRenderTargetPixelsAsync(target, 0, 0, SIZE, SIZE)) as Uint8Array);
  };
  await draw();
  const memoryBefore = { ...renderer.info.memory };
  const frameOf = async (bakeHeights: boolean, amplitude?: number) => {
    const terrain = createGPUTerrain({ bakeHeights, segments: 96, ...(amplitude === undefined ? {} : { amplitude }) });
    scene.add(terrain);
    const pixels = await draw();
    return { terrain, pixels };
  };
  const baked = await frameOf(true);
  await draw();
  await draw();
  const runsSteady = baked.terrain.material.heightCompute?.runs ?? -1;
  baked.terrain.material.uniforms.amplitude.value = 6;
  baked.terrain.updateBounds();
  const changed = await draw();
  const runsAfterChange = baked.terrain.material.heightCompute?.runs ?? -1;
  baked.terrain.dispose();
  await draw();
  const memoryAfter = { ...renderer.info.memory };
  const perVertex = await frameOf(false);
  perVertex.terrain.dispose();
  const perVertexChanged = await frameOf(false, 6);
  perVertexChanged.terrain.dispose();
  const bakedFirst = baked.pixels;
  target.dispose();
  renderer.dispose();
  return { backend: isWebGPU ? 'WebGPU' : 'WebGL2 fallback', baked: bakedFirst, perVertex: perVertex.pixels, changed, perVertexChanged: perVertexChanged.pixels, runsSteady, runsAfterChange, memoryBefore, memoryAfter };
}

/** The terrain seen by an orthographic camera, and by one backed away four times as far along the same line. */
async function terrainOrthographic() {
  const { renderer, target } = await startRenderer();
  const terrain = createGPUTerrain({ size: 300, segments: 32, amplitude: -3 });
  const scene = new THREE.Scene().add(terrain);
  const frames = [];
  for (const distance of [1, 4]) {
    const camera = new THREE.OrthographicCamera(-12, 12, 12, -12, 0.1, 1000);
    camera.position.set(0, 30, 35).multiplyScalar(distance);
    camera.lookAt(0, 0, 0);
    camera.updateMatrixWorld();
    renderer.render(scene, camera);
    frames.push(Array.from((await renderer.readRenderTargetPixelsAsync(target, 0, 0, SIZE, SIZE)) as Uint8Array));
  }
  terrain.dispose();
  target.dispose();
  renderer.dispose();
  return frames;
}

/**
 * The terrain in three's shadows on the WebGPU backend (as tests/three/terrain-shadows.test.ts on
 * WebGL): a lone hill under a low sun from +x, its heights baked or not, casting and receiving; and
 * flat ground under a box. Brightness (red, 0–255) around world points of a top view.
 */
async function terrainShadows() {
  const renderer = new WebGPURenderer();
  await renderer.init();
  renderer.shadowMap.enabled = true;
  const W = 128;
  renderer.setSize(W, W, false);
  const target = new RenderTarget(W, W);
  target.texture.colorSpace = THREE.SRGBColorSpace;
  renderer.setRenderTarget(target);
  const elevation = (20 * Math.PI) / 180;
  const sunDirection = new THREE.Vector3(Math.cos(elevation), Math.sin(elevation), 0);
  const plain = { grassColor: 0x808080, mudColor: 0x808080, sandColor: 0x808080, detailStrength: 0, noiseStrength: 0, sunDirection: [sunDirection.x, sunDirection.y, sunDirection.z] as [number, number, number], ambientColor: 0x202020 };
  const sun = new THREE.DirectionalLight(0xffffff, 1);
  sun.position.copy(sunDirection).multiplyScalar(60);
  sun.castShadow = true;
  sun.shadow.mapSize.set(512, 512);
  Object.assign(sun.shadow.camera, { left: -40, right: 40, top: 40, bottom: -40, near: 1, far: 150 });
  sun.shadow.camera.updateProjectionMatrix();
  const camera = new THREE.PerspectiveCamera(50, 1, 0.5, 300);
  camera.position.set(0, 70, 0.01);
  camera.lookAt(0, 0, 0);
  camera.updateMatrixWorld();
  const brightness = async (objects: THREE.Object3D[], points: Array<[number, number, number]>) => {
    const scene = new THREE.Scene().add(...objects, sun);
    renderer.render(scene, camera);
    const pixels = (await renderer.readRenderTargetPixelsAsync(target, 0, 0, W, W)) as Uint8Array;
    scene.remove(...objects, sun);
    return points.map((p) => {
      const ndc = new THREE.Vector3(...p).project(camera);
      const [cx, cy] = [Math.floor((ndc.x * 0.5 + 0.5) * W), Math.floor((0.5 - ndc.y * 0.5) * W)];
      let sum = 0;
      for (let y = cy - 1; y <= cy + 1; y++) for (let x = cx - 1; x <= cx + 1; x++) sum += pixels[(y * W + x) * 4]!;
      return sum / 9;
    });
  };
  const hills: Record<string, number[]> = {};
  for (const bakeHeights of [true, false]) {
    const hill = createGPUTerrain({ ...plain, size: 80, segments: 96, amplitude: 9, base: 0, sigma: [5, 5], bakeHeights });
    hill.castShadow = hill.receiveShadow = true;
    // the lee foot (x = −20, in the 25-unit shadow of the 9-unit hill) and the sunny foot (x = +20)
    const feet: Array<[number, number, number]> = [[-20, 0, 0], [20, 0, 0]];
    hills[`baked ${bakeHeights}`] = await brightness([hill], feet);
    hill.castShadow = false;
    hills[`baked ${bakeHeights}, not casting`] = await brightness([hill], feet);
    hill.dispose();
  }
  const ground = createGPUTerrain({ ...plain, size: 80, segments: 16, amplitude: 0, base: 0 });
  ground.receiveShadow = true;
  const box = new THREE.Mesh(new THREE.BoxGeometry(6, 6, 6), new THREE.MeshBasicMaterial());
  box.position.set(0, 8, 0);
  box.castShadow = true;
  // the box's shadow centre (from (0, 8, 0) away from the sun down to y = 0), and open ground
  const spots: Array<[number, number, number]> = [[-8 / Math.tan(elevation), 0, 0], [15, 0, 15]];
  const boxShadow = await brightness([ground, box], spots);
  ground.receiveShadow = false;
  ground.material.needsUpdate = true;
  const boxNotReceived = await brightness([ground, box], spots);
  ground.dispose();
  box.geometry.dispose();
  box.material.dispose();
  sun.dispose();
  target.dispose();
  renderer.dispose();
  return { hills, boxShadow, boxNotReceived };
}

/**
 * Several waters on the WebGPU backend (as tests/three/several-waters.test.ts on WebGL): two
 * coplanar pools, each alone and both together, and a pool at another height; per frame, how many
 * render() calls ran (the frame and its passes), the image and each water's lastFrame.
 */
async function severalWaters() {
  const renderer = new WebGPURenderer();
  await renderer.init();
  const W = 128;
  renderer.setSize(W, W, false);
  const target = new RenderTarget(W, W);
  renderer.setRenderTarget(target);
  const camera = new THREE.PerspectiveCamera(60, 1, 0.1, 200);
  camera.position.set(0, 8, 22);
  camera.lookAt(0, 0, 0);
  camera.updateMatrixWorld();
  const pool = (x: number, y = 0) => {
    const w = new GPUWaterSystem({ size: 18 });
    w.position.set(x, y, 0);
    w.update(1.5);
    return w;
  };
  const box = (position: [number, number, number], color: number) => {
    const mesh = new THREE.Mesh(new THREE.BoxGeometry(2, 2, 2), new THREE.MeshBasicMaterial({ color }));
    mesh.position.set(...position);
    return mesh;
  };
  const markers = [box([-10, 3, -2], 0xff3030), box([10, 3, -2], 0x30ff30)];
  const frame = async (waters: GPUWaterSystem[], view: THREE.Camera = camera, props: THREE.Object3D[] = markers) => {
    const scene = new THREE.Scene();
    scene.background = new THREE.Color(0x7090b0);
    scene.add(...props, ...waters);
    const before = renderer.info.calls;
    renderer.render(scene, view);
    const renders = renderer.info.calls - before;
    const pixels = Array.from((await renderer.readRenderTargetPixelsAsync(target, 0, 0, W, W)) as Uint8Array);
    scene.remove(...props, ...waters);
    return { renders, pixels, lastFrames: waters.map((w) => ({ ...w.lastFrame })) };
  };
  const [left, right] = [pool(-10), pool(10)];
  const dry = await frame([]);
  const both = await frame([left, right]);
  const leftAlone = await frame([left]);
  const rightAlone = await frame([right]);
  const [low, high] = [pool(-10), pool(10, 0.5)];
  const heights = await frame([low, high]);
  // from below two absorbing pools side by side, the eye under the left one looking along the
  // surface: past the critical angle each mirrors the bed and its stones, absorbed over the
  // mirror's depth, which the pool sampling the other's mirror takes with its image
  const bed = new THREE.Mesh(new THREE.PlaneGeometry(60, 30).rotateX(-Math.PI / 2), new THREE.MeshBasicMaterial({ color: 0xd0b080 }));
  bed.position.y = -4;
  const under = [bed, box([6, -3, -3], 0xff3030), box([14, -3, 3], 0x3030ff), box([-12, -3, 2], 0x30ff30)];
  const deep = (x: number) => {
    const w = new GPUWaterSystem({ size: 18, absorption: [0.08, 0.15, 0.3], rippleStrength: 0, normalStrength: 0 });
    w.position.set(x, 0, 0);
    w.update(1.5);
    return w;
  };
  const belowCamera = new THREE.PerspectiveCamera(60, 1, 0.1, 200);
  belowCamera.position.set(-4, -1.5, 0.5);
  belowCamera.lookAt(10, -0.2, 0);
  belowCamera.updateMatrixWorld();
  const [deepLeft, deepRight] = [deep(-9), deep(9)];
  const below = {
    dry: await frame([], belowCamera, under),
    both: await frame([deepLeft, deepRight], belowCamera, under),
    leftAlone: await frame([deepLeft], belowCamera, under),
    rightAlone: await frame([deepRight], belowCamera, under),
  };
  for (const w of [left, right, low, high, deepLeft, deepRight]) w.dispose();
  for (const m of [...markers, ...under]) {
    m.geometry.dispose();
    (m.material as THREE.Material).dispose();
  }
  target.dispose();
  renderer.dispose();
  return { size: W, dry, both, leftAlone, rightAlone, heights, below };
}

/**
 * One camera rendered twice in one animation frame, moved under the water in between, beside a
 * fresh render from below; and three waters at three heights (how many render() calls a frame makes).
 */
async function sameFrameAndHeights() {
  const { renderer, target } = await startRenderer();
  const read = async () => Array.from((await renderer.readRenderTargetPixelsAsync(target, 0, 0, SIZE, SIZE)) as Uint8Array);
  const below = (camera: THREE.PerspectiveCamera) => {
    camera.position.set(0, -1.5, 8);
    camera.lookAt(0, 1, -10);
    camera.updateMatrixWorld();
  };
  const a = buildScene();
  const w = new GPUWaterSystem(water);
  a.scene.add(w);
  renderer.render(a.scene, a.camera);
  below(a.camera);
  renderer.render(a.scene, a.camera);
  const moved = await read();
  const movedFrame = { ...w.lastFrame };
  w.dispose();
  await new Promise(requestAnimationFrame);
  const b = buildScene();
  const fresh = new GPUWaterSystem(water);
  b.scene.add(fresh);
  below(b.camera);
  renderer.render(b.scene, b.camera);
  const freshPixels = await read();
  fresh.dispose();
  // three waters one above another
  const c = buildScene();
  const waters = [0, 2, 4].map((y) => {
    const pool = new GPUWaterSystem({ ...water, size: 10 });
    pool.position.set(-6 + 6 * (y / 2), y - 1, -6);
    return pool;
  });
  c.scene.add(...waters);
  const calls = [];
  for (let k = 0; k < 2; k++) {
    await new Promise(requestAnimationFrame);
    const before = renderer.info.calls;
    renderer.render(c.scene, c.camera);
    calls.push(renderer.info.calls - before);
  }
  for (const pool of waters) pool.dispose();
  target.dispose();
  renderer.dispose();
  return { moved, movedFrame, fresh: freshPixels, calls };
}

/**
 * Frames 'reuse' cannot serve, drawn by the separate pass instead: a transparent box beyond the
 * surface (three draws it after the water, so the copy lacks it), on the WebGPU backend into a
 * target; and the WebGL2 fallback drawing into a target (three r187's copy there is empty).
 */
async function reuseFallbacks() {
  const out: Record<string, { lastFrame: Record<string, unknown>; pixel: number[]; greenPixels: number }> = {};
  for (const [label, forceWebGL, transparent] of [['transparent beyond', false, true], ['fallback into a target', true, false]] as const) {
    const { renderer, target } = await startRenderer({ forceWebGL, srgb: true });
    const { scene, camera } = buildScene();
    let glass: THREE.Mesh | null = null;
    if (transparent) {
      glass = new THREE.Mesh(new THREE.BoxGeometry(4, 2, 4), new THREE.MeshBasicMaterial({ color: 0xff00ff, transparent: true, opacity: 0.9 }));
      glass.position.set(-2, -1.5, -4);
      scene.add(glass);
    }
    const w = new GPUWaterSystem({ ...water, refraction: 'reuse' });
    scene.add(w);
    renderer.render(scene, camera);
    renderer.render(scene, camera);
    const pixels = (await renderer.readRenderTargetPixelsAsync(target, 0, 0, SIZE, SIZE)) as Uint8Array;
    const at = glass ? glass.position.clone().setY(0).project(camera) : new THREE.Vector3();
    const [x, y] = [Math.floor((at.x * 0.5 + 0.5) * SIZE), Math.floor((at.y * 0.5 + 0.5) * SIZE)];
    let greenPixels = 0;
    for (let k = 0; k < pixels.length; k += 4) if (pixels[k + 1]! > pixels[k]! + 40 && pixels[k + 1]! > pixels[k + 2]! + 40) greenPixels++;
    out[label] = { lastFrame: { ...w.lastFrame }, pixel: Array.from(pixels.subarray((y * SIZE + x) * 4, (y * SIZE + x) * 4 + 3)), greenPixels };
    w.dispose();
    glass?.geometry.dispose();
    (glass?.material as THREE.Material | undefined)?.dispose();
    target.dispose();
    renderer.dispose();
  }
  return out;
}

/** The setters and accessors the WebGPU water shares with the WebGL one. */
function setterChecks() {
  const out: Record<string, string | number> = {};
  const w = new GPUWaterSystem();
  w.passPolicy = { decide: (_query, decision) => decision };
  out.skipEmptyPasses = errorOf(() => { w.skipEmptyPasses = false; });
  out.clipMode = errorOf(() => { (w as unknown as { clipMode: string }).clipMode = 'clipPlane'; });
  const parent = new THREE.Group();
  parent.position.y = 5;
  const lifted = new GPUWaterSystem({ level: 1 });
  parent.add(lifted);
  out.level = lifted.level;
  out.reflectorClipBias = errorOf(() => new GPUWaterSystem({ reflectionPass: 'reflector', clipBias: 5 }));
  out.reflectorLayers = errorOf(() => new GPUWaterSystem({ reflectionPass: 'reflector', reflectionLayers: new THREE.Layers() }));
  for (const water of [w, lifted]) water.dispose();
  return out;
}

/** The lake with and without the terrain's coarse stand-in for the mirror (reflectionSegments 2), each with and without its water. */
async function terrainProxy() {
  const { renderer, target } = await startRenderer({ size: LAKE });
  const frames: Record<string, number[]> = {};
  for (const reflectionSegments of [null, 2]) {
    const lake = createGPULake({ time: 2, terrain: { reflectionSegments } });
    for (const withWater of [true, false]) {
      lake.water.visible = withWater;
      renderer.render(lake.scene, lake.camera);
      frames[`${reflectionSegments ?? 'none'} ${withWater ? 'water' : 'no water'}`] = Array.from((await renderer.readRenderTargetPixelsAsync(target, 0, 0, LAKE, LAKE)) as Uint8Array);
    }
    lake.dispose();
    // from below, where the mirror shows the bed: drawn whole, the stand-in left alone
    const under = createGPULake({ time: 2, view: 'underwater', terrain: { reflectionSegments } });
    renderer.render(under.scene, under.camera);
    frames[`${reflectionSegments ?? 'none'} underwater`] = Array.from((await renderer.readRenderTargetPixelsAsync(target, 0, 0, LAKE, LAKE)) as Uint8Array);
    under.dispose();
  }
  target.dispose();
  renderer.dispose();
  return frames;
}

/**
 * A user's heightfield (a 128-segment PlaneGeometry under three's MeshStandardMaterial, crossing
 * the water) on each backend, with reflectionGrids 'auto' and null: the frame's triangles, the
 * mesh's draws with another geometry than its own (the mirror's stand-in), and its geometry after.
 */
async function gridStandIns(forceWebGL: boolean) {
  const { renderer, target, isWebGPU } = await startRenderer({ forceWebGL });
  const geometry = new THREE.PlaneGeometry(50, 50, 128, 128).rotateX(-Math.PI / 2);
  const position = geometry.attributes.position!;
  for (let i = 0; i < position.count; i++) position.setY(i, 2.5 * Math.sin(position.getX(i) * 0.35) * Math.cos(position.getZ(i) * 0.3) - 0.5);
  geometry.computeVertexNormals();
  const mesh = new THREE.Mesh(geometry, new THREE.MeshStandardMaterial({ color: 0x5d8a3a }));
  const { scene, camera } = buildScene();
  scene.add(mesh);
  const counts: Record<string, { triangles: number; standInDraws: number; viewDraws: number; restored: boolean }> = {};
  for (const reflectionGrids of ['auto', null] as const) {
    const w = new GPUWaterSystem({ ...water, size: 60, reflectionGrids });
    scene.add(w);
    let standInDraws = 0;
    let viewDraws = 0;
    mesh.onBeforeRender = (_r, _s, drawnFor, drawnWith) => {
      if (drawnWith !== geometry) standInDraws++;
      else if (drawnFor === camera) viewDraws++;
    };
    renderer.render(scene, camera);
    renderer.info.autoReset = false;
    renderer.info.reset();
    standInDraws = viewDraws = 0;
    renderer.render(scene, camera);
    counts[String(reflectionGrids)] = { triangles: renderer.info.render.triangles, standInDraws, viewDraws, restored: mesh.geometry === geometry };
    renderer.info.autoReset = true;
    scene.remove(w);
    w.dispose();
  }
  geometry.dispose();
  mesh.material.dispose();
  target.dispose();
  renderer.dispose();
  return { backend: isWebGPU ? 'WebGPU' : 'WebGL2 fallback', counts };
}

/** reflectionUpdate 'onChange' on the WebGPU backend: which frames draw the reflection anew. */
async function onChangeFrames(reflectionPass: Pass): Promise<Array<[string, boolean]>> {
  const { renderer, target } = await startRenderer();
  const { scene, camera } = buildScene();
  const w = new GPUWaterSystem({ ...water, reflectionUpdate: 'onChange', reflectionPass });
  scene.add(w);
  renderer.setRenderTarget(target);
  const ball = scene.children[0]!;
  const steps: Array<[string, () => void]> = [
    ['first frame', () => {}],
    ['nothing changed', () => {}],
    ['the ripple clock advanced', () => w.update(1.5)],
    ['the ball moved', () => ball.position.x += 0.5],
    ['nothing changed again', () => {}],
    ['invalidate()', () => w.invalidate()],
    ['the camera moved', () => { camera.position.y += 0.2; camera.updateMatrixWorld(); }],
  ];
  const drawn: Array<[string, boolean]> = [];
  for (const [label, change] of steps) {
    // one render per animation frame, as an app draws (three runs the reflector once a frame)
    await new Promise(requestAnimationFrame);
    change();
    renderer.render(scene, camera);
    drawn.push([label, w.lastFrame.reflectionDrawn]);
  }
  await renderer.readRenderTargetPixelsAsync(target, 0, 0, 1, 1);
  w.dispose();
  target.dispose();
  renderer.dispose();
  return drawn;
}

/**
 * reflectionUpdate 'onChange' on the WebGPU backend: which renders keep the copies of the opaque
 * pass ('reuse'; with absorption its depth's too) taken in an earlier one, how many copies each
 * render took (the backend's copyFramebufferToTexture calls), and how far a kept copy's frame is
 * from one copied anew (the largest channel difference, 8-bit): the first frame against the next
 * (kept), and the frame kept after the ball moved against the same view with 'always' (copied).
 */
async function onChangeCopies(options: Record<string, unknown>): Promise<{ kept: Array<[string, boolean, number]>; keptAgainstFirst: number; keptAgainstCopied: number }> {
  const { renderer, target } = await startRenderer();
  const { scene, camera } = buildScene();
  const w = new GPUWaterSystem({ ...water, ...options, reflectionUpdate: 'onChange' });
  scene.add(w);
  renderer.setRenderTarget(target);
  const backend = renderer.backend as unknown as { copyFramebufferToTexture(...args: unknown[]): unknown };
  const copyOf = backend.copyFramebufferToTexture.bind(backend);
  let copies = 0;
  backend.copyFramebufferToTexture = (...args: unknown[]) => {
    copies++;
    return copyOf(...args);
  };
  const ball = scene.children[0]!;
  const pixels = async () => Array.from((await renderer.readRenderTargetPixelsAsync(target, 0, 0, SIZE, SIZE)) as Uint8Array);
  const largest = (a: number[], b: number[]) => a.reduce((m, v, k) => (k % 4 === 3 ? m : Math.max(m, Math.abs(v - b[k]!))), 0);
  const steps: Array<[string, () => void]> = [
    ['first frame', () => {}],
    ['nothing changed', () => {}],
    ['the ripple clock advanced', () => w.update(1.5)],
    ['the ball moved', () => ball.position.x += 0.5],
    ['nothing changed again', () => {}],
    ['invalidate()', () => w.invalidate()],
    ['the camera moved', () => { camera.position.y += 0.2; camera.updateMatrixWorld(); }],
  ];
  const kept: Array<[string, boolean, number]> = [];
  const frames = new Map<string, number[]>();
  for (const [label, change] of steps) {
    await new Promise(requestAnimationFrame);
    change();
    copies = 0;
    renderer.render(scene, camera);
    kept.push([label, w.lastFrame.opaqueCopyKept, copies]);
    if (label === 'first frame' || label === 'nothing changed' || label === 'nothing changed again') frames.set(label, await pixels());
  }
  // the view of 'nothing changed again', copied: the camera back, every render copying
  camera.position.y -= 0.2;
  camera.updateMatrixWorld();
  w.reflectionUpdate = 'always';
  await new Promise(requestAnimationFrame);
  renderer.render(scene, camera);
  const copied = await pixels();
  const keptAgainstFirst = largest(frames.get('nothing changed')!, frames.get('first frame')!);
  const keptAgainstCopied = largest(frames.get('nothing changed again')!, copied);
  w.dispose();
  target.dispose();
  renderer.dispose();
  return { kept, keptAgainstFirst, keptAgainstCopied };
}

/**
 * The pass policy and the material's life on the WebGPU backend: water under a sky with nothing
 * else above it (no reflection needed), the same with skipEmptyPasses off, water under a plain
 * background colour; and the textures after twenty octave changes.
 */
async function policyAndLife() {
  const { renderer, target } = await startRenderer({ srgb: true });
  const camera = new THREE.PerspectiveCamera(55, 1, 0.1, 200);
  camera.position.set(0, 2, 8);
  camera.lookAt(0, -1, -10);
  camera.updateMatrixWorld();
  const draw = async (scene: THREE.Scene, w: GPUWaterSystem) => {
    renderer.setRenderTarget(target);
    renderer.render(scene, camera);
    await new Promise(requestAnimationFrame);
    renderer.render(scene, camera);
    const pixels = Array.from((await renderer.readRenderTargetPixelsAsync(target, 0, 0, SIZE, SIZE)) as Uint8Array);
    return { pixels, lastFrame: { ...w.lastFrame } };
  };
  const skyScene = (skipEmptyPasses: boolean) => {
    const scene = new THREE.Scene();
    const sky = new GPUSky();
    // (the separate refraction: from above it draws no sky beyond the surface, so skipping it changes nothing either)
    const w = new GPUWaterSystem({ ...water, refraction: 'separate', skipEmptyPasses, environment: sky.environment });
    scene.add(sky, w);
    return { scene, w, dispose: () => { w.dispose(); sky.dispose(); } };
  };
  const skipped = skyScene(true);
  const skippedFrame = await draw(skipped.scene, skipped.w);
  skipped.dispose();
  const drawnAnyway = skyScene(false);
  const drawnFrame = await draw(drawnAnyway.scene, drawnAnyway.w);
  drawnAnyway.dispose();
  const flat = new THREE.Scene();
  flat.background = new THREE.Color(0xd04020);
  const flatWater = new GPUWaterSystem(water);
  flat.add(flatWater);
  const flatFrame = await draw(flat, flatWater);
  // twenty rebuilds of the shading (octaves), each drawn: the copy of the opaque pass is one texture throughout
  const scene = buildScene().scene;
  const w = new GPUWaterSystem(water);
  scene.add(w);
  await draw(scene, w);
  const texturesBefore = renderer.info.memory.textures;
  for (let k = 0; k < 20; k++) {
    w.material.octaves = 1 + (k % 6);
    await draw(scene, w);
  }
  const texturesAfter = renderer.info.memory.textures;
  flatWater.dispose();
  w.dispose();
  target.dispose();
  renderer.dispose();
  return { skipped: skippedFrame, drawn: drawnFrame, flat: flatFrame, texturesBefore, texturesAfter };
}

/**
 * Two views side by side — a split screen — and each drawn alone, by the same water: on the
 * WebGPU backend in the halves of a render target twice the canvas's width (an app's target
 * unlike the canvas); on the WebGL2 fallback in viewports of a canvas that wide. Rows top-down.
 */
async function splitScreen(forceWebGL: boolean, options: Record<string, unknown>, refraction: Refraction, reflectionPass: Pass = 'mirror') {
  const second = new THREE.PerspectiveCamera(55, 1, 0.1, 200);
  second.position.set(3, 2.2, 7);
  second.lookAt(-2, -1.5, -10);
  second.updateMatrixWorld();
  const cameras = [buildScene().camera, second];
  const draw = async (views: number[]) => {
    const width = SIZE * views.length;
    const renderer = new WebGPURenderer({ forceWebGL });
    await renderer.init();
    const isWebGPU = (renderer.backend as { isWebGPUBackend?: boolean }).isWebGPUBackend === true;
    renderer.setSize(isWebGPU ? SIZE : width, SIZE, false);
    const target = isWebGPU ? new RenderTarget(width, SIZE) : null;
    if (target) target.texture.colorSpace = THREE.SRGBColorSpace;
    const { scene } = buildScene();
    // Shoal's sky for the background (the screen-space reflection needs one it can draw): three
    // r187 clears for a colour background even without autoClear, and WebGPU clears a whole
    // attachment whatever the scissor, so each view would wipe the other
    scene.background = null;
    const sky = new GPUSky();
    const w = new GPUWaterSystem({ ...options, refraction, reflectionPass, environment: sky.environment });
    scene.add(sky, w);
    renderer.setRenderTarget(target);
    // one clear for the frame
    renderer.autoClear = false;
    const frame = () => {
      // the whole frame cleared (a WebGL clear keeps to the scissor the last view left)
      if (target) target.scissorTest = false;
      else renderer.setScissorTest(false);
      renderer.clear();
      views.forEach((camera, k) => {
        if (target) {
          target.viewport.set(k * SIZE, 0, SIZE, SIZE);
          target.scissor.copy(target.viewport);
          target.scissorTest = true;
        } else {
          renderer.setViewport(k * SIZE, 0, SIZE, SIZE);
          renderer.setScissor(k * SIZE, 0, SIZE, SIZE);
          renderer.setScissorTest(true);
        }
        renderer.render(scene, cameras[camera]!);
      });
    };
    frame();
    await new Promise(requestAnimationFrame);
    frame();
    let pixels: number[];
    if (target) {
      pixels = Array.from((await renderer.readRenderTargetPixelsAsync(target, 0, 0, width, SIZE)) as Uint8Array);
    } else {
      const copy = document.createElement('canvas');
      copy.width = width;
      copy.height = SIZE;
      const context = copy.getContext('2d')!;
      context.drawImage(renderer.domElement, 0, 0);
      pixels = Array.from(context.getImageData(0, 0, width, SIZE).data);
    }
    const lastFrame = { ...w.lastFrame };
    w.dispose();
    sky.dispose();
    target?.dispose();
    renderer.dispose();
    return { pixels, lastFrame };
  };
  const alone = [await draw([0]), await draw([1])];
  const split = await draw([0, 1]);
  return { backend: forceWebGL ? 'WebGL2 fallback' : 'WebGPU', options: JSON.stringify({ ...options, refraction, reflectionPass }), alone: alone.map((a) => a.pixels), split: split.pixels, lastFrame: split.lastFrame };
}

/**
 * Cameras made and dropped as an app goes (one frame each): the passes hold a target per camera
 * in use, and give it up once the camera has gone 60 frames undrawn.
 */
async function manyCameras(forceWebGL: boolean, refraction: Refraction) {
  const renderer = new WebGPURenderer({ forceWebGL });
  await renderer.init();
  renderer.setSize(SIZE, SIZE, false);
  const isWebGPU = (renderer.backend as { isWebGPUBackend?: boolean }).isWebGPUBackend === true;
  const target = isWebGPU ? new RenderTarget(SIZE, SIZE) : null;
  const { scene, camera } = buildScene();
  const w = new GPUWaterSystem({ ...water, refraction });
  scene.add(w);
  renderer.setRenderTarget(target);
  // each render its own animation frame: three counts frames by them
  const frameFrom = async (view: THREE.Camera) => {
    await new Promise(requestAnimationFrame);
    renderer.render(scene, view);
  };
  await frameFrom(camera);
  await frameFrom(camera);
  const steady = renderer.info.memory.renderTargets;
  for (let k = 0; k < 20; k++) {
    const other = camera.clone();
    other.position.x += 0.1 * k;
    other.updateMatrixWorld();
    await frameFrom(other);
  }
  const crowded = renderer.info.memory.renderTargets;
  for (let k = 0; k < 64; k++) await frameFrom(camera);
  const after = renderer.info.memory.renderTargets;
  const lastFrame = { ...w.lastFrame };
  w.dispose();
  target?.dispose();
  renderer.dispose();
  return { backend: isWebGPU ? 'WebGPU' : 'WebGL2 fallback', refraction, steady, crowded, after, lastFrame };
}

/** The memory counts before the lake (water, terrain, sky), while it draws, and after its dispose(). */
async function lakeLife(forceWebGL: boolean) {
  const renderer = new WebGPURenderer({ forceWebGL });
  await renderer.init();
  renderer.setSize(SIZE, SIZE, false);
  const isWebGPU = (renderer.backend as { isWebGPUBackend?: boolean }).isWebGPUBackend === true;
  const target = isWebGPU ? new RenderTarget(SIZE, SIZE) : null;
  renderer.setRenderTarget(target);
  const empty = new THREE.Scene();
  const lake = createGPULake({ time: 2 });
  const frameOf = async (scene: THREE.Scene) => {
    await new Promise(requestAnimationFrame);
    renderer.render(scene, lake.camera);
  };
  await frameOf(empty);
  const before = { ...renderer.info.memory };
  await frameOf(lake.scene);
  await frameOf(lake.scene);
  const drawing = { ...renderer.info.memory };
  lake.dispose();
  await frameOf(empty);
  const after = { ...renderer.info.memory };
  target?.dispose();
  renderer.dispose();
  return { backend: isWebGPU ? 'WebGPU' : 'WebGL2 fallback', before, drawing, after };
}

/** Each water drawn by the other kind of renderer: the errors it gives. */
async function wrongRenderers() {
  const gpuRenderer = new WebGPURenderer();
  await gpuRenderer.init();
  const glRenderer = new THREE.WebGLRenderer();
  const { scene, camera } = buildScene();
  const attempt = (renderer: { render(s: THREE.Scene, c: THREE.Camera): void }, w: THREE.Object3D & { dispose(): void }) => {
    scene.add(w);
    const error = errorOf(() => renderer.render(scene, camera));
    w.dispose();
    return error;
  };
  const errors = { webglWaterOnWebGPU: attempt(gpuRenderer, new GLWaterSystem(water)), webgpuWaterOnWebGL: attempt(glRenderer, new GPUWaterSystem(water)) };
  gpuRenderer.dispose();
  glRenderer.dispose();
  return errors;
}

const LAKE = 128;

/**
 * How a lake is changed before it is drawn: its terrain stretched unevenly, its water's options,
 * or caustics of this strength on its bed with the water hidden (the bed seen directly).
 */
interface LakeLook { stretched?: boolean; water?: Record<string, unknown>; caustics?: number; movedWater?: boolean; light?: boolean; camera?: { position: [number, number, number]; target: [number, number, number] } }

function lookAs(lake: { scene: THREE.Scene; terrain: { scale: THREE.Vector3; setCaustics(water: never, strength?: number): void }; water: THREE.Object3D }, look: LakeLook): void {
  if (look.stretched) lake.terrain.scale.set(1.6, 1, 0.7);
  // the water moved along its plane and turned about the vertical: its frame, origin and square
  // are then none of the identity's
  if (look.movedWater) {
    lake.water.position.x += 3;
    lake.water.position.z -= 2;
    lake.water.rotation.y = Math.PI / 6;
  }
  // a light in the scene: the terrain is shaded through its lighting model (its shadows' path)
  if (look.light) lake.scene.add(new THREE.DirectionalLight(0xffffff, 1));
  if (look.camera) {
    const camera = (lake as unknown as { camera: THREE.PerspectiveCamera }).camera;
    camera.position.set(...look.camera.position);
    camera.lookAt(...look.camera.target);
    camera.updateMatrixWorld();
  }
  if (look.caustics !== undefined) {
    lake.terrain.setCaustics(lake.water as never, look.caustics);
    lake.water.visible = false;
  }
}

/** The paper's lake at t = 2 s in the default view, by each path; rows top-down. */
function lakeWebGL(view: LakeView, look: LakeLook = {}): number[] {
  const renderer = new THREE.WebGLRenderer();
  renderer.setSize(LAKE, LAKE, false);
  const target = new THREE.WebGLRenderTarget(LAKE, LAKE);
  target.texture.colorSpace = THREE.SRGBColorSpace;
  const lake = createGLLake({ time: 2, view, water: look.water ?? {} });
  lookAs(lake, look);
  renderer.setRenderTarget(target);
  renderer.render(lake.scene, lake.camera);
  renderer.render(lake.scene, lake.camera);
  const pixels = new Uint8Array(LAKE * LAKE * 4);
  renderer.readRenderTargetPixels(target, 0, 0, LAKE, LAKE, pixels);
  lake.dispose();
  target.dispose();
  renderer.dispose();
  const out: number[] = [];
  for (let y = LAKE - 1; y >= 0; y--) out.push(...pixels.subarray(y * LAKE * 4, (y + 1) * LAKE * 4));
  return out;
}

/**
 * The WebGL water's underwater view drawn straight to a tone-mapped sRGB canvas (as most apps
 * draw): the pass copies the canvas, undoes its encoding and curve, absorbs, and the curve and
 * encoding are applied again. Beside it, the expected frame: the same lake drawn into a linear
 * half-float target (the pass's plain path), which three's own tone mapping and encoding then
 * carry to the canvas on a quad; and the canvas frame with the view hidden (the bed as if in air).
 * Each as 8-bit RGBA rows top-down, with lastFrame.underwater.
 */
function underwaterCanvas(toneMapping: THREE.ToneMapping): { canvas: number[]; expected: number[]; inAir: number[]; underwater: boolean[] } {
  const renderer = new THREE.WebGLRenderer();
  renderer.setSize(LAKE, LAKE, false);
  renderer.toneMapping = toneMapping;
  renderer.outputColorSpace = THREE.SRGBColorSpace;
  const lake = createGLLake({ time: 2, view: 'underwater', water: { absorption: [0.08, 0.15, 0.3] } });
  lookAs(lake, { camera: { position: [-8, -1, 8], target: [-14, -3, 14] } });
  const triangle = lake.water.getObjectByName('ShoalWater.underwater')!;
  const toCanvas = (): number[] => {
    renderer.setRenderTarget(null);
    renderer.render(lake.scene, lake.camera);
    renderer.render(lake.scene, lake.camera);
    return canvasPixels(renderer.domElement);
  };
  const canvas = toCanvas();
  const underwater = [lake.water.lastFrame.underwater];
  const linear = new THREE.WebGLRenderTarget(LAKE, LAKE, { type: THREE.HalfFloatType });
  renderer.setRenderTarget(linear);
  renderer.render(lake.scene, lake.camera);
  renderer.render(lake.scene, lake.camera);
  underwater.push(lake.water.lastFrame.underwater);
  const quad = new THREE.Mesh(new THREE.PlaneGeometry(2, 2), new THREE.ShaderMaterial({
    uniforms: { linear: { value: linear.texture } },
    vertexShader: 'varying vec2 vUv; void main() { vUv = uv; gl_Position = vec4(position.xy, 0.0, 1.0); }',
    fragmentShader: 'uniform sampler2D linear; varying vec2 vUv; void main() { gl_FragColor = vec4(texture2D(linear, vUv).rgb, 1.0);\n#include <tonemapping_fragment>\n#include <colorspace_fragment>\n}',
  }));
  quad.frustumCulled = false;
  renderer.setRenderTarget(null);
  renderer.render(new THREE.Scene().add(quad), lake.camera);
  const expected = canvasPixels(renderer.domElement);
  triangle.visible = false;
  const inAir = toCanvas();
  quad.geometry.dispose();
  quad.material.dispose();
  linear.dispose();
  lake.dispose();
  renderer.dispose();
  return { canvas, expected, inAir, underwater };
}

/** A WebGL canvas's image, read in the task that drew it, through a 2D canvas: 8-bit RGBA rows top-down. */
function canvasPixels(source: HTMLCanvasElement): number[] {
  const copy = document.createElement('canvas');
  copy.width = source.width;
  copy.height = source.height;
  const context = copy.getContext('2d')!;
  context.drawImage(source, 0, 0);
  return Array.from(context.getImageData(0, 0, source.width, source.height).data);
}

async function lakeWebGPU(forceWebGL: boolean, view: LakeView, look: LakeLook = {}): Promise<number[]> {
  const renderer = new WebGPURenderer({ forceWebGL });
  await renderer.init();
  renderer.setSize(LAKE, LAKE, false);
  const isWebGPU = (renderer.backend as { isWebGPUBackend?: boolean }).isWebGPUBackend === true;
  const target = isWebGPU ? new RenderTarget(LAKE, LAKE) : null;
  if (target) target.texture.colorSpace = THREE.SRGBColorSpace;
  const lake = createGPULake({ time: 2, view, water: look.water ?? {} });
  lookAs(lake, look);
  renderer.setRenderTarget(target);
  renderer.render(lake.scene, lake.camera);
  await new Promise(requestAnimationFrame);
  renderer.render(lake.scene, lake.camera);
  let pixels: number[];
  if (target) {
    pixels = Array.from((await renderer.readRenderTargetPixelsAsync(target, 0, 0, LAKE, LAKE)) as Uint8Array);
  } else {
    const copy = document.createElement('canvas');
    copy.width = copy.height = LAKE;
    const context = copy.getContext('2d')!;
    context.drawImage(renderer.domElement, 0, 0);
    pixels = Array.from(context.getImageData(0, 0, LAKE, LAKE).data);
  }
  lake.dispose();
  target?.dispose();
  renderer.dispose();
  return pixels;
}

/**
 * When the underwater view's triangle is drawn (WebGPU; issue 17): counted by its onBeforeRender
 * over two renders of the absorbing lake, from above, from below, from below without absorption
 * and from below with an override material (a depth or normal pre-pass), and what a raycast
 * through the view meets of it. Above the water it must not be drawn at all, so its pipeline is
 * never built there.
 */
async function underwaterDraws(): Promise<Record<string, unknown>> {
  const renderer = new WebGPURenderer();
  await renderer.init();
  renderer.setSize(32, 32, false);
  const target = new RenderTarget(32, 32);
  const lake = createGPULake({ time: 2, view: 'default', water: { absorption: [0.08, 0.15, 0.3] } });
  const water = lake.water as unknown as InstanceType<typeof GPUWaterSystem>;
  const triangle = water.getObjectByName('ShoalWater.underwater')!;
  let draws = 0;
  const draw = triangle.onBeforeRender.bind(triangle);
  triangle.onBeforeRender = (...args) => {
    draws++;
    draw(...args);
  };
  const frames = (): { draws: number; underwater: boolean } => {
    draws = 0;
    renderer.setRenderTarget(target);
    renderer.render(lake.scene, lake.camera);
    renderer.render(lake.scene, lake.camera);
    return { draws, underwater: water.lastFrame.underwater };
  };
  const above = frames();
  lake.camera.position.set(-8, -1, 8);
  lake.camera.lookAt(-14, -3, 14);
  lake.camera.updateMatrixWorld();
  const below = frames();
  // and unsorted (three then draws in the scene's order): the surface must still come after the view
  const belowPixels = Array.from((await renderer.readRenderTargetPixelsAsync(target, 0, 0, 32, 32)) as Uint8Array);
  renderer.sortObjects = false;
  frames();
  const unsortedPixels = Array.from((await renderer.readRenderTargetPixelsAsync(target, 0, 0, 32, 32)) as Uint8Array);
  renderer.sortObjects = true;
  const override = new THREE.MeshBasicMaterial();
  lake.scene.overrideMaterial = override;
  const overridden = frames();
  lake.scene.overrideMaterial = null;
  water.material.absorption = 0;
  const clear = frames();
  water.material.absorption = [0.08, 0.15, 0.3];
  // a ray through the triangle's own plane, where its corners (water-local, z = 0) would be met,
  // after a frame below the water prepared it
  frames();
  const raycaster = new THREE.Raycaster(water.localToWorld(new THREE.Vector3(0.5, 0.5, 5)), water.localToWorld(new THREE.Vector3(0.5, 0.5, -5)).sub(water.localToWorld(new THREE.Vector3(0.5, 0.5, 5))).normalize());
  const hits = raycaster.intersectObject(lake.scene, true).filter((hit) => hit.object === triangle).length;
  // and the water's bounds: those of its surface alone
  const bounds = new THREE.Box3().setFromObject(water);
  const surfaceBounds = new THREE.Box3().setFromObject(water.getObjectByName('ShoalWater.surface')!);
  lake.dispose();
  override.dispose();
  target.dispose();
  renderer.dispose();
  const unsortedOff = belowPixels.reduce((worst, value, k) => Math.max(worst, Math.abs(value - unsortedPixels[k]!)), 0);
  return { above, below, overridden, clear, hits, unsortedOff, bounds: bounds.equals(surfaceBounds), belowPixels: belowPixels.length };
}

/**
 * The `size` × `size` image drawn, as 8-bit RGBA rows top-down: the target's pixels, or on the
 * fallback the canvas's (through a 2D canvas: a WebGL canvas's own read-back needs its context).
 */
async function readSquare(renderer: WebGPURenderer, target: RenderTarget | null, size: number): Promise<number[]> {
  if (target) return Array.from((await renderer.readRenderTargetPixelsAsync(target, 0, 0, size, size)) as Uint8Array);
  const copy = document.createElement('canvas');
  copy.width = copy.height = size;
  const context = copy.getContext('2d')!;
  context.drawImage(renderer.domElement, 0, 0);
  return Array.from(context.getImageData(0, 0, size, size).data);
}

const RAMP = 96;
const RAMP_HALF = 16;
/**
 * Beer–Lambert absorption (as tests/three/absorption.test.ts draws it for WebGL): flat, still water
 * over a white ramp bed seen straight down (black sky, black water colour), each backend with
 * each refraction; rows top-down. And from below: a white sky seen up through 3 units of water,
 * with and without absorption.
 */
async function absorptionFrames(forceWebGL: boolean) {
  const renderer = new WebGPURenderer({ forceWebGL });
  await renderer.init();
  renderer.setSize(RAMP, RAMP, false);
  const isWebGPU = (renderer.backend as { isWebGPUBackend?: boolean }).isWebGPUBackend === true;
  const read = (target: RenderTarget | null): Promise<number[]> => readSquare(renderer, target, RAMP);
  const draw = async (scene: THREE.Scene, camera: THREE.Camera, w: GPUWaterSystem) => {
    // on the fallback, the canvas (three r187 leaves a target's copy of the opaque pass empty there)
    const target = isWebGPU ? new RenderTarget(RAMP, RAMP) : null;
    if (target) target.texture.colorSpace = THREE.SRGBColorSpace;
    renderer.setRenderTarget(target);
    renderer.render(scene, camera);
    await new Promise(requestAnimationFrame);
    renderer.render(scene, camera);
    const pixels = await read(target);
    const lastFrame = { ...w.lastFrame };
    w.dispose();
    target?.dispose();
    return { pixels, lastFrame };
  };
  const ramps: Record<string, { pixels: number[]; lastFrame: Record<string, unknown> }> = {};
  // counted from a frame of nothing (the renderer's own output target on the fallback is made there)
  const empty = new THREE.Scene();
  const still = new THREE.OrthographicCamera();
  // (into a target of its own on WebGPU, as the frames are: the canvas is never configured there)
  const emptyTarget = isWebGPU ? new RenderTarget(RAMP, RAMP) : null;
  renderer.setRenderTarget(emptyTarget);
  renderer.render(empty, still);
  await new Promise(requestAnimationFrame);
  const memoryBefore = { ...renderer.info.memory };
  // each refraction, and the separate pass at half the view's size (its default)
  // and in perspective, slanted (the depth's perspective division), as ABSORPTION_VIEW has it
  // and at half size with the bed rising out of the water at x = −8 (the shore: texels that hold nothing)
  for (const [key, refraction, resolutionScale] of [['reuse', 'reuse', 1], ['separate', 'separate', 1], ['separate half', 'separate', 0.5], ['separate half shore', 'separate', 0.5], ['reuse perspective', 'reuse', 1], ['separate perspective', 'separate', 1], ['reuse tinted perspective', 'reuse', 1], ['separate tinted perspective', 'separate', 1]] as const) {
    const scene = new THREE.Scene();
    scene.background = new THREE.Color(0x000000);
    const bed = new THREE.Mesh(new THREE.PlaneGeometry(40, 40).rotateX(-Math.PI / 2), new THREE.MeshBasicMaterial({ color: 0xffffff }));
    bed.geometry.rotateZ(-Math.atan(0.25));
    bed.position.set(0, key.endsWith('shore') ? -2 : -(0.2 + 0.25 * 20), 0); // 0.2 deep at x = −20 (the shore's: 0 at x = −8), 0.25 deeper a unit
    // tinted: the water's own colour scattered in (ABSORPTION_TINT) and a constant opacity on top of the path's
    const tint = key.includes('tinted') ? ABSORPTION_TINT : { waterColor: 0x000000, waterOpacity: 0 };
    const w = new GPUWaterSystem({ size: 40, resolutionScale, rippleStrength: 0, normalStrength: 0, specularStrength: 0, ...tint, fresnel: 'exact', refraction, absorption: [0.1, 0.3, 0.6] });
    // something above the water, away from the rows compared: the mirror draws this frame too
    const above = new THREE.Mesh(new THREE.BoxGeometry(2, 2, 2), new THREE.MeshBasicMaterial({ color: 0xff0000 }));
    above.position.set(0, 2, -12);
    scene.add(bed, w, above);
    let camera: THREE.Camera;
    if (key.endsWith('perspective')) {
      const { fov, near, far, position, target } = ABSORPTION_VIEW;
      const slanted = new THREE.PerspectiveCamera(fov, 1, near, far);
      slanted.position.set(...position);
      slanted.lookAt(...target);
      camera = slanted;
    } else {
      const straightDown = new THREE.OrthographicCamera(-RAMP_HALF, RAMP_HALF, RAMP_HALF, -RAMP_HALF, 0.1, 100);
      straightDown.position.set(0, 30, 0);
      straightDown.up.set(0, 0, -1);
      straightDown.lookAt(0, 0, 0);
      camera = straightDown;
    }
    camera.updateMatrixWorld();
    ramps[key] = await draw(scene, camera, w);
    bed.geometry.dispose();
    bed.material.dispose();
    above.geometry.dispose();
    above.material.dispose();
  }
  const below: Record<string, { pixels: number[]; lastFrame: Record<string, unknown> }> = {};
  // straight up through an orthographic camera (every ray 3 units of water), and through a
  // perspective one (each ray its own slant path to the surface, BELOW_FOV wide)
  for (const perspective of [false, true]) {
    for (const absorption of [0, [0.1, 0.3, 0.6]] as const) {
      const scene = new THREE.Scene();
      scene.background = new THREE.Color(0xffffff);
      const w = new GPUWaterSystem({ size: 40, rippleStrength: 0, normalStrength: 0, specularStrength: 0, waterColor: 0x000000, waterOpacity: 0, fresnel: 'exact', absorption: absorption as never });
      scene.add(w);
      const camera = perspective ? new THREE.PerspectiveCamera(BELOW_FOV, 1, 0.1, 100) : new THREE.OrthographicCamera(-RAMP_HALF, RAMP_HALF, RAMP_HALF, -RAMP_HALF, 0.1, 100);
      camera.position.set(0, -3, 0);
      camera.up.set(0, 0, 1);
      camera.lookAt(0, 0, 0);
      camera.updateMatrixWorld();
      below[`${absorption === 0 ? 'clear' : 'absorbed'}${perspective ? ' perspective' : ''}`] = await draw(scene, camera, w);
    }
  }
  // looking up at a slant with nothing under the water: no mirror is drawn (skipEmptyPasses), and
  // past the critical angle the surface mirrors deep water, as the mirror drawn anyway shows it
  for (const skipEmptyPasses of [true, false]) {
    const scene = new THREE.Scene();
    scene.background = new THREE.Color(0xffffff);
    const w = new GPUWaterSystem({ size: 40, rippleStrength: 0, normalStrength: 0, specularStrength: 0, waterColor: 0x000000, waterOpacity: 0, fresnel: 'exact', absorption: [0.1, 0.3, 0.6], skipEmptyPasses });
    scene.add(w);
    const camera = new THREE.PerspectiveCamera(BELOW_FOV, 1, 0.1, 100);
    const up = (BELOW_SLANT.elevation * Math.PI) / 180;
    camera.position.set(0, -BELOW_SLANT.depth, 0);
    camera.lookAt(0, -BELOW_SLANT.depth + Math.sin(up), -Math.cos(up));
    camera.updateMatrixWorld();
    below[skipEmptyPasses ? 'absorbed slanted' : 'absorbed slanted drawn'] = await draw(scene, camera, w);
  }
  renderer.setRenderTarget(emptyTarget);
  renderer.render(empty, still);
  await new Promise(requestAnimationFrame);
  const memoryAfter = { ...renderer.info.memory };
  emptyTarget?.dispose();
  renderer.dispose();
  return { backend: isWebGPU ? 'WebGPU' : 'WebGL2 fallback', ramps, below, memoryBefore, memoryAfter };
}

const SHORE = 96;
/**
 * The shore scene drawn by WebGPURenderer on one backend: bare (no water), the water without the
 * shoreline, with it (width 0.6), and with foam, at 10 and 40 units, each refraction (and from 40,
 * 160 and 320 units the separate pass at half size, and from 160 and 320 every refraction, without
 * the foam);
 * rows top-down, sRGB 8-bit.
 */
async function shorelineFrames(forceWebGL: boolean) {
  const renderer = new WebGPURenderer({ forceWebGL });
  await renderer.init();
  renderer.setSize(SHORE, SHORE, false);
  const isWebGPU = (renderer.backend as { isWebGPUBackend?: boolean }).isWebGPUBackend === true;
  const target = isWebGPU ? new RenderTarget(SHORE, SHORE) : null;
  if (target) target.texture.colorSpace = THREE.SRGBColorSpace;
  const read = (): Promise<number[]> => readSquare(renderer, target, SHORE);
  const frames: Record<string, { pixels: number[]; lastFrame: Record<string, unknown> | null }> = {};
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x8fa6bf);
  // tessellated, as a user's terrain is (two 400-unit triangles, clipped at the near plane, came
  // out of the opaque pass 0.04 off in water depth at 10 units on SwiftShader)
  const bed = new THREE.Mesh(new THREE.PlaneGeometry(400, 400, 100, 100).rotateX(-Math.PI / 2).rotateZ(Math.atan(SHORE_SLOPE)), new THREE.MeshBasicMaterial({ color: 0x7a6040 }));
  scene.add(bed);
  // each refraction from 10, 40, 160 and 320 units, hard and soft (bare and foamy up to 40), and a
  // separate pass at half the view's size, whose texels at the shore hold nothing, from 40 up; one
  // water for each refraction and look, seen from each distance in turn (building a water is most
  // of a frame's time here)
  const looks: Array<[string, Record<string, unknown> | null]> = [['bare', null], ['hard', {}], ['soft', { shorelineWidth: 0.6 }], ['foam', { shorelineWidth: 0.6, shoreFoam: 0.8 }]];
  for (const [kind, resolutionScale] of [['separate', 1], ['reuse', 1], ['separate half', 0.5]] as const) {
    const refraction = kind === 'reuse' ? 'reuse' : 'separate';
    for (const [name, options] of resolutionScale < 1 ? looks.slice(1, 3) : looks) {
      if (kind === 'reuse' && options === null) continue; // (the bare bed is the same for every kind)
      const w = options ? new GPUWaterSystem({ size: 400, resolutionScale, refraction, normalStrength: 0, rippleStrength: 0, specularStrength: 0, ...options }) : null;
      if (w) scene.add(w);
      for (const distance of [10, 40, 160, 320]) {
        if (resolutionScale < 1 && distance < 40) continue;
        if ((options === null || name === 'foam') && distance > 40) continue;
        const camera = shoreCamera(distance);
        renderer.setRenderTarget(target);
        renderer.render(scene, camera);
        await new Promise(requestAnimationFrame);
        renderer.render(scene, camera);
        const frame = { pixels: await read(), lastFrame: w ? { ...w.lastFrame } : null };
        frames[`${distance} ${kind} ${name}`] = frame;
        if (options === null) frames[`${distance} reuse ${name}`] = frame;
      }
      w?.dispose();
    }
  }
  // and a fresh water at 320 units, its first frames there (the others were drawn nearer first)
  {
    const w = new GPUWaterSystem({ size: 400, resolutionScale: 0.5, refraction: 'separate', normalStrength: 0, rippleStrength: 0, specularStrength: 0, shorelineWidth: 0.6 });
    scene.add(w);
    const camera = shoreCamera(320);
    renderer.setRenderTarget(target);
    renderer.render(scene, camera);
    await new Promise(requestAnimationFrame);
    renderer.render(scene, camera);
    frames['320 separate half soft, fresh'] = { pixels: await read(), lastFrame: { ...w.lastFrame } };
    w.dispose();
  }
  bed.geometry.dispose();
  bed.material.dispose();
  target?.dispose();
  renderer.dispose();
  return { backend: isWebGPU ? 'WebGPU' : 'WebGL2 fallback', frames };
}

const BAD_OPTIONS: Array<Record<string, unknown>> = [
  { size: -1 }, { size: 'big' }, { level: Number.NaN }, { resolutionScale: 2 }, { rippleStrength: 0.5 }, { ior: 0.5 }, { waterOpacity: 1.5 },
  { fresnel: 'wrong' }, { octaves: 7 }, { waterColor: 'not a colour' }, { sunDirection: [0, 0, 0] }, { shininess: 0 }, { unknownOption: 1 },
  { quality: 'best' }, { errorBudget: -1 }, { refraction: 'none' }, { reflectionLayers: 3 },
];
/** The WebGPU path's own option, with what it accepts. */
const BAD_WEBGPU_OPTIONS: Array<Record<string, unknown>> = [{ reflectionPass: 'cubemap' }, { reflectionPass: 1 }];

function errorOf(make: () => unknown): string {
  try {
    make();
    return 'no error';
  } catch (error) {
    return `${(error as Error).name}: ${(error as Error).message}`;
  }
}

async function run() {
  // each group's seconds on the page, for whoever sizes its wait (SHOAL_PAGE_TIMINGS=1 prints them)
  const timings: Array<[string, number]> = [];
  const timed = async <T>(name: string, group: () => T | Promise<T>): Promise<T> => {
    const start = performance.now();
    const value = await group();
    timings.push([name, Math.round((performance.now() - start) / 100) / 10]);
    return value;
  };
  const frames = await timed('frames', async () => {
    const drawn = [];
    for (const refraction of ['reuse', 'separate'] as const) drawn.push(drawWebGL(refraction), await drawWebGPU(false, refraction), await drawWebGPU(true, refraction));
    // and with three's reflector() drawing the reflection
    for (const refraction of ['reuse', 'separate'] as const) drawn.push(await drawWebGPU(false, refraction, 'reflector'), await drawWebGPU(true, refraction, 'reflector'));
    return drawn;
  });
  const mirror = await timed('mirror', async () => [await mirrorPass(false), await mirrorPass(true)]);
  // the reflection found on screen, by the WebGL water and the WebGPU one on each backend
  const screenSpaceFrames = await timed('screenSpaceFrames', async () => [drawWebGL('reuse', screenSpace), await drawWebGPU(false, 'reuse', 'mirror', screenSpace), await drawWebGPU(true, 'reuse', 'mirror', screenSpace)]);
  // the ripples' offset strong: the WebGL water, then the WebGPU one on each backend ('separate' on the fallback, which cannot copy a target)
  const rippledFrames = await timed('rippledFrames', async () => [drawWebGL('reuse', rippled), drawWebGL('separate', rippled), await drawWebGPU(false, 'reuse', 'mirror', rippled), await drawWebGPU(true, 'separate', 'mirror', rippled)]);
  const errors = BAD_OPTIONS.map((options) => ({ options: JSON.stringify(options), webgl: errorOf(() => new GLWaterSystem(options)), webgpu: errorOf(() => new GPUWaterSystem(options)) }));
  const onChange = await timed('onChange', async () => ({ mirror: await onChangeFrames('mirror'), reflector: await onChangeFrames('reflector') }));
  const onChangeCopied = await timed('onChangeCopies', async () => ({ reuse: await onChangeCopies({}), absorbing: await onChangeCopies({ absorption: [0.3, 0.1, 0.05] }) }));
  const policy = await timed('policy', policyAndLife);
  const unsupported = [{ clipMode: 'clipPlane' }].map((options) => errorOf(() => new GPUWaterSystem(options as never)));
  const webgpuOnly = BAD_WEBGPU_OPTIONS.map((options) => ({ options: JSON.stringify(options), webgl: errorOf(() => new GLWaterSystem(options)), webgpu: errorOf(() => new GPUWaterSystem(options as never)) }));
  const setterErrors = [errorOf(() => { new GPUWaterSystem().clipBias = -1; })];
  const splitScreens = await timed('splitScreens', async () => {
    const drawn = [];
    for (const forceWebGL of [false, true]) {
      drawn.push(await splitScreen(forceWebGL, rippled, 'reuse'), await splitScreen(forceWebGL, rippled, 'separate'), await splitScreen(forceWebGL, screenSpace, 'reuse'), await splitScreen(forceWebGL, rippled, 'reuse', 'reflector'));
    }
    return drawn;
  });
  const lakeLives = await timed('lakeLives', async () => [await lakeLife(false), await lakeLife(true)]);
  const absorption = await timed('absorption', async () => [await absorptionFrames(false), await absorptionFrames(true)]);
  const shorelines = await timed('shorelines', async () => [await shorelineFrames(false), await shorelineFrames(true)]);
  const gridFrames = await timed('gridFrames', async () => [await gridStandIns(false), await gridStandIns(true)]);
  const wrongRenderer = await timed('wrongRenderer', wrongRenderers);
  const cameras = await timed('cameras', async () => {
    const drawn = [];
    for (const forceWebGL of [false, true]) for (const refraction of ['reuse', 'separate'] as const) drawn.push(await manyCameras(forceWebGL, refraction));
    return drawn;
  });
  const lakes: Record<string, { webgl: number[]; webgpu: number[]; fallback: number[]; inAir?: number[] }> = {};
  /** The lake in `view` with `look`, drawn by the WebGL water, the WebGPU one and its fallback. */
  const lakeOn = async (view: LakeView, look?: LakeLook) => ({ webgl: lakeWebGL(view, look), webgpu: await lakeWebGPU(false, view, look), fallback: await lakeWebGPU(true, view, look) });
  // and the default view with the terrain stretched unevenly (its normals through the normal matrix)
  lakes.stretched = await timed('stretched', () => lakeOn('default', { stretched: true }));
  // and the clear lake's absorption (perspective, the opaque copy's depth, the mirror drawing too)
  lakes.absorbing = await timed('absorbing', () => lakeOn('default', { water: { absorption: [0.45, 0.12, 0.07], waterOpacity: 0 } }));
  // under the water looking down the bank, absorbing: the bed seen directly through the water (the underwater view)
  const absorbingBelow = { water: { absorption: [0.08, 0.15, 0.3] }, camera: { position: [-8, -1, 8] as [number, number, number], target: [-14, -3, 14] as [number, number, number] } };
  lakes.absorbingBelow = await timed('absorbingBelow', async () => ({ ...(await lakeOn('underwater', absorbingBelow)), inAir: lakeWebGL('underwater', { camera: absorbingBelow.camera }) }));
  // caustics on the bed (issue 17), the water hidden so the bed is seen directly; and that bed
  // without them, to show what they change
  const caustics = { caustics: 1, water: { normalStrength: 0.48 } };
  lakes.caustics = await timed('caustics', () => lakeOn('topDown', caustics));
  const evenBed = lakeWebGL('topDown', { ...caustics, caustics: 0 });
  lakes.causticsMoved = await timed('causticsMoved', () => lakeOn('topDown', { ...caustics, movedWater: true, light: true }));
  await timed('lakeViews', async () => {
    for (const view of ['default', 'grazing', 'topDown', 'underwater'] as const) lakes[view] = await lakeOn(view);
  });
  const screenSpaceBelowFrames = await timed('screenSpaceBelow', screenSpaceBelow);
  const terrain = await timed('terrain', async () => [await terrainHeights(false), await terrainHeights(true)]);
  const terrainProxyFrames = await timed('terrainProxy', terrainProxy);
  const terrainOrthographicFrames = await timed('terrainOrthographic', terrainOrthographic);
  const terrainShadowFrames = await timed('terrainShadows', terrainShadows);
  const severalWaterFrames = await timed('severalWaters', severalWaters);
  const sameFrame = await timed('sameFrame', sameFrameAndHeights);
  const reuseFallbackFrames = await timed('reuseFallbacks', reuseFallbacks);
  const underwaterDrawCounts = await timed('underwaterDraws', underwaterDraws);
  const underwaterCanvases = await timed('underwaterCanvases', () => ({ aces: underwaterCanvas(THREE.ACESFilmicToneMapping), none: underwaterCanvas(THREE.NoToneMapping) }));
  return { size: SIZE, lakeSize: LAKE, evenBed, frames, errors, unsupported, webgpuOnly, setterErrors, lakes, onChange, onChangeCopies: onChangeCopied, policy, mirror, rippledFrames, screenSpaceFrames, screenSpaceBelow: screenSpaceBelowFrames, terrain, terrainProxy: terrainProxyFrames, terrainOrthographic: terrainOrthographicFrames, terrainShadows: terrainShadowFrames, severalWaters: severalWaterFrames, sameFrame, setters: setterChecks(), reuseFallbacks: reuseFallbackFrames, underwaterDraws: underwaterDrawCounts, underwaterCanvases, splitScreens, cameras, lakeLives, wrongRenderer, absorption, shorelines, gridFrames, timings };
}

run().then(
  (result) => Object.assign(window, { shoalWebGPUWater: result }),
  (error: Error) => Object.assign(window, { shoalWebGPUWater: { error: `${error.message}\n${error.stack}` } }),
);
