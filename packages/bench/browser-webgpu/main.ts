// The benchmark's WebGPU side: the paper's lake drawn by WebGPURenderer on its WebGPU backend —
// without water (the floor), with @shoal/three/webgpu's water, and with three's own TSL waters
// (WaterMesh, Water2Mesh) in its place — timed in interleaved rounds with CPU time per frame
// (each frame waited for) and the last render pass's GPU time from timestamp queries; images returned as PNG data URLs
// for the node side to score against the reference.
import { RenderTarget, SRGBColorSpace, Vector2, Vector3, WebGPURenderer, PlaneGeometry, type Camera, type Object3D, type Scene } from 'three/webgpu';
import { WaterMesh } from 'three/examples/jsm/objects/WaterMesh.js';
import { WaterMesh as Water2Mesh } from 'three/examples/jsm/objects/Water2Mesh.js';
import { createLakeScene, WaterSystem, type WebGPUWaterSystemOptions } from '@shoal/three/webgpu';
import { proceduralNormalMap } from '../src/peers';
import { USER_SCENE_SIZE, userSceneContents } from '../src/userScene';
import { roundOrder } from '../src/roundOrder';

interface RunOptions { size: number; rounds: number; warmup: number; time: number }

const median = (values: number[]): number | null => {
  if (values.length === 0) return null;
  const sorted = [...values].sort((a, b) => a - b);
  const mid = sorted.length >> 1;
  return sorted.length % 2 ? sorted[mid]! : (sorted[mid - 1]! + sorted[mid]!) / 2;
};

/** three's TSL waters as their examples set them up, laid flat: WaterMesh or Water2Mesh, `size` on a side. */
function createPeer(kind: 'WaterMesh' | 'Water2Mesh', size: number, sunDirection: Vector3) {
  const textures: Array<{ dispose(): void }> = [];
  let object: Object3D & { dispose?(): void };
  if (kind === 'WaterMesh') {
    const normals = proceduralNormalMap(3);
    textures.push(normals);
    object = new WaterMesh(new PlaneGeometry(size, size), { waterNormals: normals, sunDirection: sunDirection.clone(), sunColor: 0xffffff, waterColor: 0x001e0f, distortionScale: 3.7, resolutionScale: 0.5 });
  } else {
    const [n0, n1] = [proceduralNormalMap(1), proceduralNormalMap(2)];
    textures.push(n0, n1);
    object = new Water2Mesh(new PlaneGeometry(size, size), { color: 0xffffff, scale: 4, flowDirection: new Vector2(1, 1), normalMap0: n0, normalMap1: n1 });
  }
  object.rotation.x = -Math.PI / 2;
  return {
    object,
    dispose() {
      object.removeFromParent();
      (object as { geometry?: { dispose(): void } }).geometry?.dispose();
      for (const t of textures) t.dispose();
    },
  };
}

/** Each configuration: the lake, and what stands in for its water (nothing, Shoal's, or a peer). */
function configurations(time: number) {
  const lake = (stand: 'none' | 'shoal' | 'shoal reflector' | 'shoal screen space' | 'shoal caustics' | 'WaterMesh' | 'Water2Mesh') => {
    const water = stand === 'shoal reflector' ? { reflectionPass: 'reflector' as const } : stand === 'shoal screen space' ? { reflectionMethod: 'screenSpace' as const } : {};
    const built = createLakeScene({ time, water });
    if (stand === 'shoal caustics') built.terrain.setCaustics(built.water, 1);
    const peer = stand === 'WaterMesh' || stand === 'Water2Mesh' ? createPeer(stand, built.terrain.size, built.sky.environment.sunDirection) : null;
    if (!stand.startsWith('shoal')) built.water.visible = false;
    if (peer) built.scene.add(peer.object);
    return {
      ...built,
      dispose() {
        built.dispose();
        peer?.dispose();
      },
    };
  };
  return [
    { name: 'floor (no water)', kind: 'floor', build: () => lake('none') },
    { name: 'Shoal (WebGPU)', kind: 'shoal', build: () => lake('shoal') },
    // the same water with three's reflector() node drawing its reflection instead of Shoal's own mirror
    { name: "Shoal (WebGPU), three's reflector()", kind: 'shoal', build: () => lake('shoal reflector') },
    { name: 'Shoal (WebGPU), screen-space reflection', kind: 'shoal', build: () => lake('shoal screen space') },
    // caustics on the lake bed (issue 17), what they cost here
    { name: 'Shoal (WebGPU), caustics', kind: 'shoal', build: () => lake('shoal caustics') },
    { name: 'three WaterMesh', kind: 'peer', build: () => lake('WaterMesh') },
    { name: 'three Water2Mesh', kind: 'peer', build: () => lake('Water2Mesh') },
  ] as const;
}

/** What is timed: a scene and camera, moved to step `k` of its path before each frame. */
interface Timed { scene: Scene; camera: Camera; place?(k: number): void }

/** A WebGPURenderer drawing into an sRGB target of `size`², with what identifies the adapter. */
async function setUp(size: number) {
  const renderer = new WebGPURenderer({ antialias: false, trackTimestamp: true });
  await renderer.init();
  renderer.setPixelRatio(1);
  renderer.setSize(size, size, false);
  const isWebGPU = (renderer.backend as { isWebGPUBackend?: boolean }).isWebGPUBackend === true;
  const info = isWebGPU ? (await navigator.gpu.requestAdapter())?.info : undefined;
  const target = new RenderTarget(size, size);
  target.texture.colorSpace = SRGBColorSpace;
  renderer.setRenderTarget(target);
  const describe = (timerQueries: boolean) => ({
    renderer: isWebGPU ? `WebGPU: ${info ? [info.vendor, info.architecture, info.device, info.description].filter(Boolean).join(' ') : 'adapter'}` : 'WebGPURenderer fell back to WebGL2 (no WebGPU here)',
    vendor: info?.vendor ?? '',
    timerQueries,
    userAgent: navigator.userAgent,
  });
  return { renderer, target, describe, dispose: () => { target.dispose(); renderer.dispose(); } };
}

/** Interleaved rounds, one frame of each configuration per round: CPU time (each frame waited for) and the last pass's GPU time. */
async function timeFrames(setup: Awaited<ReturnType<typeof setUp>>, built: Timed[], rounds: number, warmup: number) {
  const { renderer, target } = setup;
  const cpu = built.map(() => [] as number[]);
  const gpu = built.map(() => [] as number[]);
  for (let round = 0; round < warmup + rounds; round++) {
    // each round in its own order, as the headless-gl sweep (../src/roundOrder.ts)
    for (const index of roundOrder(built.length, round)) {
      const b = built[index]!;
      b.place?.(round);
      // each frame its own animation frame, as an app draws: three's reflector() draws once per animation frame
      await new Promise(requestAnimationFrame);
      const start = performance.now();
      renderer.render(b.scene, b.camera);
      await renderer.readRenderTargetPixelsAsync(target, 0, 0, 1, 1);
      const ms = performance.now() - start;
      // three r187 returns the time of the frame's last render pass only (a copy of the opaque pass
      // ends one): not the frame; CPU time (each frame waited for) is the whole
      const gpuMs = await renderer.resolveTimestampsAsync('render');
      if (round >= warmup) {
        cpu[index]!.push(ms);
        if (typeof gpuMs === 'number' && gpuMs > 0) gpu[index]!.push(gpuMs);
      }
    }
  }
  return {
    times: built.map((_, index) => ({ cpuMedianMs: median(cpu[index]!)!, gpuMedianMs: median(gpu[index]!) })),
    timerQueries: gpu.some((g) => g.length > 0),
  };
}

/** The frame drawn now, as a PNG data URL. */
async function capture(setup: Awaited<ReturnType<typeof setUp>>, size: number, b: Timed): Promise<string> {
  setup.renderer.render(b.scene, b.camera);
  const pixels = (await setup.renderer.readRenderTargetPixelsAsync(setup.target, 0, 0, size, size)) as Uint8Array;
  const canvas = document.createElement('canvas');
  canvas.width = canvas.height = size;
  canvas.getContext('2d')!.putImageData(new ImageData(new Uint8ClampedArray(pixels), size, size), 0, 0);
  return canvas.toDataURL('image/png');
}

const sourceOf = (water: WaterSystem | null) => (water ? (water.lastFrame.screenSpaceReflection ? 'screen space' : 'planar pass') : null);

async function runShoalWebGPUBench(options: RunOptions) {
  const setup = await setUp(options.size);
  const built = configurations(options.time).map((c) => ({ config: c, lake: c.build() }));
  try {
    const { times, timerQueries } = await timeFrames(setup, built.map((b) => b.lake), options.rounds, options.warmup);
    const results = [];
    for (const [index, { config, lake }] of built.entries()) {
      const png = await capture(setup, options.size, lake);
      results.push({ name: config.name, kind: config.kind, ...times[index]!, reflectionSource: config.kind === 'shoal' ? sourceOf(lake.water) : null, png });
    }
    return { ...setup.describe(timerQueries), results };
  } finally {
    for (const { lake } of built) lake.dispose();
    setup.dispose();
  }
}

/**
 * The user-like scene (../src/userScene.ts: three's standard materials, a high-polygon terrain
 * crossing the water, instanced trees, a moving camera) on WebGPURenderer: without water, with
 * Shoal's WebGPU water three ways, and with three's WaterMesh and Water2Mesh; and a still camera.
 */
function userConfigurations(time: number) {
  const user = (stand: 'none' | 'WaterMesh' | 'Water2Mesh' | WebGPUWaterSystemOptions, still = false) => {
    const contents = userSceneContents(1);
    const water = typeof stand === 'object' ? new WaterSystem({ size: USER_SCENE_SIZE, ...stand }) : null;
    water?.update(time);
    if (water) contents.scene.add(water);
    const peer = stand === 'WaterMesh' || stand === 'Water2Mesh' ? createPeer(stand, USER_SCENE_SIZE, new Vector3(30, 50, -20).normalize()) : null;
    if (peer) contents.scene.add(peer.object);
    return {
      scene: contents.scene,
      camera: contents.camera,
      water,
      still,
      place: (k: number) => contents.place(k, still),
      dispose() {
        water?.dispose();
        peer?.dispose();
        contents.dispose();
      },
    };
  };
  return [
    { name: 'floor (no water)', build: () => user('none') },
    { name: 'Shoal (WebGPU)', build: () => user({}) },
    { name: 'Shoal (WebGPU), whole grids in the reflection', build: () => user({ reflectionGrids: null }) },
    { name: "Shoal (WebGPU), three's reflector()", build: () => user({ reflectionPass: 'reflector' }) },
    { name: 'Shoal (WebGPU), screen-space reflection', build: () => user({ reflectionMethod: 'screenSpace' }) },
    { name: 'three WaterMesh', build: () => user('WaterMesh') },
    { name: 'three Water2Mesh', build: () => user('Water2Mesh') },
    { name: 'floor, still camera', build: () => user('none', true) },
    { name: "Shoal (WebGPU) 'onChange', still camera", build: () => user({ reflectionUpdate: 'onChange' }, true) },
  ];
}

async function runShoalWebGPUUserBench(options: RunOptions) {
  const setup = await setUp(options.size);
  const built = userConfigurations(options.time).map((c) => ({ name: c.name, user: c.build() }));
  try {
    const { times, timerQueries } = await timeFrames(setup, built.map((b) => b.user), options.rounds, options.warmup);
    const results = [];
    for (const [index, { name, user }] of built.entries()) {
      // one frame at the first timed step: where its reflection came from, and its image
      user.place(options.warmup);
      const png = user.still ? null : await capture(setup, options.size, user);
      results.push({ name, still: user.still, ...times[index]!, reflectionSource: sourceOf(user.water), png });
    }
    return { ...setup.describe(timerQueries), results };
  } finally {
    for (const { user } of built) user.dispose();
    setup.dispose();
  }
}

Object.assign(window, { runShoalWebGPUBench, runShoalWebGPUUserBench });
