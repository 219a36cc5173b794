// The benchmark's browser side: the same scenes as in node, timed in Chromium with CPU time per
// frame and, where EXT_disjoint_timer_query_webgl2 exists, GPU time; images returned as PNG data
// URLs for the node side to compare with the reference.
import { WebGLRenderer } from 'three';
import { build, configurations } from '../src/scenes';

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

async function run(options: RunOptions) {
  const canvas = document.createElement('canvas');
  document.body.append(canvas);
  const renderer = new WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  renderer.setSize(options.size, options.size, false);
  const gl = renderer.getContext() as WebGL2RenderingContext;
  const timer = gl.getExtension('EXT_disjoint_timer_query_webgl2') as { TIME_ELAPSED_EXT: number; GPU_DISJOINT_EXT: number } | null;
  const debug = gl.getExtension('WEBGL_debug_renderer_info');
  const built = configurations(options.quick).map((config) => build(config, 1, options.time));
  const cpu = built.map(() => [] as number[]);
  const gpu = built.map(() => [] as number[]);
  const pending: Array<{ index: number; query: WebGLQuery }> = [];
  const pixel = new Uint8Array(4);
  for (let round = 0; round < options.warmup + options.rounds; round++) {
    built.forEach((b, index) => {
      const query = timer ? gl.createQuery() : null;
      if (timer && query) gl.beginQuery(timer.TIME_ELAPSED_EXT, query);
      const start = performance.now();
      renderer.render(b.lake.scene, b.lake.camera);
      if (timer && query) gl.endQuery(timer.TIME_ELAPSED_EXT);
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel); // wait for the frame
      if (round >= options.warmup) {
        cpu[index]!.push(performance.now() - start);
        if (query) pending.push({ index, query });
      } else if (query) gl.deleteQuery(query);
    });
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
  const results = built.map((b, index) => {
    renderer.render(b.lake.scene, b.lake.camera);
    return { name: b.config.name, cpuMedianMs: median(cpu[index]!), gpuMedianMs: median(gpu[index]!), png: canvas.toDataURL('image/png') };
  });
  for (const b of built) {
    b.peer?.dispose();
    b.lake.dispose();
  }
  return {
    renderer: debug ? String(gl.getParameter(debug.UNMASKED_RENDERER_WEBGL)) : String(gl.getParameter(gl.RENDERER)),
    vendor: debug ? String(gl.getParameter(debug.UNMASKED_VENDOR_WEBGL)) : String(gl.getParameter(gl.VENDOR)),
    timerQueries: timer !== null,
    userAgent: navigator.userAgent,
    results,
  };
}

Object.assign(window, { runShoalBench: run });
