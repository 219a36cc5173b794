// The 'traced' lookups (issue 11): the reflection and refraction follow the facet's own rays to
// the depth their targets hold, instead of the paper's noise offsets (eqs 7–8). Each test checks
// the image against a model written here, independently of the water's code: Snell's law in
// float64 for where the refracted ray meets a flat bed, and the analytic sky along the reflected
// ray (what the mirror image of a direction-only sky must show there). The paper's 'offset'
// lookups fail both, by the margins each test states.
import * as THREE from 'three';
import { createHeadlessRenderer, type HeadlessRenderer } from '@shoal/testkit';
import { floatFrame } from '../helpers/images';
import { Sky, WaterSystem, type WaterSystemOptions } from '@shoal/three';
import { refractRay } from '@shoal/reference';

const W = 64;
const BED_DEPTH = 2;
const HALF_SPAN = 20; // the bed's colour codes world x and z over [−20, 20]

let kit: HeadlessRenderer;
beforeAll(() => {
  kit = createHeadlessRenderer({ width: W, height: W });
});
afterAll(() => kit.dispose());

function obliqueCamera(): THREE.PerspectiveCamera {
  const camera = new THREE.PerspectiveCamera(50, 1, 0.1, 200);
  camera.position.set(0, 5, 12);
  camera.lookAt(0, 0, 0);
  camera.updateMatrixWorld();
  return camera;
}

/** The frame's pixels and the water's lastFrame, with the water, the sky and the post disposed. */
function withDisposed(pixels: Float32Array, water: WaterSystem, sky: Sky, post: THREE.Mesh<THREE.BoxGeometry, THREE.MeshBasicMaterial>) {
  const lastFrame = { ...water.lastFrame };
  water.dispose();
  sky.dispose();
  post.geometry.dispose();
  post.material.dispose();
  return { pixels, lastFrame };
}

/** The world point under pixel (column, row) of the top-down image where its ray meets the plane y = 0. */
function surfaceHit(camera: THREE.PerspectiveCamera, column: number, row: number): { point: THREE.Vector3; direction: THREE.Vector3 } {
  const ndc = new THREE.Vector3(((column + 0.5) / W) * 2 - 1, 1 - ((row + 0.5) / W) * 2, 0.5).unproject(camera);
  const direction = ndc.sub(camera.position).normalize();
  const t = -camera.position.y / direction.y;
  return { point: camera.position.clone().addScaledVector(direction, t), direction };
}

describe.each(['reuse', 'separate'] as const)("'traced' refraction through flat water (%s)", (refraction) => {
  // the bed's colour is its own world (x, z) over a constant blue: the pixel's red and green over
  // its blue give back where the refracted ray met the bed, whatever share 1 − F the surface lets through
  function bedFrame(lookups: 'traced' | 'offset') {
    const scene = new THREE.Scene();
    scene.background = new THREE.Color(0x000000); // reflects black: the pixel is the refraction alone
    const bedMaterial = new THREE.ShaderMaterial({
      vertexShader: 'varying vec3 vWorld; void main() { vec4 w = modelMatrix * vec4(position, 1.0); vWorld = w.xyz; gl_Position = projectionMatrix * viewMatrix * w; }',
      fragmentShader: `varying vec3 vWorld; void main() { gl_FragColor = vec4((vWorld.x + ${HALF_SPAN.toFixed(1)}) / ${(2 * HALF_SPAN).toFixed(1)}, (vWorld.z + ${HALF_SPAN.toFixed(1)}) / ${(2 * HALF_SPAN).toFixed(1)}, 1.0, 1.0); }`,
    });
    const bed = new THREE.Mesh(new THREE.PlaneGeometry(2 * HALF_SPAN, 2 * HALF_SPAN).rotateX(-Math.PI / 2), bedMaterial);
    bed.position.y = -BED_DEPTH;
    const water = new WaterSystem({ size: 2 * HALF_SPAN, resolutionScale: 1, rippleStrength: 0, normalStrength: 0, specularStrength: 0, waterColor: 0x000000, waterOpacity: 0, refraction, lookups });
    scene.add(bed, water);
    const camera = obliqueCamera();
    const pixels = floatFrame(kit, scene, camera, 2);
    const lastFrame = { ...water.lastFrame };
    water.dispose();
    bed.geometry.dispose();
    bedMaterial.dispose();
    return { pixels, lastFrame, camera };
  }

  /** Where pixel (column, row)'s straight ray meets the bed: the texels' spacing there is what a lookup can resolve. */
  function straightOnBed(camera: THREE.PerspectiveCamera, column: number, row: number): THREE.Vector3 {
    const { point, direction } = surfaceHit(camera, column, row);
    return point.addScaledVector(direction, -BED_DEPTH / direction.y);
  }

  /**
   * The largest distance between where each water pixel's colour says its ray met the bed and
   * where Snell's law puts it, in units of the spacing of the refraction's texels on the bed there
   * (bilinear filtering is exact only for colours linear in the image, and the bed's projection
   * is not: a fraction of a texel is what any lookup is off by).
   */
  function worstMiss(pixels: Float32Array, camera: THREE.PerspectiveCamera): { worst: number; compared: number } {
    let worst = 0;
    let compared = 0;
    for (let row = W / 2; row < W - 2; row += 3) {
      for (let column = 4; column < W - 4; column += 3) {
        const { point, direction } = surfaceHit(camera, column, row);
        const bent = refractRay([direction.x, direction.y, direction.z], [0, 1, 0], 1 / 1.333)!;
        const t = -BED_DEPTH / bent[1]!;
        const expected = [point.x + t * bent[0]!, point.z + t * bent[2]!];
        // a ray bent to a point the view does not hold (below its bottom edge) finds the edge's texel: not compared
        const onScreen = new THREE.Vector3(expected[0], -BED_DEPTH, expected[1]).project(camera);
        if (Math.max(Math.abs(onScreen.x), Math.abs(onScreen.y)) > 1 - 2 / W) continue;
        const here = straightOnBed(camera, column, row);
        const spacing = Math.max(here.distanceTo(straightOnBed(camera, column + 1, row)), here.distanceTo(straightOnBed(camera, column, row + 1)));
        const k = (row * W + column) * 4;
        const blue = pixels[k + 2]!;
        const seen = [(2 * HALF_SPAN * pixels[k]!) / blue - HALF_SPAN, (2 * HALF_SPAN * pixels[k + 1]!) / blue - HALF_SPAN];
        worst = Math.max(worst, Math.hypot(seen[0]! - expected[0]!, seen[1]! - expected[1]!) / spacing);
        compared++;
      }
    }
    return { worst, compared };
  }

  it("each pixel shows the bed where Snell's law bends its ray", () => {
    const { pixels, lastFrame, camera } = bedFrame('traced');
    expect(lastFrame).toMatchObject({ traced: true, reusedOpaque: refraction === 'reuse', refraction: refraction === 'separate' });
    const { worst, compared } = worstMiss(pixels, camera);
    expect(compared).toBeGreaterThan(100);
    // two secant steps on a flat bed, the 24-bit depth and half-float colours: measured 0.28 of a
    // texel's spacing ('reuse'), 0.14 ('separate'); the offset lookup is 5 texels off
    expect(worst).toBeLessThan(0.5);
  });

  it("the paper's offset lookup shows the bed straight behind, not where the ray bends (so the test can fail)", () => {
    const { pixels, lastFrame, camera } = bedFrame('offset');
    expect(lastFrame.traced).toBe(false);
    expect(worstMiss(pixels, camera).worst).toBeGreaterThan(2);
  });
});

describe.each(['separate', 'reuse'] as const)("'traced' reflection of a direction-only sky (%s refraction: with 'reuse' the march through the opaque image finds nothing to add)", (refraction) => {
  const sunDirection = new THREE.Vector3(0.3, -0.2, -1).normalize(); // below the horizon: no sun disc in the sky
  // rippled water; a post far behind the camera, above the water, makes the mirror pass draw
  // (the sky alone is shaded analytically), and the mirror's image of the sky must give back the
  // analytic sky along each facet's reflected ray
  function skyFrame(options: WaterSystemOptions, withPost = true) {
    const scene = new THREE.Scene();
    const sky = new Sky({ sunDirection });
    const post = new THREE.Mesh(new THREE.BoxGeometry(1, 4, 1), new THREE.MeshBasicMaterial({ color: 0xff0000 }));
    post.position.set(0, 2, 60);
    const water = new WaterSystem({ size: 100, resolutionScale: 1, environment: sky.environment, waterColor: 0x000000, waterOpacity: 1, specularStrength: 0, refraction, ...options });
    scene.add(sky, water);
    if (withPost) scene.add(post);
    const camera = obliqueCamera();
    const pixels = floatFrame(kit, scene, camera, 2);
    return withDisposed(pixels, water, sky, post);
  }

  /** Mean and largest difference over the water (the lower half), per channel. */
  function difference(a: Float32Array, b: Float32Array): { mean: number; worst: number } {
    let sum = 0;
    let worst = 0;
    let n = 0;
    for (let row = W / 2 + 2; row < W - 2; row++) {
      for (let column = 2; column < W - 2; column++) {
        for (let c = 0; c < 3; c++) {
          const d = Math.abs(a[(row * W + column) * 4 + c]! - b[(row * W + column) * 4 + c]!);
          sum += d;
          worst = Math.max(worst, d);
          n++;
        }
      }
    }
    return { mean: sum / n, worst };
  }

  // without the post nothing above the water needs the pass: the shader's own sky along the ray
  const analytic = () => skyFrame({}, false);

  it('equals the analytic sky along each reflected ray', () => {
    const sky = analytic();
    expect(sky.lastFrame.reflectionDrawn).toBe(false);
    const traced = skyFrame({ lookups: 'traced' });
    expect(traced.lastFrame).toMatchObject({ reflectionDrawn: true, traced: true });
    const d = difference(traced.pixels, sky.pixels);
    // the mirror's image is the sky sampled bilinearly at the view's resolution: measured mean 1.0e-4, worst 1.4e-3
    expect(d.mean).toBeLessThan(5e-4);
    expect(d.worst).toBeLessThan(5e-3);
  });

  it("the paper's offset lookup does not (so the test can fail)", () => {
    const sky = analytic();
    const offset = skyFrame({ lookups: 'offset' });
    expect(offset.lastFrame.reflectionDrawn).toBe(true);
    // measured mean 2.3e-3, worst 0.04
    expect(difference(offset.pixels, sky.pixels).mean).toBeGreaterThan(1e-3);
  });
});

describe("'traced' reflection of a small pond (the mirror draws only the region the water can sample)", () => {
  // a pond a tenth of the view wide, with a post beside it: traced rays reach well past the
  // region the offset lookups need, so the tightened mirror draws the whole target for them
  function pondFrame(tightFrustum: boolean) {
    const scene = new THREE.Scene();
    const sky = new Sky({ sunDirection: new THREE.Vector3(0.3, -0.2, -1).normalize() });
    const post = new THREE.Mesh(new THREE.BoxGeometry(1, 6, 1), new THREE.MeshBasicMaterial({ color: 0xff0000 }));
    post.position.set(3, 3, -4);
    const water = new WaterSystem({ size: 4, resolutionScale: 1, environment: sky.environment, waterOpacity: 1, specularStrength: 0, refraction: 'separate', lookups: 'traced', normalStrength: 0.5 });
    water.reflection.tightFrustum = tightFrustum;
    scene.add(sky, water, post);
    const camera = obliqueCamera();
    let pixels: Float32Array = new Float32Array(0);
    // the camera moves between frames: what a region drawn for another frame left must not show
    for (const x of [-4, 2]) {
      camera.position.x = x;
      camera.lookAt(0, 0, 0);
      camera.updateMatrixWorld();
      pixels = floatFrame(kit, scene, camera);
    }
    return withDisposed(pixels, water, sky, post);
  }

  it('equals the whole mirror drawn, frame after frame', () => {
    const tight = pondFrame(true);
    const whole = pondFrame(false);
    expect(tight.lastFrame).toMatchObject({ traced: true, reflectionDrawn: true });
    let worst = 0;
    for (let i = 0; i < tight.pixels.length; i++) worst = Math.max(worst, Math.abs(tight.pixels[i]! - whole.pixels[i]!));
    // a region widened by rippleStrength alone left 0.25 of stale or undrawn texels in the water
    expect(worst).toBeLessThan(1 / 255);
  });
});

describe('samples', () => {
  function lakeLike(options: WaterSystemOptions) {
    const scene = new THREE.Scene();
    const sky = new Sky();
    const post = new THREE.Mesh(new THREE.BoxGeometry(1, 4, 1), new THREE.MeshBasicMaterial({ color: 0xff0000 }));
    post.position.set(-3, 2, -6);
    const bed = new THREE.Mesh(new THREE.PlaneGeometry(40, 40).rotateX(-Math.PI / 2), new THREE.MeshBasicMaterial({ color: 0x806040 }));
    bed.position.y = -BED_DEPTH;
    const water = new WaterSystem({ size: 40, environment: sky.environment, ...options });
    scene.add(sky, water, post, bed);
    const camera = obliqueCamera();
    const pixels = floatFrame(kit, scene, camera, 2);
    water.dispose();
    sky.dispose();
    for (const mesh of [post, bed]) {
      mesh.geometry.dispose();
      (mesh.material as THREE.Material).dispose();
    }
    return pixels;
  }
  const meanDifference = (a: Float32Array, b: Float32Array) => a.reduce((sum, v, i) => sum + Math.abs(v - b[i]!), 0) / a.length;

  it('on flat water change nothing (only the ripples are sampled), with every other define compiled beside them', () => {
    const flat = { normalStrength: 0, rippleStrength: 0, lookups: 'traced', absorption: 0.2, reflectionMethod: 'screenSpace' } as const;
    expect(meanDifference(lakeLike({ ...flat, samples: 3 }), lakeLike({ ...flat, samples: 1 }))).toBeLessThan(1e-4);
  });

  it('on rippled water integrate what one point per pixel misses', () => {
    expect(meanDifference(lakeLike({ samples: 3 }), lakeLike({ samples: 1 }))).toBeGreaterThan(1e-3);
  });
});

describe("'traced' lookups and samples: options", () => {
  it('are checked, named and kept', () => {
    expect(() => new WaterSystem({ lookups: 'bent' as never })).toThrow(/lookups must be one of 'offset', 'traced'/);
    expect(() => new WaterSystem({ samples: 0 })).toThrow(/samples.*\[1, 6\]/);
    expect(() => new WaterSystem({ samples: 2.5 })).toThrow(/samples/);
    expect(() => new WaterSystem({ samples: null as never })).toThrow(/samples/);
    expect(() => new WaterSystem({ lookups: null as never })).toThrow(/lookups/);
    const water = new WaterSystem({ lookups: 'traced', samples: 3 });
    expect(water.material.lookups).toBe('traced');
    expect(water.material.samples).toBe(3);
    water.material.samples = 1;
    water.material.lookups = 'offset';
    expect(water.material.defines.SHOAL_TRACED_LOOKUPS).toBeUndefined();
    expect(() => {
      water.material.samples = 7;
    }).toThrow(/samples/);
    water.dispose();
  });
});
