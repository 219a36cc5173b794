// The same water scene drawn with and without three's reversed depth buffer (EXT_clip_control),
// into a render target, read back for tests/chromium/reversed-depth.test.ts: a red ball above
// flat water (above the eye: below the horizon only its reflection shows) and a green one below it, with each refraction mode.
import * as THREE from 'three';
import { WaterSystem, type RefractionMode } from '@shoal/three';

const SIZE = 96;

function draw(reversedDepthBuffer: boolean, refraction: RefractionMode) {
  const renderer = new THREE.WebGLRenderer({ reversedDepthBuffer });
  renderer.setSize(SIZE, SIZE, false);
  const target = new THREE.WebGLRenderTarget(SIZE, SIZE);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x6080a0);
  const water = new WaterSystem({ size: 80, refraction, rippleStrength: 0, normalStrength: 0, waterOpacity: 0.2 });
  const above = new THREE.Mesh(new THREE.SphereGeometry(1.5, 32, 16), new THREE.MeshBasicMaterial({ color: 0xff2020 }));
  above.position.set(-3, 4, -10);
  const below = new THREE.Mesh(new THREE.BoxGeometry(3, 3, 3), new THREE.MeshBasicMaterial({ color: 0x20ff20 }));
  below.position.set(4, -2.5, -8);
  // a dark lake bed: what the refraction shows around the green box
  const bed = new THREE.Mesh(new THREE.PlaneGeometry(80, 80).rotateX(-Math.PI / 2), new THREE.MeshBasicMaterial({ color: 0x202020 }));
  bed.position.y = -6;
  scene.add(water, above, below, bed);
  const camera = new THREE.PerspectiveCamera(55, 1, 0.1, 200);
  camera.position.set(0, 1.5, 8);
  camera.lookAt(0, -1, -10);
  camera.updateMatrixWorld();
  renderer.setRenderTarget(target);
  renderer.render(scene, camera);
  renderer.render(scene, camera); // the second frame: every view made
  const pixels = new Uint8Array(SIZE * SIZE * 4);
  renderer.readRenderTargetPixels(target, 0, 0, SIZE, SIZE, pixels);
  const mirrored = new THREE.Vector3(-3, -4, -10).project(camera);
  const result = {
    reversed: (renderer.capabilities as { reversedDepthBuffer?: boolean }).reversedDepthBuffer === true,
    lastFrame: { ...water.lastFrame },
    // rows bottom-up, as GL reads them
    pixels: Array.from(pixels),
    mirroredBox: [(mirrored.x * 0.5 + 0.5) * SIZE, (mirrored.y * 0.5 + 0.5) * SIZE],
  };
  water.dispose();
  target.dispose();
  renderer.dispose();
  return result;
}

const modes: RefractionMode[] = ['reuse', 'separate'];
Object.assign(window, {
  shoalReversedDepth: modes.map((refraction) => ({ refraction, plain: draw(false, refraction), reversed: draw(true, refraction) })),
});
