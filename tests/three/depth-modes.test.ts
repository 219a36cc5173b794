// Depth modes: with a logarithmic depth buffer the reflected marker lands where the mirror law puts
// it, also beyond the camera's first far, and the mirror camera follows the real camera's near
// and far every frame (three scales logarithmic depth by the drawing camera's far: with a stale far
// every depth beyond it clamps to 1 and the mirror loses their order); the
// mirror carries the camera's reversed-depth flag (else three rebuilds its projection on first use).
// headless-gl has no EXT_clip_control, so a reversed depth buffer itself cannot be drawn here.
import * as THREE from 'three';
import { createHeadlessRenderer, type HeadlessRenderer, type RGBA8Image } from '@shoal/testkit';
import { WaterSystem } from '@shoal/three';
import { applyObliqueNearPlane, reflectCamera } from '../../packages/three/src/mirrorCamera';

const W = 96;
let kit: HeadlessRenderer;
beforeAll(() => {
  kit = createHeadlessRenderer({ width: W, height: W, renderer: { logarithmicDepthBuffer: true } });
});
afterAll(() => kit.dispose());

const FLAT = { rippleStrength: 0, normalStrength: 0, waterColor: 0x000000 };

/** The centroid of the red pixels below the horizon (the marker stands above the eye: only its reflection is there). */
function reddenedCentroid(image: RGBA8Image, fromRow: number): { x: number; y: number; n: number } {
  let [sx, sy, n] = [0, 0, 0];
  for (let y = fromRow; y < W; y++) {
    for (let x = 0; x < W; x++) {
      const k = (y * W + x) * 4;
      if (image.data[k]! > image.data[k + 1]! + 12 && image.data[k]! > image.data[k + 2]! + 12) {
        sx += x + 0.5;
        sy += y + 0.5;
        n++;
      }
    }
  }
  return { x: sx / n, y: sy / n, n };
}

function pixelOf(camera: THREE.Camera, point: THREE.Vector3): { x: number; y: number } {
  const ndc = point.clone().project(camera);
  return { x: (ndc.x * 0.5 + 0.5) * W, y: (0.5 - ndc.y * 0.5) * W };
}

describe('a logarithmic depth buffer', () => {
  it('puts the reflected marker where the mirror law does, and keeps far objects after the camera’s far grows', () => {
    expect(kit.renderer.capabilities.logarithmicDepthBuffer).toBe(true);
    const water = new WaterSystem({ size: 2000, ...FLAT });
    const marker = new THREE.Mesh(new THREE.SphereGeometry(2, 24, 12), new THREE.MeshBasicMaterial({ color: 0xff2020 }));
    const scene = new THREE.Scene().add(water, marker);
    const camera = new THREE.PerspectiveCamera(50, 1, 0.5, 100);
    camera.position.set(0, 2, 20);
    camera.lookAt(0, 0, -20);
    camera.updateMatrixWorld();
    const frame = (): RGBA8Image => {
      kit.renderer.render(scene, camera);
      return kit.readPixels();
    };
    marker.position.set(2, 7, -20);
    const horizon = Math.ceil(pixelOf(camera, new THREE.Vector3(0, 0, -1e6)).y);
    const near = reddenedCentroid(frame(), horizon);
    const mirrored = pixelOf(camera, new THREE.Vector3(2, -7, -20));
    expect(near.n).toBeGreaterThan(10);
    expect(Math.hypot(near.x - mirrored.x, near.y - mirrored.y)).toBeLessThan(1);
    // the camera now reaches ten times as far, and the marker stands beyond its old far
    camera.far = 1000;
    camera.updateProjectionMatrix();
    marker.position.set(0, 40, -300);
    marker.scale.setScalar(8);
    const far = reddenedCentroid(frame(), horizon);
    const farMirrored = pixelOf(camera, new THREE.Vector3(0, -40, -300));
    expect(far.n).toBeGreaterThan(10);
    expect(Math.hypot(far.x - farMirrored.x, far.y - farMirrored.y)).toBeLessThan(1.5);
    water.dispose();
    marker.geometry.dispose();
    marker.material.dispose();
  });
});

describe('the mirror camera', () => {
  it("takes the camera's near, far and reversed-depth flag with its projection, every time it is placed", () => {
    const camera = new THREE.PerspectiveCamera(50, 1, 0.5, 100);
    const mirror = camera.clone();
    const plane = new THREE.Plane(new THREE.Vector3(0, 1, 0), 0);
    camera.position.set(0, 5, 0);
    camera.near = 0.1;
    camera.far = 5000;
    (camera as unknown as { _reversedDepth: boolean })._reversedDepth = true;
    camera.updateProjectionMatrix();
    camera.updateMatrixWorld();
    reflectCamera(camera, plane, mirror);
    expect([mirror.near, mirror.far]).toEqual([0.1, 5000]);
    expect(mirror.reversedDepth).toBe(camera.reversedDepth); // three r163 has no reversed depth: undefined on both
    expect(mirror.projectionMatrix.equals(camera.projectionMatrix)).toBe(true);
  });
});

describe('logarithmic depth after the camera reaches farther', () => {
  // Two boxes overlap beyond the camera's first far; with a pass view whose far stayed behind,
  // their depths all clamp to 1 and the one drawn last wins. The same frame drawn by a fresh water
  // and a fresh camera that always had the far is the reference.
  function overlapping(y: number): THREE.Mesh[] {
    return [[0xff2020, -300], [0x20ff20, -340]].map(([color, z]) => {
      const box = new THREE.Mesh(new THREE.BoxGeometry(60, 30, 4), new THREE.MeshBasicMaterial({ color }));
      box.position.set(0, y, z!);
      return box;
    });
  }
  it.each([['reflection', 30, 'reuse'], ['separate refraction', -30, 'separate']] as const)('the %s keeps the order of things beyond the old far', (_name, y, refraction) => {
    const boxes = overlapping(y);
    // the near box drawn last, so a lost order shows the far one in front
    boxes[0]!.renderOrder = 0;
    boxes[1]!.renderOrder = 1;
    const image = (water: WaterSystem, camera: THREE.PerspectiveCamera): RGBA8Image => {
      const scene = new THREE.Scene().add(water, ...boxes);
      kit.renderer.render(scene, camera);
      return kit.readPixels();
    };
    const look = (far: number): THREE.PerspectiveCamera => {
      const c = new THREE.PerspectiveCamera(50, 1, 0.5, far);
      c.position.set(0, 3, 20);
      c.lookAt(0, 0, -300);
      c.updateMatrixWorld();
      return c;
    };
    const water = new WaterSystem({ size: 2000, ...FLAT, refraction, waterOpacity: 0 });
    const camera = look(100);
    image(water, camera); // the passes' views are made with far 100
    camera.far = 1000;
    camera.updateProjectionMatrix();
    const grown = image(water, camera);
    const fresh = new WaterSystem({ size: 2000, ...FLAT, refraction, waterOpacity: 0 });
    const reference = image(fresh, look(1000));
    expect(Array.from(grown.data)).toEqual(Array.from(reference.data));
    // and the reference does show the near (red) box in the water, in front of the green one
    let red = 0;
    for (let k = 0; k < W * W; k++) if (reference.data[k * 4]! > reference.data[k * 4 + 1]! + 20 && k > (W * W) / 2) red++;
    expect(red).toBeGreaterThan(20);
    water.dispose();
    fresh.dispose();
    for (const box of boxes) {
      box.geometry.dispose();
      (box.material as THREE.Material).dispose();
    }
  });
});

describe('the oblique near plane', () => {
  // Lengyel 2005 by its defining property, for OpenGL and three's reversed depth: points on the
  // water plane land on the near plane, points on the kept side inside the depth range, points
  // beyond the water outside it; x and y of the projection stay the camera's.
  it.each([false, true])('puts the water plane at the near plane (reversed depth: %s)', (reversed) => {
    const camera = new THREE.PerspectiveCamera(50, 1, 0.5, 200);
    camera.position.set(0, 5, 10);
    camera.lookAt(0, 0, -10);
    camera.updateMatrixWorld();
    if (reversed) {
      // z/w from 1 at near to 0 at far, as three builds it for a reversed depth buffer
      const [n, f] = [camera.near, camera.far];
      const e = camera.projectionMatrix.elements;
      e[10] = n / (f - n);
      e[14] = (f * n) / (f - n);
      camera.projectionMatrixInverse.copy(camera.projectionMatrix).invert();
      Object.defineProperty(camera, 'reversedDepth', { value: true });
    }
    const before = camera.projectionMatrix.clone();
    const nearDepth = reversed ? 1 : -1;
    const farDepth = reversed ? 0 : 1;
    applyObliqueNearPlane(camera, new THREE.Plane(new THREE.Vector3(0, 1, 0), 0));
    const depth = (x: number, y: number, z: number) => new THREE.Vector3(x, y, z).applyMatrix4(camera.matrixWorldInverse).applyMatrix4(camera.projectionMatrix).z;
    for (const [x, z] of [[0, -8], [3, -20], [-4, -40]] as const) {
      expect(depth(x, 0, z)).toBeCloseTo(nearDepth, 6);
      const kept = depth(x, 1, z);
      expect(Math.min(nearDepth, farDepth) < kept && kept < Math.max(nearDepth, farDepth)).toBe(true);
      const beyond = depth(x, -1, z);
      expect(reversed ? beyond > 1 : beyond < -1).toBe(true);
    }
    for (const i of [0, 1, 4, 5, 8, 9, 12, 13, 3, 7, 11, 15]) expect(camera.projectionMatrix.elements[i]).toBe(before.elements[i]);
  });
});
