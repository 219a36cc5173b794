// A steep bank seen from under the water, inside Snell's window (issue 17: no hard edge at the
// shoreline). At the waterline the surface shows T·(the bank above the water, where the ray that
// leaves the water meets it: at the line itself) + R·(its mirror image, met at the line too),
// and the pixel beside it the bank met directly: with flat water and a bank whose colour varies
// smoothly, both come to the bank's colour at the line, so the truth has no step there. The
// paper's lookup takes the bent ray's direction as if what it meets were far away (exact for the
// sky): the bank at the line is as near as anything gets, so it steps. With lookups 'traced' the
// bent ray is followed to the depth the opaque pass holds beyond the surface. The water is flat
// and its constant opacity 0 (that share of the water's colour on the surface is the documented
// approximation's, by design): the optics alone are compared.
import * as THREE from 'three';
import { createHeadlessRenderer, type HeadlessRenderer } from '@shoal/testkit';
import { floatFrame } from '../helpers/images';
import { Sky, WaterSystem, type WaterSystemOptions } from '@shoal/three';

const W = 96;
const BANK = (58 * Math.PI) / 180; // the bank: y = tan(58°) · x, under the water for x < 0, the line x = 0
const SLOPE = Math.tan(BANK);
const VIEW = (42 * Math.PI) / 180; // the line seen 42° from the vertical: inside the 48.6° window, steeper than the bank's 32° complement

let kit: HeadlessRenderer;
beforeAll(() => {
  kit = createHeadlessRenderer({ width: W, height: W });
});
afterAll(() => kit.dispose());

/** 10 units under and beside the line's point (0, 0, 0), looking at it. */
function camera(): THREE.PerspectiveCamera {
  const c = new THREE.PerspectiveCamera(40, 1, 0.1, 500);
  c.position.set(-10 * Math.sin(VIEW), -10 * Math.cos(VIEW), 0);
  c.lookAt(0, 0, 0);
  c.updateMatrixWorld();
  return c;
}

/** Whether pixel (column, row)'s ray meets the surface before the bank (null: neither, or the bank above the water). */
function seesSurface(eye: THREE.PerspectiveCamera, column: number, row: number): boolean | null {
  const d = new THREE.Vector3(((column + 0.5) / W) * 2 - 1, 1 - ((row + 0.5) / W) * 2, 0.5).unproject(eye).sub(eye.position).normalize();
  const o = eye.position;
  const tPlane = d.y > 0 ? -o.y / d.y : Infinity;
  const tBank = (SLOPE * o.x - o.y) / (d.y - SLOPE * d.x);
  const first = Math.min(tPlane, tBank > 0 ? tBank : Infinity);
  if (!(first < 60)) return null;
  if (tPlane === first) return o.x + tPlane * d.x < 0; // the plane over the bank is under the ground
  return o.y + tBank * d.y < 0 ? false : null;
}

/** The largest colour step (linear) between horizontally or vertically neighbouring pixels where one sees the surface and the other the bank under the water. */
function stepAcross(eye: THREE.PerspectiveCamera, pixels: ArrayLike<number>): { worst: number; pairs: number } {
  let worst = 0;
  let pairs = 0;
  for (let row = 2; row < W - 3; row++) {
    for (let column = 2; column < W - 3; column++) {
      const a = seesSurface(eye, column, row);
      for (const [c2, r2] of [[column + 1, row], [column, row + 1]] as const) {
        const b = seesSurface(eye, c2, r2);
        if (a === null || b === null || a === b) continue;
        pairs++;
        for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(pixels[(row * W + column) * 4 + c]! - pixels[(r2 * W + c2) * 4 + c]!));
      }
    }
  }
  return { worst, pairs };
}

function frame(eye: THREE.PerspectiveCamera, water: Partial<WaterSystemOptions>) {
  const scene = new THREE.Scene();
  const sky = new Sky();
  // the bank: a colour varying smoothly over it, the same above and below the water
  const bankMaterial = new THREE.ShaderMaterial({
    vertexShader: 'varying vec3 vWorld; void main() { vec4 w = modelMatrix * vec4(position, 1.0); vWorld = w.xyz; gl_Position = projectionMatrix * viewMatrix * w; }',
    fragmentShader: 'varying vec3 vWorld; void main() { gl_FragColor = vec4(0.35 + 0.05 * sin(0.2 * vWorld.y), 0.28 + 0.05 * sin(0.2 * vWorld.z), 0.18, 1.0); }',
    side: THREE.DoubleSide,
  });
  const bank = new THREE.Mesh(new THREE.PlaneGeometry(200, 200).rotateX(-Math.PI / 2).rotateZ(BANK), bankMaterial);
  scene.add(sky, bank);
  const system = new WaterSystem({ size: 200, resolutionScale: 1, environment: sky.environment, normalStrength: 0, rippleStrength: 0, specularStrength: 0, waterOpacity: 0, ...water });
  scene.add(system);
  system.update(0);
  const pixels = floatFrame(kit, scene, eye, 2);
  const lastFrame = { ...system.lastFrame };
  system.dispose();
  sky.dispose();
  bank.geometry.dispose();
  bankMaterial.dispose();
  return { pixels, lastFrame };
}

it("from below a 58° bank inside Snell's window: the traced lookups follow the bent ray to the bank above the water, and the line no longer steps", () => {
  const eye = camera();
  const offset = frame(eye, { refraction: 'reuse' });
  const traced = frame(eye, { refraction: 'reuse', lookups: 'traced' });
  expect(traced.lastFrame).toMatchObject({ traced: true });
  const [before, after] = [stepAcross(eye, offset.pixels), stepAcross(eye, traced.pixels)];
  expect(before.pairs).toBeGreaterThan(W / 2);
  // Measured (linear): 0.349 with the paper's lookup (the sky in the window's direction beside the
  // bank), 0.0035 traced
  expect(before.worst).toBeGreaterThan(0.2);
  expect(after.worst).toBeLessThan(0.05 * before.worst);
});
