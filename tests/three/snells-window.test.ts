// Seen from below, the water shows what is above it through Snell's window (issue 11's underwater
// view): each ray leaving the water bends away from the normal, so the whole sky above is squeezed
// into a cone of 48.6° about the zenith. The image is checked against Snell's law in float64:
// a dome above the water whose colour codes the direction from the eye (so the direction a
// pixel's colour holds is the direction its bent ray left in) must show, in every pixel of the
// window, the direction float64 Snell gives, and the sky where that direction is out of view.
import * as THREE from 'three';
import { createHeadlessRenderer, type HeadlessRenderer } from '@shoal/testkit';
import { floatFrame } from '../helpers/images';
import { WaterSystem } from '@shoal/three';
import { refractRay } from '@shoal/reference';

const W = 64;
const IOR = 1.333;

let kit: HeadlessRenderer;
beforeAll(() => {
  kit = createHeadlessRenderer({ width: W, height: W });
});
afterAll(() => kit.dispose());

function underwaterCamera(): THREE.PerspectiveCamera {
  // 3 below the surface, looking up at 42°: the view spans 17°–67° above the horizon, the window
  // (more than 41.4° up) its upper half
  const camera = new THREE.PerspectiveCamera(50, 1, 0.1, 400);
  camera.position.set(0, -3, 6);
  camera.lookAt(0, 6, -4);
  camera.updateMatrixWorld();
  return camera;
}

/** The camera ray through pixel (column, row), rows from the top. */
function rayOf(camera: THREE.PerspectiveCamera, column: number, row: number): THREE.Vector3 {
  return new THREE.Vector3(((column + 0.5) / W) * 2 - 1, 1 - ((row + 0.5) / W) * 2, 0.5).unproject(camera).sub(camera.position).normalize();
}

describe.each(['reuse', 'separate'] as const)("Snell's window from below (%s refraction)", (refraction) => {
  function windowFrame() {
    const camera = underwaterCamera();
    const scene = new THREE.Scene();
    // the background reflects black (nothing lies below the water): a pixel is its refraction alone
    scene.background = new THREE.Color(0x000000);
    // a dome about the eye, above the water only: red and green code the direction from the eye
    // (x and z), blue is 1, so a pixel's ratios give the direction whatever share 1 − F it lets through
    const eye = camera.position;
    const domeMaterial = new THREE.ShaderMaterial({
      side: THREE.BackSide,
      vertexShader: 'varying vec3 vWorld; void main() { vec4 w = modelMatrix * vec4(position, 1.0); vWorld = w.xyz; gl_Position = projectionMatrix * viewMatrix * w; }',
      fragmentShader: `varying vec3 vWorld; void main() {
        if (vWorld.y < 0.0) discard;
        vec3 d = normalize(vWorld - vec3(${eye.x.toFixed(1)}, ${eye.y.toFixed(1)}, ${eye.z.toFixed(1)}));
        gl_FragColor = vec4(d.x * 0.5 + 0.5, d.z * 0.5 + 0.5, 1.0, 1.0);
      }`,
    });
    const dome = new THREE.Mesh(new THREE.SphereGeometry(150, 96, 48), domeMaterial);
    dome.position.copy(eye);
    const water = new WaterSystem({ size: 100, resolutionScale: 1, rippleStrength: 0, normalStrength: 0, specularStrength: 0, waterColor: 0x000000, waterOpacity: 0, refraction });
    scene.add(dome, water);
    const pixels = floatFrame(kit, scene, camera, 2);
    const lastFrame = { ...water.lastFrame };
    water.dispose();
    dome.geometry.dispose();
    domeMaterial.dispose();
    return { pixels, lastFrame, camera };
  }

  it("each pixel of the window shows the direction Snell's law bends its ray to", () => {
    const { pixels, lastFrame, camera } = windowFrame();
    expect(lastFrame).toMatchObject({ reusedOpaque: refraction === 'reuse', refraction: refraction === 'separate' });
    // the angle between neighbouring pixels' rays: what one lookup in the image can resolve
    const pixelAngle = rayOf(camera, W / 2, W / 2).angleTo(rayOf(camera, W / 2 + 1, W / 2));
    let worst = 0;
    let compared = 0;
    let sky = 0;
    for (let row = 2; row < W - 2; row += 2) {
      for (let column = 2; column < W - 2; column += 2) {
        const ray = rayOf(camera, column, row);
        const bent = refractRay([ray.x, ray.y, ray.z], [0, -1, 0], IOR);
        const k = (row * W + column) * 4;
        const blue = pixels[k + 2]!;
        if (!bent) {
          // past the critical angle nothing leaves: the black the water reflects
          expect(blue).toBeLessThan(1e-3);
          continue;
        }
        const expected = new THREE.Vector3(...bent).normalize();
        // a direction outside the view: the sky along it (black here), not a texel of the image's edge
        const onScreen = expected.clone().add(camera.position).project(camera);
        if (Math.max(Math.abs(onScreen.x), Math.abs(onScreen.y)) > 1 - 2 / W) {
          if (Math.max(Math.abs(onScreen.x), Math.abs(onScreen.y)) > 1) expect(blue).toBeLessThan(1e-3), sky++;
          continue;
        }
        // next to the critical angle the share let through goes to 0, and the ratios with it
        if (blue < 0.05) continue;
        const x = (2 * pixels[k]!) / blue - 1;
        const z = (2 * pixels[k + 1]!) / blue - 1;
        const seen = new THREE.Vector3(x, Math.sqrt(Math.max(0, 1 - x * x - z * z)), z);
        worst = Math.max(worst, seen.angleTo(expected) / pixelAngle);
        compared++;
      }
    }
    expect(compared).toBeGreaterThan(150);
    expect(sky).toBeGreaterThan(20);
    // bilinear lookups of a colour nearly linear in the direction, in half floats: measured 0.009
    // of a pixel's angle ('reuse'), 0.08 ('separate'). The straight lookup fails already above: the
    // pixels whose bent ray leaves the view show the image there (blue 0.97), not the sky.
    expect(worst).toBeLessThan(0.5);
  });
});
