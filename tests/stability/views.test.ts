import * as THREE from 'three';
import { createHeadlessRenderer, type HeadlessRenderer } from '@shoal/testkit';
import { createLakeScene, WaterSystem, type FresnelMode } from '@shoal/three';
import { applyObliqueNearPlane, reflectCamera, waterClipPlane } from '../../packages/three/src/mirrorCamera';
import { useEvaluator } from '../helpers/gpu';
import { disposeMeshes } from '../helpers/scenes';
import { fmt, recordStability } from '../helpers/stability';
import { fresnelExact, schlickCorrected, schlickNaive } from '@shoal/reference';

// Cases 3–5: extreme camera placements. Frames are rendered into a float target and scanned for
// NaN and Inf; colours are compared with the float64 Fresnel equations.
const W = 97;
const H = 97;
const gpu = useEvaluator();
let kit: HeadlessRenderer;
let target: THREE.WebGLRenderTarget;
beforeAll(() => {
  kit = createHeadlessRenderer({ width: W, height: H });
  kit.renderer.outputColorSpace = THREE.LinearSRGBColorSpace;
  target = new THREE.WebGLRenderTarget(W, H, { type: THREE.FloatType });
});
afterAll(() => {
  target.dispose();
  kit.dispose();
});

/** Renders into the float target; counts non-finite channels and returns the mean luminance. */
function renderScan(scene: THREE.Scene, camera: THREE.Camera): { nonFinite: number; mean: number; image: ReturnType<HeadlessRenderer['readPixels']> } {
  kit.renderer.setRenderTarget(target);
  kit.renderer.render(scene, camera);
  kit.renderer.setRenderTarget(null);
  const image = kit.readPixels(target, 'float32');
  let nonFinite = 0;
  let sum = 0;
  for (let i = 0; i < image.data.length; i++) {
    const v = image.data[i]!;
    if (!Number.isFinite(v)) nonFinite++;
    else if (i % 4 < 3) sum += v;
  }
  return { nonFinite, mean: sum / (W * H * 3), image };
}

function lakeCamera(position: [number, number, number], target: [number, number, number], up: [number, number, number] = [0, 1, 0]) {
  const lake = createLakeScene({ time: 3 });
  lake.camera.position.set(...position);
  lake.camera.up.set(...up);
  lake.camera.lookAt(...target);
  lake.camera.updateMatrixWorld();
  return lake;
}

/** Flat water (no ripples or tint) between a blue sky above and a red floor below: channels read R. */
function flatWater(fresnel: FresnelMode) {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0, 0, 1);
  // wide enough that a 0.1° ray from 1 unit up still meets it (4000 units out) through the water
  const floor = new THREE.Mesh(new THREE.PlaneGeometry(20000, 20000).rotateX(-Math.PI / 2), new THREE.MeshBasicMaterial({ color: 0xff0000, side: THREE.DoubleSide }));
  floor.position.y = -6;
  const water = new WaterSystem({ size: 20000, fresnel, rippleStrength: 0, normalStrength: 0, waterOpacity: 0, specularStrength: 0, resolutionScale: 1 });
  scene.add(floor, water);
  return { scene, water };
}

const PX = Math.floor(W / 2);
const PY = Math.floor(H / 2);
function centre(image: { data: ArrayLike<number> }): [number, number, number] {
  const i = (PY * W + PX) * 4;
  return [image.data[i]!, image.data[i + 1]!, image.data[i + 2]!];
}

/** |cos θ| between the water's normal and the ray through the centre of pixel (PX, PY), top-down. */
function pixelCos(camera: THREE.PerspectiveCamera): number {
  const ndc = new THREE.Vector3(((PX + 0.5) / W) * 2 - 1, 1 - ((PY + 0.5) / H) * 2, 0.5);
  const direction = ndc.unproject(camera).sub(camera.position).normalize();
  return Math.abs(direction.y);
}

describe('3: grazing view and straight down', () => {
  it('no NaN or Inf anywhere, and Fresnel → 1 at 0.1° above the water', () => {
    const grazing = lakeCamera([-40, 0.02, 36], [60, 0.02 - Math.tan((0.1 * Math.PI) / 180) * 141, -64]);
    const down = lakeCamera([0, 40, 0], [0, 0, 0], [0, 0, -1]);
    const a = renderScan(grazing.scene, grazing.camera);
    const b = renderScan(down.scene, down.camera);
    expect(a.nonFinite).toBe(0);
    expect(b.nonFinite).toBe(0);
    grazing.dispose();
    down.dispose();
    // the centre pixel of a 0.1° view over flat water, both Fresnel forms
    const results: string[] = [];
    for (const fresnel of ['exact', 'schlick'] as const) {
      const { scene, water } = flatWater(fresnel);
      const camera = new THREE.PerspectiveCamera(20, 1, 0.01, 30000);
      camera.position.set(0, 1, 0);
      camera.lookAt(0, 1 - Math.tan((0.1 * Math.PI) / 180) * 500, -500);
      camera.updateMatrixWorld();
      const [red, , blue] = centre(renderScan(scene, camera).image);
      const expected = (fresnel === 'exact' ? fresnelExact : schlickCorrected)(pixelCos(camera), 1, 1.333);
      expect(expected).toBeGreaterThan(0.98);
      // a float target, so no 8-bit rounding: the half-float reflection/refraction targets (1e-3)
      expect(Math.abs(blue - expected)).toBeLessThan(2e-3);
      expect(red + blue).toBeCloseTo(1, 3);
      results.push(`${fresnel}: R ${fmt(blue, 4)} (float64 ${fmt(expected, 4)})`);
      disposeMeshes(scene);
      water.dispose();
    }
    recordStability({
      id: '03',
      case: 'Grazing view (0.1° above the water) and straight down',
      breaks: 'cos θ → 0: Fresnel terms divide by small numbers; the distorted lookups run off the top of the reflection',
      naive: 'eqs 2–6 themselves stay finite here (measured: R = 0.99 either way); lookups off the texture are case 7',
      shoal: 'no NaN or Inf in either frame (float target scanned); R → 1 at grazing',
      measured: `0 non-finite channels in both frames; ${results.join(', ')}`,
    });
  });
});

describe('4: camera below the water', () => {
  it('total internal reflection in both Fresnel forms, no black or NaN frame; the naive Schlick error measured', () => {
    const lake = lakeCamera([0, -2, 10], [0, 3, -10]);
    const frame = renderScan(lake.scene, lake.camera);
    lake.dispose();
    expect(frame.nonFinite).toBe(0);
    expect(frame.mean).toBeGreaterThan(0.02);
    const rows: string[] = [];
    const criticalCos = Math.sqrt(1 - (1 / 1.333) ** 2);
    for (const fresnel of ['exact', 'schlick'] as const) {
      const { scene, water } = flatWater(fresnel);
      for (const fromVertical of [20, 60]) {
        // looking up at the surface, fromVertical degrees from straight up
        const camera = new THREE.PerspectiveCamera(10, 1, 0.01, 10000);
        camera.position.set(0, -1, 0);
        const a = (fromVertical * Math.PI) / 180;
        camera.up.set(0, 0, -1);
        camera.lookAt(0, -1 + Math.cos(a) * 10, -Math.sin(a) * 10);
        camera.updateMatrixWorld();
        const [red, , blue] = centre(renderScan(scene, camera).image);
        const cosI = pixelCos(camera);
        const expected = (fresnel === 'exact' ? fresnelExact : schlickCorrected)(cosI, 1.333, 1);
        // from below the reflection is the red floor, the refraction the blue sky (half-float targets: 2e-3)
        expect(Math.abs(red - expected)).toBeLessThan(2e-3);
        expect(Math.abs(blue - (1 - expected))).toBeLessThan(2e-3);
        if (fromVertical === 60) {
          expect(cosI).toBeLessThan(criticalCos);
          expect(red).toBeGreaterThan(0.99); // total internal reflection
        }
        rows.push(`${fresnel} at ${fromVertical}° from vertical: R ${fmt(red, 3)}`);
      }
      disposeMeshes(scene);
      water.dispose();
    }
    // the naive Schlick (eq 5 at θi) at the same 60°, evaluated on the GPU
    const naive = gpu.evaluate({ source: '', expression: '(pow((1.333 - 1.0) / 2.333, 2.0) + (1.0 - pow((1.333 - 1.0) / 2.333, 2.0)) * pow(1.0 - x.x, 5.0))', inputs: [[Math.cos(Math.PI / 3)]] })[0]!;
    expect(Math.abs(naive - schlickNaive(0.5, 1.333, 1))).toBeLessThan(1e-6);
    expect(1 - naive).toBeGreaterThan(0.9);
    recordStability({
      id: '04',
      case: 'Camera below the water',
      breaks: 'n1 > n2: past the critical angle (48.6°) there is no refracted ray — total internal reflection',
      naive: `eq 5 at θi gives R = ${fmt(naive, 3)} at 60° from vertical (exact: 1), an error of ${fmt(1 - naive, 3)}; the worst over all angles is 0.975 (tests/shaders/fresnel.test.ts)`,
      shoal: 'exact form returns 1 past the critical angle; Schlick taken at the transmitted angle; the underwater frame is finite and lit',
      measured: `lake from below: 0 non-finite, mean ${fmt(frame.mean, 3)}; ${rows.join(', ')}`,
    });
  });
});

describe('5: camera exactly at the water level, and looking straight up from below', () => {
  it('renders finite, lit frames; the oblique near plane through the eye is the failure avoided', () => {
    const atLevel = lakeCamera([-30, 0, 30], [10, -1, -10]);
    const up = lakeCamera([0, -2, 0], [0, 10, 0], [0, 0, -1]);
    const a = renderScan(atLevel.scene, atLevel.camera);
    const b = renderScan(up.scene, up.camera);
    expect(a.nonFinite).toBe(0);
    expect(b.nonFinite).toBe(0);
    expect(a.mean).toBeGreaterThan(0.05);
    expect(b.mean).toBeGreaterThan(0.02);
    // naive: Lengyel's oblique projection with the eye on the plane — the depth of points in front
    // of the camera no longer depends on their distance (the near plane passes through the eye)
    const mirror = atLevel.camera.clone();
    const water = new THREE.Plane(new THREE.Vector3(0, 1, 0), 0);
    reflectCamera(atLevel.camera, water, mirror);
    applyObliqueNearPlane(mirror, waterClipPlane(water, true, 0, new THREE.Plane()));
    const depth = (d: number): number => new THREE.Vector3(0, 0, -d).applyMatrix4(mirror.projectionMatrix).z;
    const spread = Math.abs(depth(10) - depth(100));
    const finite = mirror.projectionMatrix.elements.every(Number.isFinite);
    expect(spread < 1e-3 || !finite).toBe(true);
    atLevel.dispose();
    up.dispose();
    recordStability({
      id: '05',
      case: 'Camera exactly at the water level; looking straight up from below',
      breaks: "Lengyel's oblique near plane needs the eye off the plane: through the eye, depth collapses",
      naive: finite ? `oblique projection with the eye on the plane maps depths 10 and 100 to within ${fmt(spread, 6)} of each other` : 'the oblique projection has non-finite entries',
      shoal: 'within a near-plane distance of the water the reflection clips with a clip plane instead; both frames finite and lit',
      measured: `at the level: 0 non-finite, mean ${fmt(a.mean, 3)}; straight up: 0 non-finite, mean ${fmt(b.mean, 3)}`,
    });
  });
});

