// The Shoal demo: the paper's lake (Figures 1 and 6) with live controls.
import { WebGLRenderer } from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { createLakeScene } from '@shoal/three';
import { createControls } from './controls';
import { FrameTimer } from './FrameTimer';

const canvas = document.getElementById('view') as HTMLCanvasElement;
const stats = document.getElementById('stats') as HTMLDivElement;
const renderer = new WebGLRenderer({ canvas, antialias: true });
const lake = createLakeScene({ aspect: innerWidth / innerHeight });
const orbit = new OrbitControls(lake.camera, canvas);
orbit.target.set(0, -1, 0);
orbit.maxPolarAngle = Math.PI * 0.495; // stay above the water (the demo's choice, not a limit)
orbit.update();
const gui = createControls(lake, renderer);
const timer = new FrameTimer(renderer.getContext() as WebGL2RenderingContext);

function resize(): void {
  renderer.setPixelRatio(Math.min(devicePixelRatio, 2));
  renderer.setSize(innerWidth, innerHeight, false);
  lake.camera.aspect = innerWidth / innerHeight;
  lake.camera.updateProjectionMatrix();
}
addEventListener('resize', resize);
// three rebuilds its GPU state when the context comes back; the timer's queries must start over
canvas.addEventListener('webglcontextlost', () => timer.reset());
canvas.addEventListener('webglcontextrestored', () => timer.reset());
resize();

let previous: number | null = null;
let shownAt = 0;
renderer.setAnimationLoop((now: number) => {
  timer.begin(now);
  // clamp: the first frame has no predecessor, and a hidden tab resumes with a long gap
  lake.water.update(previous === null ? 0 : Math.min(Math.max(now - previous, 0) / 1000, 0.1));
  previous = now;
  orbit.update();
  renderer.render(lake.scene, lake.camera);
  timer.end();
  if (now - shownAt > 250) {
    stats.textContent = timer.describe();
    shownAt = now;
  }
});

// For the browser test and for poking at from the console.
Object.assign(window, { shoalDemo: { lake, gui, renderer, timer } });
