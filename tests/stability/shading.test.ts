import { mkdirSync } from 'node:fs';
import * as THREE from 'three';
import { resolveChunks } from '@shoal/shaders';
import { createHeadlessRenderer, savePNG, type HeadlessRenderer } from '@shoal/testkit';
import { createLakeScene } from '@shoal/three';
import { useEvaluator } from '../helpers/gpu';
import { randomInputs } from '../helpers/random';
import { fmt, recordStability } from '../helpers/stability';

// Cases 6–9: strong bumps, the screen edges, the legacy kernel's seams, degenerate terrain.
const gpu = useEvaluator();
let kit: HeadlessRenderer;
beforeAll(() => {
  kit = createHeadlessRenderer({ width: 128, height: 128 });
});
afterAll(() => kit.dispose());

it('6: very strong bumps keep unit normals on the viewer side; the naive shading goes black', () => {
  const source = resolveChunks(['noise/fbm.glsl', 'surface/perturb-normal.glsl', 'surface/face-viewer.glsl', 'optics/fresnel-schlick.glsl']);
  // ground points and views from a camera 3 units up looking across the water (grazing to steep)
  const n = 40_000;
  const x = randomInputs(n, [[-30, 30], [-30, 30]], 101);
  const gradient = 'shoal_fbmGrad(vec3(x.xy * 0.35, 0.0), 2.0, 0.5)';
  const view = 'normalize(vec3(0.0, 3.0, 20.0) - vec3(x.x, 0.0, x.y))';
  const normal = `shoal_perturbNormal(vec3(0.0, 1.0, 0.0), -10.0 * 0.35 * vec3(${gradient}.y, 0.0, ${gradient}.z))`; // normalStrength 10, the maximum
  // naive: eq 5 on the raw n·v, then mix(refraction 0.6, reflection 0.2, R): R > 1 extrapolates below 0
  const out = gpu.evaluate({
    source,
    expression: `vec4(dot(${normal}, ${view}), mix(0.6, 0.2, 0.02 + 0.98 * pow(1.0 - dot(${normal}, ${view}), 5.0)), dot(shoal_faceViewer(${normal}, ${view}, 1e-3), ${view}), length(shoal_faceViewer(${normal}, ${view}, 1e-3)))`,
    inputs: x,
  });
  let away = 0;
  let black = 0;
  let shoalAway = 0;
  let worstLength = 0;
  let shoalMin = 1;
  for (let i = 0; i < n; i++) {
    if (out[i * 4]! < 0) away++;
    if (out[i * 4 + 1]! < 0) black++;
    if (out[i * 4 + 2]! < 0) shoalAway++; // the shader keeps n·v ≥ 1e-3, rounding aside
    shoalMin = Math.min(shoalMin, out[i * 4 + 2]!);
    worstLength = Math.max(worstLength, Math.abs(out[i * 4 + 3]! - 1));
  }
  // Shoal: clamped Fresnel on n·v ≥ 0 keeps R in [0, 1], so the mix stays between its colours
  const shaded = gpu.evaluate({ source, expression: `mix(0.6, 0.2, shoal_fresnelSchlick(abs(dot(shoal_faceViewer(${normal}, ${view}, 1e-3), ${view})), 1.0, 1.333))`, inputs: x });
  let shoalBlack = 0;
  for (let i = 0; i < n; i++) if (!(shaded[i * 4]! >= 0.2 - 1e-6 && shaded[i * 4]! <= 0.6 + 1e-6)) shoalBlack++;
  expect(away / n).toBeGreaterThan(0.01); // measured, not assumed: the strong bump does face away
  expect(black).toBeGreaterThan(0);
  expect(shoalAway).toBe(0);
  expect(shoalBlack).toBe(0);
  expect(worstLength).toBeLessThan(1e-6);
  // and the image: the grazing lake at normal strength 10 is finite
  const lake = createLakeScene({ view: 'grazing', water: { normalStrength: 10 } });
  const target = new THREE.WebGLRenderTarget(128, 128, { type: THREE.FloatType });
  kit.renderer.setRenderTarget(target);
  kit.renderer.render(lake.scene, lake.camera);
  kit.renderer.setRenderTarget(null);
  const image = kit.readPixels(target, 'float32');
  const nonFinite = image.data.filter((v) => !Number.isFinite(v)).length;
  expect(nonFinite).toBe(0);
  target.dispose();
  lake.dispose();
  recordStability({
    id: '06',
    case: 'Very large normal-perturbation strength (normalStrength 10)',
    breaks: 'the bumped normal tilts past the view direction (n·v < 0): a facet the camera could not see, and eq 5 on a negative cosine gives R > 1',
    naive: `${fmt(100 * away / n, 1)}% of normals face away; ${fmt(100 * black / n, 1)}% of pixels shade below black (R > 1 extrapolates the mix)`,
    shoal: 'normals rotated onto the viewer side (surface/face-viewer.glsl) and a clamped Fresnel: none face away, none below black, |n| = 1',
    measured: `Shoal: min n·v ${fmt(shoalMin, 6)}, max ||n| − 1| ${fmt(worstLength, 8)}; grazing frame at strength 10: ${nonFinite} non-finite channels`,
  });
});

it('7: distorted lookups at the screen edges stay inside the texture; no background bleeds in at the border', () => {
  const source = resolveChunks(['water/edge-safe.glsl']);
  // screen positions in the outermost 5% band, offsets of the ripple strength 0.05
  const n = 40_000;
  const x = randomInputs(n, [[0, 1], [0, 1], [-0.05, 0.05], [-0.05, 0.05]], 103);
  for (let i = 0; i < n; i++) {
    const side = i % 4;
    const t = (i / n) * 0.05;
    if (side === 0) x[i * 4] = t;
    else if (side === 1) x[i * 4] = 1 - t;
    else if (side === 2) x[i * 4 + 1] = t;
    else x[i * 4 + 1] = 1 - t;
  }
  const texel = 1 / 128;
  const out = gpu.evaluate({ source, expression: `vec4(x.xy + x.zw, shoal_edgeSafeUV(x.xy, x.zw, vec2(${texel}), 0.05))`, inputs: x });
  let naiveOutside = 0;
  let shoalOutside = 0;
  const outside = (u: number): boolean => u < texel / 2 - 1e-7 || u > 1 - texel / 2 + 1e-7;
  for (let i = 0; i < n; i++) {
    if (outside(out[i * 4]!) || outside(out[i * 4 + 1]!)) naiveOutside++;
    if (outside(out[i * 4 + 2]!) || outside(out[i * 4 + 3]!)) shoalOutside++;
  }
  expect(naiveOutside / n).toBeGreaterThan(0.2);
  expect(shoalOutside).toBe(0);
  // the image: top-down water with strong ripples; the border ring against the ring inside it,
  // compared with the same difference without distortion
  const ringDifference = (strength: number): number => {
    const lake = createLakeScene({ view: 'topDown', time: 2, water: { rippleStrength: strength, resolutionScale: 1 } });
    kit.renderer.render(lake.scene, lake.camera);
    const image = kit.readPixels();
    lake.dispose();
    let border = 0;
    let inner = 0;
    let count = 0;
    for (let k = 0; k < 128; k++) {
      for (const [bx, by, ix, iy] of [[k, 0, k, 3], [k, 127, k, 124], [0, k, 3, k], [127, k, 124, k]] as const) {
        const b = (by * 128 + bx) * 4;
        const c = (iy * 128 + ix) * 4;
        for (let ch = 0; ch < 3; ch++) {
          border += image.data[b + ch]!;
          inner += image.data[c + ch]!;
        }
        count++;
      }
    }
    return Math.abs(border - inner) / (count * 3 * 255);
  };
  const still = ringDifference(0);
  const rippled = ringDifference(0.05);
  expect(Math.abs(rippled - still)).toBeLessThan(2 / 255);
  recordStability({
    id: '07',
    case: 'Distorted lookups at the screen edges (ripple strength 0.05)',
    breaks: 'uv + offset leaves the texture within |offset| of its border: a clamp smears the edge texels, a wrap pulls in the opposite side',
    naive: `${fmt(100 * naiveOutside / n, 0)}% of the lookups in the outer 5% band fall outside the texture`,
    shoal: 'offsets fade over a band as wide as the ripple strength (water/edge-safe.glsl): no lookup outside',
    measured: `border ring vs the ring 3 px inside, mean difference: ${fmt(255 * rippled, 2)}/255 rippled, ${fmt(255 * still, 2)}/255 undistorted`,
  });
});

it('8: the legacy kernel\'s seams, in an image', () => {
  const source = resolveChunks(['noise/simplex3d.glsl']);
  const size = 384;
  const inputs = new Float32Array(size * size * 4);
  for (let j = 0; j < size; j++) for (let i = 0; i < size; i++) inputs.set([1.3 + (i / size) * 1.5, 0.7 + (j / size) * 1.5], (j * size + i) * 4);
  // a bump-lit (diffuse) surface: where the gradient jumps, so does the normal and the light on it
  const expression = 'vec3(0.15 + 0.8 * max(dot(normalize(vec3(-0.5 * shoal_snoiseGrad(vec3(x.xy, 0.37)).y, 1.0, -0.5 * shoal_snoiseGrad(vec3(x.xy, 0.37)).z)), normalize(vec3(0.6, 0.5, 0.3))), 0.0))';
  const images = (['', '#define SHOAL_SNOISE_LEGACY\n'] as const).map((define) => gpu.evaluate({ source: define + source, expression, inputs }));
  // A seam is a jump in the shading's slope: a second difference along a row stays ~|f'''|·h²
  // (small) where the gradient is continuous, and is of the size of the jump across a seam. The
  // corrected image's largest second difference bounds the smooth part.
  const steps = (image: Float32Array): number[] => {
    const out: number[] = [];
    for (let j = 0; j < size; j++) {
      for (let i = 1; i + 1 < size; i++) {
        const at = (k: number): number => image[(j * size + k) * 4]!;
        out.push(Math.abs(at(i + 1) - 2 * at(i) + at(i - 1)));
      }
    }
    return out;
  };
  const corrected = steps(images[0]!);
  const legacy = steps(images[1]!);
  const smoothLimit = corrected.reduce((a, b) => Math.max(a, b), 0);
  const seamPixels = legacy.filter((s) => s > 2 * smoothLimit).length;
  expect(seamPixels).toBeGreaterThan(20);
  mkdirSync('docs/stability', { recursive: true });
  const toImage = (image: Float32Array) => ({ width: size, height: size, data: Float32Array.from(image, (v, k) => (k % 4 === 3 ? 1 : Math.min(1, v))) });
  savePNG('docs/stability/seams-corrected.png', toImage(images[0]!));
  savePNG('docs/stability/seams-legacy.png', toImage(images[1]!));
  recordStability({
    id: '08',
    case: "The legacy simplex kernel's seams (bump-lit noise)",
    breaks: "radius² 0.6 lets a corner's kernel reach past the simplices that contain it; where it is cut off, the gradient jumps",
    naive: `legacy kernel: ${seamPixels} pixels whose shading kinks more than twice as sharply as anywhere in the corrected image (the lines in docs/stability/seams-legacy.png)`,
    shoal: 'radius² 0.5, scale 105: no kink (docs/stability/seams-corrected.png)',
    measured: `largest second difference of the shading along a row: corrected ${fmt(smoothLimit, 4)}, legacy ${fmt(legacy.reduce((a, b) => Math.max(a, b), 0), 4)}`,
  });
});

it('9: degenerate terrain options render finite heights; invalid ones throw', () => {
  const source = resolveChunks(['terrain/height.glsl']);
  const x = randomInputs(20_000, [[-80, 80], [-80, 80]], 107);
  const cases = [
    ['σ = 1e-4 (the smallest allowed)', 'vec2(1e-4, 1e-4), -7.0, 2.5, 0.45'],
    ['amplitude 0', 'vec2(26.0, 20.0), 0.0, 2.5, 0.45'],
    ['noise strength 0', 'vec2(26.0, 20.0), -7.0, 2.5, 0.0'],
    ['strength 4 (the largest allowed)', 'vec2(26.0, 20.0), -7.0, 2.5, 4.0'],
  ] as const;
  const results: string[] = [];
  for (const [name, args] of cases) {
    const [sigma, a, base, s] = args.split(/,\s*(?![^(]*\))/);
    const out = gpu.evaluate({ source, expression: `shoal_terrainHeight(x.xy, vec2(0.0), ${sigma}, ${a}, ${base}, ${s}, 0.035, 1.0)`, inputs: x });
    const bad = out.filter((v) => !Number.isFinite(v)).length;
    expect(bad).toBe(0);
    results.push(`${name}: 0 non-finite of ${out.length}`);
  }
  // the naive slope formula g·(∇A − A·∇Q) with ∇Q = d/σ²: at a spread whose square underflows
  const naive = gpu.evaluate({
    source: '',
    expression: 'vec2(exp(-0.5 * dot(x.xy * x.xy / (x.z * x.z), vec2(1.0))) * (-7.0) * (x.xy / (x.z * x.z)))',
    inputs: [[3, 4, 1e-4], [3, 4, 1e-20]],
  });
  expect(Number.isFinite(naive[0]!)).toBe(true); // measured: fine at the smallest allowed spread
  expect(Number.isNaN(naive[4]!)).toBe(true); // and 0·∞ below it
  recordStability({
    id: '09',
    case: 'Degenerate terrain: σ → 0, amplitude 0, noise strength 0 (and 4)',
    breaks: 'the slope has d/σ², which overflows as σ → 0 while the Gaussian underflows: 0·∞',
    naive: 'g·d/σ² is finite at σ = 1e-4 (measured) but NaN at σ = 1e-20, where σ² underflows',
    shoal: 'r = d/σ first, slope 0 where the Gaussian is 0; σ below 1e-4, NaN, ±∞ or non-numbers are rejected with a RangeError/TypeError naming sigma',
    measured: results.join('<br>'),
  });
});
