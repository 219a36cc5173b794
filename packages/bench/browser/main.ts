// The benchmark's browser side: the same scenes as in node, timed in Chromium with CPU time per
// frame and, where EXT_disjoint_timer_query_webgl2 exists, GPU time; images returned as PNG data
// URLs for the node side to compare with the reference.
import { WebGLRenderer, type Camera, type Scene } from 'three';
import { build, configurations } from '../src/scenes';
import { reflectionSourceOf } from '../src/reflectionSource';
import { buildUserScene, userConfigurations } from '../src/userScene';
import { roundOrder } from '../src/roundOrder';

interface RunOptions {
  size: number;
  quick: boolean;
  rounds: number;
  warmup: number;
  time: number;
}

const median = (values: number[]): number | null => {
  if (values.length === 0) return null;
  const sorted = [...values].sort((a, b) => a - b);
  const mid = sorted.length >> 1;
  return sorted.length % 2 ? sorted[mid]! : (sorted[mid - 1]! + sorted[mid]!) / 2;
};

interface Timed {
  scene: Scene;
  camera: Camera;
  /** Moves the camera to step k of its path, if it has one. */
  place?(k: number): void;
}

/** A canvas renderer of the size asked, its context and timer extension, and a description of it. */
function setUp(size: number) {
  const canvas = document.createElement('canvas');
  document.body.append(canvas);
  const renderer = new WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  renderer.setSize(size, size, false);
  const gl = renderer.getContext() as WebGL2RenderingContext;
  const timer = gl.getExtension('EXT_disjoint_timer_query_webgl2') as { TIME_ELAPSED_EXT: number; GPU_DISJOINT_EXT: number } | null;
  const debug = gl.getExtension('WEBGL_debug_renderer_info');
  const describe = () => ({
    renderer: debug ? String(gl.getParameter(debug.UNMASKED_RENDERER_WEBGL)) : String(gl.getParameter(gl.RENDERER)),
    vendor: debug ? String(gl.getParameter(debug.UNMASKED_VENDOR_WEBGL)) : String(gl.getParameter(gl.VENDOR)),
    timerQueries: timer !== null,
    userAgent: navigator.userAgent,
  });
  return { canvas, renderer, gl, timer, describe };
}

/** Interleaved rounds over `items` (each round moves every camera one step): CPU and, where timer queries exist, GPU milliseconds per frame. */
async function timeFrames(setup: ReturnType<typeof setUp>, items: Timed[], rounds: number, warmup: number) {
  const { renderer, gl, timer } = setup;
  const cpu = items.map(() => [] as number[]);
  const gpu = items.map(() => [] as number[]);
  const pending: Array<{ index: number; query: WebGLQuery }> = [];
  const pixel = new Uint8Array(4);
  for (let round = 0; round < warmup + rounds; round++) {
    // each round in its own order, as the headless-gl sweep (../src/roundOrder.ts)
    for (const index of roundOrder(items.length, round)) {
      const item = items[index]!;
      item.place?.(round);
      const query = timer ? gl.createQuery() : null;
      if (timer && query) gl.beginQuery(timer.TIME_ELAPSED_EXT, query);
      const start = performance.now();
      renderer.render(item.scene, item.camera);
      if (timer && query) gl.endQuery(timer.TIME_ELAPSED_EXT);
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel); // wait for the frame
      if (round >= warmup) {
        cpu[index]!.push(performance.now() - start);
        if (query) pending.push({ index, query });
      } else if (query) gl.deleteQuery(query);
    }
  }
  // timer results arrive asynchronously
  for (let tries = 0; tries < 200 && pending.some((p) => !gl.getQueryParameter(p.query, gl.QUERY_RESULT_AVAILABLE)); tries++) {
    await new Promise((done) => requestAnimationFrame(done));
  }
  const disjoint = timer ? (gl.getParameter(timer.GPU_DISJOINT_EXT) as boolean) : true;
  for (const { index, query } of pending) {
    if (!disjoint && gl.getQueryParameter(query, gl.QUERY_RESULT_AVAILABLE)) gpu[index]!.push((gl.getQueryParameter(query, gl.QUERY_RESULT) as number) / 1e6);
    gl.deleteQuery(query);
  }
  return items.map((_, index) => ({ cpuMedianMs: median(cpu[index]!), gpuMedianMs: median(gpu[index]!) }));
}

async function run(options: RunOptions) {
  const setup = setUp(options.size);
  const built = configurations(options.quick).map((config) => build(config, 1, options.time));
  const times = await timeFrames(setup, built.map((b) => ({ scene: b.lake.scene, camera: b.lake.camera })), options.rounds, options.warmup);
  const results = built.map((b, index) => {
    setup.renderer.render(b.lake.scene, b.lake.camera);
    const reflectionSource = b.config.kind === 'shoal' ? reflectionSourceOf(b.lake.water.lastFrame) : null;
    return { name: b.config.name, ...times[index]!, reflectionSource, png: setup.canvas.toDataURL('image/png') };
  });
  for (const b of built) {
    b.peer?.dispose();
    b.lake.dispose();
  }
  setup.renderer.dispose();
  return { ...setup.describe(), results };
}

/** The user-like scene's configurations (../src/userScene.ts), timed the same way. */
async function runUser(options: RunOptions) {
  const setup = setUp(options.size);
  const built = userConfigurations().map((config) => buildUserScene(config, 1, options.time));
  try {
    const times = await timeFrames(setup, built, options.rounds, options.warmup);
    // one frame of each at the first timed step: where its reflection came from, and its image
    const results = built.map((b, index) => {
      b.place(options.warmup);
      setup.renderer.render(b.scene, b.camera);
      const water = b.water?.lastFrame;
      const reflectionSource = water ? reflectionSourceOf(water) : null;
      return { name: b.config.name, still: b.config.still === true, ...times[index]!, reflectionSource, png: b.config.still ? null : setup.canvas.toDataURL('image/png') };
    });
    return { ...setup.describe(), results };
  } finally {
    for (const b of built) b.dispose();
    setup.renderer.dispose();
  }
}

Object.assign(window, { runShoalBench: run, runShoalUserBench: runUser });
