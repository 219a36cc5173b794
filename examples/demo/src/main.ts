// The Shoal demo: the paper's lake (Figures 1 and 6) with live controls, on WebGLRenderer or
// WebGPURenderer (the panel's renderer switch; remembered in the URL as ?renderer=webgpu).
import { WebGLRenderer } from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { createLakeScene } from '@shoal/three';
import { createControls, type DemoLake, type DemoRenderer } from './controls';
import { FrameTimer } from './FrameTimer';
import { queryWithRenderer, rendererFromQuery, RENDERERS, type RendererKind } from './rendererChoice';

const canvas = document.getElementById('view') as HTMLCanvasElement;
const stats = document.getElementById('stats') as HTMLDivElement;

/** The renderer and lake for `kind`; the WebGPU modules load only when asked for. */
async function start(kind: RendererKind): Promise<{ renderer: DemoRenderer; lake: DemoLake; timer: FrameTimer; backend: string }> {
  if (kind === 'webgpu') {
    const [{ WebGPURenderer }, webgpu] = await Promise.all([import('three/webgpu'), import('@shoal/three/webgpu')]);
    const renderer = new WebGPURenderer({ canvas, antialias: true });
    await renderer.init();
    const backend = (renderer.backend as { isWebGPUBackend?: boolean }).isWebGPUBackend ? 'WebGPU' : 'WebGL2 fallback';
    return { renderer, lake: webgpu.createLakeScene({ aspect: innerWidth / innerHeight }), timer: new FrameTimer(null), backend };
  }
  const renderer = new WebGLRenderer({ canvas, antialias: true });
  const timer = new FrameTimer(renderer.getContext() as WebGL2RenderingContext);
  // three rebuilds its GPU state when the context comes back; the timer's queries must start over
  canvas.addEventListener('webglcontextlost', () => timer.reset());
  canvas.addEventListener('webglcontextrestored', () => timer.reset());
  return { renderer, lake: createLakeScene({ aspect: innerWidth / innerHeight }), timer, backend: 'WebGL2' };
}

async function main(): Promise<void> {
  const kind = rendererFromQuery(location.search);
  const { renderer, lake, timer, backend } = await start(kind);
  const orbit = new OrbitControls(lake.camera, canvas);
  orbit.target.set(0, -1, 0);
  orbit.maxPolarAngle = Math.PI * 0.495; // stay above the water (the demo's choice, not a limit)
  orbit.update();
  const gui = createControls(lake, renderer);
  // the renderer switch: a new page with the choice in its URL (each renderer builds its own lake)
  const choice = { renderer: RENDERERS[kind] as string };
  gui.add(choice, 'renderer', Object.values(RENDERERS)).name('renderer').onChange((name: string) => {
    const next = (Object.keys(RENDERERS) as RendererKind[]).find((k) => RENDERERS[k] === name)!;
    location.search = queryWithRenderer(location.search, next);
  });

  const resize = (): void => {
    renderer.setPixelRatio(Math.min(devicePixelRatio, 2));
    renderer.setSize(innerWidth, innerHeight, false);
    lake.camera.aspect = innerWidth / innerHeight;
    lake.camera.updateProjectionMatrix();
  };
  addEventListener('resize', resize);
  resize();

  let previous: number | null = null;
  let shownAt = 0;
  void renderer.setAnimationLoop((now: number) => {
    timer.begin(now);
    // clamp: the first frame has no predecessor, and a hidden tab resumes with a long gap
    lake.water.update(previous === null ? 0 : Math.min(Math.max(now - previous, 0) / 1000, 0.1));
    previous = now;
    orbit.update();
    renderer.render(lake.scene, lake.camera);
    timer.end();
    if (now - shownAt > 250) {
      stats.textContent = `${backend} · ${timer.describe()}`;
      shownAt = now;
    }
  });

  // For the browser test and for poking at from the console.
  Object.assign(window, { shoalDemo: { lake, gui, renderer, timer, renderer_kind: kind, backend } });
}

main().catch((error: Error) => {
  stats.textContent = error.message;
  throw error;
});
