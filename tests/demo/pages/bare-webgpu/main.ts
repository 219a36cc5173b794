// three's WebGPURenderer alone, drawing one box on a canvas, with none of Shoal: what the browser
// itself says (its console) when a WebGPU canvas is presented, for tests/demo/webgpu.test.ts.
import { BoxGeometry, Mesh, MeshBasicMaterial, PerspectiveCamera, Scene, WebGPURenderer } from 'three/webgpu';

const renderer = new WebGPURenderer({ canvas: document.getElementById('view') as HTMLCanvasElement, antialias: true });
const scene = new Scene();
scene.add(new Mesh(new BoxGeometry(), new MeshBasicMaterial({ color: 0xff2020 })));
const camera = new PerspectiveCamera(50, 4 / 3, 0.1, 10);
camera.position.z = 3;
let frames = 0;
void renderer.init().then(() =>
  renderer.setAnimationLoop(() => {
    renderer.render(scene, camera);
    frames++;
    Object.assign(window, { bareFrames: frames });
  }),
);
