// The benchmark's WebGPU side: the paper's lake drawn by WebGPURenderer on its WebGPU backend —
// without water (the floor), with @shoal/three/webgpu's water, and with three's own TSL waters
// (WaterMesh, Water2Mesh) in its place — timed in interleaved rounds with CPU time per frame
// (each frame waited for) and the last render pass's GPU time from timestamp queries; images returned as PNG data URLs
// for the node side to score against the reference.
import { RenderTarget, SRGBColorSpace, Vector2, Vector3, WebGPURenderer, PlaneGeometry, type Object3D } from 'three/webgpu';
import { WaterMesh } from 'three/examples/jsm/objects/WaterMesh.js';
import { WaterMesh as Water2Mesh } from 'three/examples/jsm/objects/Water2Mesh.js';
import { createLakeScene } from '@shoal/three/webgpu';
import { proceduralNormalMap } from '../src/peers';

interface RunOptions { size: number; rounds: number; warmup: number; time: number }

const median = (values: number[]): number | null => {
  if (values.length === 0) return null;
  const sorted = [...values].sort((a, b) => a - b);
  const mid = sorted.length >> 1;
  return sorted.length % 2 ? sorted[mid]! : (sorted[mid - 1]! + sorted[mid]!) / 2;
};

/** Each configuration: the lake, and what stands in for its water (nothing, Shoal's, or a peer). */
function configurations(time: number) {
  const lake = (stand: 'none' | 'shoal' | 'shoal reflector' | 'shoal screen space' | 'WaterMesh' | 'Water2Mesh') => {
    const water = stand === 'shoal reflector' ? { reflectionPass: 'reflector' as const } : stand === 'shoal screen space' ? { reflectionMethod: 'screenSpace' as const } : {};
    const built = createLakeScene({ time, water });
    let peer: (Object3D & { dispose?(): void }) | null = null;
    const textures: Array<{ dispose(): void }> = [];
    if (!stand.startsWith('shoal')) built.water.visible = false;
    if (stand === 'WaterMesh') {
      const normals = proceduralNormalMap(3);
      textures.push(normals);
      peer = new WaterMesh(new PlaneGeometry(built.terrain.size, built.terrain.size), { waterNormals: normals, sunDirection: built.sky.environment.sunDirection.clone(), sunColor: 0xffffff, waterColor: 0x001e0f, distortionScale: 3.7, resolutionScale: 0.5 });
    } else if (stand === 'Water2Mesh') {
      const [n0, n1] = [proceduralNormalMap(1), proceduralNormalMap(2)];
      textures.push(n0, n1);
      peer = new Water2Mesh(new PlaneGeometry(built.terrain.size, built.terrain.size), { color: 0xffffff, scale: 4, flowDirection: new Vector2(1, 1), normalMap0: n0, normalMap1: n1 });
    }
    if (peer) {
      peer.rotation.x = -Math.PI / 2;
      built.scene.add(peer);
    }
    return {
      ...built,
      dispose() {
        built.dispose();
        peer?.removeFromParent();
        for (const t of textures) t.dispose();
      },
    };
  };
  return [
    { name: 'floor (no water)', kind: 'floor', build: () => lake('none') },
    { name: 'Shoal (WebGPU)', kind: 'shoal', build: () => lake('shoal') },
    // the same water with three's reflector() node drawing its reflection instead of Shoal's own mirror
    { name: "Shoal (WebGPU), three's reflector()", kind: 'shoal', build: () => lake('shoal reflector') },
    { name: 'Shoal (WebGPU), screen-space reflection', kind: 'shoal', build: () => lake('shoal screen space') },
    { name: 'three WaterMesh', kind: 'peer', build: () => lake('WaterMesh') },
    { name: 'three Water2Mesh', kind: 'peer', build: () => lake('Water2Mesh') },
  ] as const;
}

async function runShoalWebGPUBench(options: RunOptions) {
  const renderer = new WebGPURenderer({ antialias: false, trackTimestamp: true });
  await renderer.init();
  renderer.setPixelRatio(1);
  renderer.setSize(options.size, options.size, false);
  const isWebGPU = (renderer.backend as { isWebGPUBackend?: boolean }).isWebGPUBackend === true;
  const adapter = isWebGPU ? await navigator.gpu.requestAdapter() : null;
  const info = adapter?.info;
  const target = new RenderTarget(options.size, options.size);
  target.texture.colorSpace = SRGBColorSpace;
  const built = configurations(options.time).map((c) => ({ config: c, lake: c.build() }));
  const cpu = built.map(() => [] as number[]);
  const gpu = built.map(() => [] as number[]);
  renderer.setRenderTarget(target);
  for (let round = 0; round < options.warmup + options.rounds; round++) {
    for (const [index, { lake }] of built.entries()) {
      // each frame its own animation frame, as an app draws: three's reflector() draws once per animation frame
      await new Promise(requestAnimationFrame);
      const start = performance.now();
      renderer.render(lake.scene, lake.camera);
      await renderer.readRenderTargetPixelsAsync(target, 0, 0, 1, 1);
      const ms = performance.now() - start;
      // three r187 returns the time of the frame's last render pass only (a copy of the opaque pass
      // ends one): not the frame; CPU time (each frame waited for) is the whole
      const gpuMs = await renderer.resolveTimestampsAsync('render');
      if (round >= options.warmup) {
        cpu[index]!.push(ms);
        if (typeof gpuMs === 'number' && gpuMs > 0) gpu[index]!.push(gpuMs);
      }
    }
  }
  const results = [];
  for (const [index, { config, lake }] of built.entries()) {
    renderer.render(lake.scene, lake.camera);
    const pixels = (await renderer.readRenderTargetPixelsAsync(target, 0, 0, options.size, options.size)) as Uint8Array;
    const canvas = document.createElement('canvas');
    canvas.width = canvas.height = options.size;
    canvas.getContext('2d')!.putImageData(new ImageData(new Uint8ClampedArray(pixels), options.size, options.size), 0, 0);
    results.push({ name: config.name, kind: config.kind, cpuMedianMs: median(cpu[index]!)!, gpuMedianMs: median(gpu[index]!), reflectionSource: config.kind === 'shoal' ? (lake.water.lastFrame.screenSpaceReflection ? 'screen space' : 'planar pass') : null, png: canvas.toDataURL('image/png') });
  }
  for (const { lake } of built) lake.dispose();
  target.dispose();
  renderer.dispose();
  return {
    renderer: isWebGPU ? `WebGPU: ${info ? [info.vendor, info.architecture, info.device, info.description].filter(Boolean).join(' ') : 'adapter'}` : 'WebGPURenderer fell back to WebGL2 (no WebGPU here)',
    vendor: info?.vendor ?? '',
    timerQueries: gpu.some((g) => g.length > 0),
    userAgent: navigator.userAgent,
    results,
  };
}

Object.assign(window, { runShoalWebGPUBench });
