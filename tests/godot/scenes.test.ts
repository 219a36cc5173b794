// Whole Godot scenes in the real engine (Godot 4.6's web export in headless Chromium): the pack's
// nodes and shaders in scenes of Godot's own nodes, built by runGodotScene from text scenes and
// GDScript in tests/godot/scenes/ and the addon as a user drops it into res://addons/shoal/.
import { mkdirSync, readdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { terrainHeight } from '@shoal/reference';
import * as THREE from 'three';
import { compareImages, createHeadlessRenderer, GodotHarness, readPNG, runGodotScene, sceneCanvas, sceneImage, toPNG, type FloatImage, type GodotSceneResult, type PackFile, type RGBA8Image } from '@shoal/testkit';
import { createLakeScene, type LakeScene, type LakeSceneOptions } from '@shoal/three';
import { seededRandom } from '../helpers/random';
import { shoreCamera, shoreSteps } from '../helpers/shoreRamp';

const ADDON = 'shaders/godot/addons/shoal';
const SCENES = 'tests/godot/scenes';

/** The addon as res://addons/shoal/, and one of the test scenes as res://main.tscn with its script. */
function project(scene: string, extra: PackFile[] = []): PackFile[] {
  const addon = (readdirSync(ADDON, { recursive: true }) as string[])
    .filter((file) => statSync(`${ADDON}/${file}`).isFile())
    .map((file) => ({ path: `res://addons/shoal/${file}`, data: readFileSync(`${ADDON}/${file}`) }));
  const own = readdirSync(SCENES).filter((file) => file.endsWith('.gd')).map((file) => ({ path: `res://${file}`, data: readFileSync(`${SCENES}/${file}`) }));
  return [...addon, ...own, ...extra, { path: 'res://main.tscn', data: readFileSync(`${SCENES}/${scene}.tscn`) }];
}

/** The JSON a scene printed after SHOAL_RESULT. */
function resultOf(run: GodotSceneResult): Record<string, number[]> {
  const line = run.prints.find((l) => l.startsWith('SHOAL_RESULT '));
  if (!line) throw new Error(`no SHOAL_RESULT; printed:\n${run.prints.join('\n')}\nerrors:\n${run.errors.join('\n')}`);
  return JSON.parse(line.slice('SHOAL_RESULT '.length)) as Record<string, number[]>;
}

/** Centroids of the pixels that differ by more than a threshold (channel sum, 0–765), one above row `split`, one below. */
function blobs(a: RGBA8Image, b: RGBA8Image, thresholds: [number, number], split: number): Array<{ x: number; y: number; count: number }> {
  const sums = [{ x: 0, y: 0, count: 0 }, { x: 0, y: 0, count: 0 }];
  for (let y = 0; y < a.height; y++) {
    for (let x = 0; x < a.width; x++) {
      const k = (y * a.width + x) * 4;
      const d = Math.abs(a.data[k]! - b.data[k]!) + Math.abs(a.data[k + 1]! - b.data[k + 1]!) + Math.abs(a.data[k + 2]! - b.data[k + 2]!);
      const below = y < split ? 0 : 1;
      if (d <= thresholds[below]!) continue;
      const s = sums[below]!;
      s.x += x + 0.5;
      s.y += y + 0.5;
      s.count++;
    }
  }
  return sums.map((s) => ({ x: s.x / s.count, y: s.y / s.count, count: s.count }));
}

/** Pixels whose `channel` (0 red, 1 green) differs by more than 20 of 255 between two frames. */
function changedPixels(a: RGBA8Image, b: RGBA8Image, channel: 0 | 1): number {
  let changed = 0;
  for (let k = channel; k < a.data.length; k += 4) if (Math.abs(a.data[k]! - b.data[k]!) > 20) changed++;
  return changed;
}

beforeAll(() => mkdirSync('test-output', { recursive: true }));

describe('ShoalWater: the planar reflection in a Godot scene', () => {
  let run: GodotSceneResult;
  beforeAll(async () => {
    run = await runGodotScene({ files: project('mirror'), timeoutMs: 120_000 });
  }, 150_000);

  it('runs with no script or shader error', () => {
    expect(run.done).toBe(true);
    expect(run.errors).toEqual([]);
  });

  it.each(['', 'rolled-'])('shows the marker where the camera projects it, and its reflection where the camera projects its mirror image (%scamera)', (prefix) => {
    const result = resultOf(run);
    const withMarker = sceneImage(run, `${prefix}with.png`);
    const without = sceneImage(run, `${prefix}without.png`);
    writeFileSync(`test-output/godot-mirror-${prefix || 'level-'}camera.png`, toPNG(withMarker));
    const at = result[`${prefix}marker`]!;
    const image = result[`${prefix}reflection`]!;
    // the water line lies between the two: split the difference there
    const split = (at[1]! + image[1]!) / 2;
    // the reflection is weighed by the Fresnel reflectance (~0.05 at this angle): a fainter blob
    const [marker, reflection] = blobs(withMarker, without, [60, 6], split);
    // the marker itself first: a check of the test's own geometry
    expect(marker!.count).toBeGreaterThan(30);
    expect(Math.hypot(marker!.x - at[0]!, marker!.y - at[1]!)).toBeLessThan(1.5);
    // its reflection: where the mirror law puts it, within 2 px (the mirror is sampled bilinearly)
    expect(reflection!.count).toBeGreaterThan(15);
    expect(Math.hypot(reflection!.x - image[0]!, reflection!.y - image[1]!)).toBeLessThan(2);
  });
});

describe('ShoalWater over 1,000 frames of a moving camera', () => {
  let run: GodotSceneResult;
  beforeAll(async () => {
    run = await runGodotScene({ files: project('lifecycle'), args: ['--frames=1000'], width: 96, height: 96, timeoutMs: 400_000 });
  }, 420_000);

  it('runs with no error', () => {
    expect(run.done).toBe(true);
    expect(run.errors).toEqual([]);
  });

  it('changes the frame when a water property changes at run time', () => {
    const before = sceneImage(run, 'before.png');
    const after = sceneImage(run, 'after.png');
    const changed = changedPixels(before, after, 0);
    // the water (red now, and mostly its own colour) covers about half the frame
    expect(changed).toBeGreaterThan(0.2 * before.width * before.height);
  });

  it("changes the frame when ShoalTerrain's seed changes at run time", () => {
    const before = sceneImage(run, 'after.png');
    const after = sceneImage(run, 'reseeded.png');
    const changed = changedPixels(before, after, 1);
    expect(changed).toBeGreaterThan(0.05 * before.width * before.height);
  });

  it('draws no reflection while the whole plane is out of view', () => {
    const { drawsInView, drawsOutOfView } = resultOf(run);
    // [all draw calls, the main view's]: the rest is the mirror's. In view it draws; with the plane
    // behind the camera, which looks at a post a running mirror would draw too, it draws nothing
    expect(drawsInView![0]! - drawsInView![1]!).toBeGreaterThan(0);
    expect(drawsOutOfView![1]).toBeGreaterThan(0);
    expect(drawsOutOfView![0]! - drawsOutOfView![1]!).toBe(0);
  });

  it('gives the clipped materials no plane while no mirror renders (a stale one would cut them in the main view)', () => {
    const { clipPlaneInView, clipPlaneOutOfView } = resultOf(run);
    expect(Math.hypot(...clipPlaneInView!.slice(0, 3))).toBeCloseTo(1, 5);
    expect(clipPlaneOutOfView).toEqual([0, 0, 0, 0]);
  });

  it('grows no object, resource, node or memory counter between frame 100 and frame 1,000', () => {
    const { at100, atEnd } = resultOf(run);
    const series = resultOf(run).series as unknown as number[][];
    expect(series).toHaveLength(10);
    // objects, resources, nodes and orphan nodes: exactly the same
    expect(atEnd!.slice(0, 4)).toEqual(at100!.slice(0, 4));
    // video and texture memory: no growth over time. The engine may allocate once, late, when it
    // runs slowly (measured under CI's load: one 2.1 MB step, the size of a 256² cube map with
    // mips, between frames 100 and 1,000; none when run alone); anything the water or terrain
    // leaked per frame, or every N frames, would rise at more than one of the nine steps.
    for (const column of [4, 5]) {
      const rises = series.slice(1).filter((row, i) => row[column]! > series[i]![column]!).length;
      expect(rises).toBeLessThanOrEqual(1);
    }
  });
});

describe('ShoalTerrain: height_at on the CPU, the shader on the GPU', () => {
  // createLakeScene's terrain, its rugged preset, and one with every parameter moved (Vector2
  // values float32-exact: Godot's Vector2 is float32)
  const defaults = { seed: 1, noise_strength: 0.45, amplitude: -7, base: 2.5, sigma: [26, 20], center: [0, 0], noise_scale: 0.035 };
  const cases = [
    { name: 'calm', params: {} },
    { name: 'rugged', params: { seed: 7, noise_strength: 1.4, amplitude: -8, sigma: [24, 22], noise_scale: 0.05 } },
    { name: 'moved', params: { seed: -3.7, noise_strength: 0.8, amplitude: 6.5, base: -1.25, sigma: [30.5, 12.25], center: [5.5, -3.25], noise_scale: 0.07 } },
  ];
  const random = seededRandom(12);
  // the centre (a triple tie of the noise: integer seed, q on the lattice), whole-number points,
  // corners, points off the mesh, and a scatter over ±100 (to 1e-4, float32-exact enough)
  const points: Array<[number, number]> = [[0, 0], [0.5, -0.5], [20, -60], [-20, -60], [80, 80], [-80, -80], [100, 0.25], [0.25, -100]];
  while (points.length < 200) points.push([Math.round((random() * 200 - 100) * 1e4) / 1e4, Math.round((random() * 200 - 100) * 1e4) / 1e4]);
  const json = JSON.stringify(cases.map((c) => ({ ...c, points })));
  let run: GodotSceneResult;
  beforeAll(async () => {
    run = await runGodotScene({ files: project('terrain', [{ path: 'res://cases.json', data: json }]), timeoutMs: 150_000 });
  }, 180_000);
  const tagged = (tag: string) => run.prints.filter((l) => l.startsWith(tag)).map((l) => JSON.parse(l.slice(tag.length)) as Record<string, unknown>);

  it('runs with no script or shader error', () => {
    expect(run.done).toBe(true);
    expect(run.errors).toEqual([]);
  });

  it('height_at is the float64 reference terrainHeight (within 1e-9) at 200 points, for three parameter sets', () => {
    const got = tagged('HEIGHTS ');
    expect(got.map((g) => g.name)).toEqual(cases.map((c) => c.name));
    for (const g of got) {
      const p = { ...defaults, ...cases.find((c) => c.name === g.name)!.params };
      const t = { center: p.center as [number, number], sigma: p.sigma as [number, number], amplitude: p.amplitude, base: p.base, noiseStrength: p.noise_strength, noiseScale: p.noise_scale, seed: p.seed };
      const worst = Math.max(...(g.heights as number[]).map((h, i) => Math.abs(h - terrainHeight(points[i]![0], points[i]![1], t))));
      expect(worst).toBeLessThan(1e-9);
    }
  });

  it("the shader's vertex heights are height_at within float32 bounds (2e-4) at every interior vertex", () => {
    // read back exactly: the probe writes the displaced height as three base-128 digits (steps of
    // 1.1e-5); the noise's float32 error (tests/shaders/noise.test.ts: ~3·8 ulp(|p|) per unit of
    // its slope) times noise_strength and the Gaussian's size stays below 1e-4 here
    const renders = tagged('RENDER ');
    expect(renders.length).toBe(2);
    for (const r of renders) {
      expect(r.vertices).toBeGreaterThan(30_000);
      expect(r.worst).toBeLessThan(2e-4);
    }
  });

  it('its optional collision follows height_at (HeightMapShape3D, within 5e-3 at vertices)', () => {
    const [collision] = tagged('COLLISION ');
    expect(collision!.hits).toBeGreaterThan(100);
    expect(collision!.worst_vertex).toBeLessThan(5e-3);
  });
});

describe("the pack's lake scene (addons/shoal/demo/lake.tscn)", () => {
  const SIZE = 384;
  const CLOCK = 2;
  let run: GodotSceneResult;
  beforeAll(async () => {
    run = await runGodotScene({ files: project('lake'), args: [`--clock=${CLOCK}`], width: SIZE, height: SIZE, timeoutMs: 150_000 });
  }, 180_000);

  it('runs in Godot 4.6 with no script or shader error', () => {
    expect(run.done).toBe(true);
    expect(run.errors).toEqual([]);
    writeFileSync('test-output/godot-lake.png', toPNG(sceneCanvas(run, 'frame')));
  });

  it("is the picture in the README (docs/images/godot-lake.png, made by this runtime)", () => {
    const committed = readPNG(readFileSync('docs/images/godot-lake.png'));
    expect(compareImages(sceneCanvas(run, 'frame'), committed, { threshold: 0.1 }).ssim).toBeGreaterThan(0.9);
  });

  describe("matches three.js's createLakeScene at the same camera and clock", () => {
    /** three.js's lake, linear light (float), rows top-down as the canvas. */
    function threeLake(options: LakeSceneOptions, hide: Array<'water' | 'terrain'> = [], setUp?: (lake: LakeScene) => void): FloatImage {
      const kit = createHeadlessRenderer({ width: SIZE, height: SIZE });
      const target = new THREE.WebGLRenderTarget(SIZE, SIZE, { type: THREE.FloatType });
      const lake = createLakeScene({ aspect: 1, time: CLOCK, ...options });
      for (const part of hide) lake[part].visible = false;
      setUp?.(lake);
      kit.renderer.setRenderTarget(target);
      kit.renderer.render(lake.scene, lake.camera);
      kit.renderer.setRenderTarget(null);
      const image = kit.readPixels(target, 'float32');
      lake.dispose();
      target.dispose();
      kit.dispose();
      return image;
    }
    const linearToSrgb = (c: number): number => (c <= 0.0031308 ? 12.92 * c : 1.055 * Math.max(c, 0) ** (1 / 2.4) - 0.055);
    type Region = 'sky' | 'terrain' | 'water';
    const REGIONS: Region[] = ['sky', 'terrain', 'water'];
    let truth: FloatImage;
    let label: Uint8Array;
    let transfer: Float64Array;
    /**
     * Which pixels of three's lake are sky, terrain or water: what the water changes (hidden: the
     * lake bed shows), and what the terrain adds to the sky alone. From below, where the water covers
     * what is sky without it, the water is asked first (`waterFirst`).
     */
    function labelsOf(options: LakeSceneOptions, lake: FloatImage, waterFirst = false): Uint8Array {
      const noWater = threeLake(options, ['water']);
      const skyOnly = threeLake(options, ['water', 'terrain']);
      const differ = (a: FloatImage, b: FloatImage, i: number, by: number): boolean =>
        Math.abs(a.data[i]! - b.data[i]!) + Math.abs(a.data[i + 1]! - b.data[i + 1]!) + Math.abs(a.data[i + 2]! - b.data[i + 2]!) > by;
      const out = new Uint8Array(SIZE * SIZE);
      for (let p = 0; p < SIZE * SIZE; p++) {
        const water = differ(lake, noWater, p * 4, 1e-3);
        out[p] = waterFirst && water ? 2 : !differ(noWater, skyOnly, p * 4, 1e-6) ? 0 : water ? 2 : 1;
      }
      return out;
    }
    beforeAll(() => {
      truth = threeLake({});
      label = labelsOf({}, truth);
      // Godot's output transfer, measured as the noise cross-check does: the canvas byte for each
      // ALBEDO level of an unshaded grey ramp, drawn through the lake's own viewport and environment
      // (lake_run.gd: level floor((x + ½)·256 / width) in column x; the median of each level).
      const ramp = sceneCanvas(run, 'ramp');
      const byLevel: number[][] = Array.from({ length: 256 }, () => []);
      for (let y = 0; y < SIZE; y++) for (let x = 0; x < SIZE; x++) byLevel[Math.floor(((x + 0.5) * 256) / SIZE)]!.push(ramp.data[(y * SIZE + x) * 4]!);
      transfer = Float64Array.from(byLevel, (values) => values.sort((a, b) => a - b)[values.length >> 1]!);
    }, 120_000);

    /** Per region, over pixels whose 3×3 neighbourhood is all that region (edges are antialiased differently): mean and 99th-percentile |canvas − expected| in output steps. */
    function errors(frame: RGBA8Image, expected: FloatImage, labels = label): Record<Region, { mean: number; p99: number; checked: number }> {
      const out = {} as Record<Region, { mean: number; p99: number; checked: number }>;
      REGIONS.forEach((region, r) => {
        const e: number[] = [];
        for (let y = 1; y < SIZE - 1; y++) {
          for (let x = 1; x < SIZE - 1; x++) {
            const p = y * SIZE + x;
            if (labels[p] !== r || [-SIZE - 1, -SIZE, -SIZE + 1, -1, 1, SIZE - 1, SIZE, SIZE + 1].some((d) => labels[p + d] !== r)) continue;
            for (let c = 0; c < 3; c++) {
              // three's linear light, encoded as Godot's shaders encode it, through the measured transfer
              const level = 255 * linearToSrgb(expected.data[p * 4 + c]!);
              const k = Math.floor(level);
              if (k < 0 || k >= 255 || transfer[k]! <= 2 || transfer[k + 1]! >= 253) continue; // crushed or saturated: unresolved
              e.push(Math.abs(frame.data[p * 4 + c]! - (transfer[k]! + (transfer[k + 1]! - transfer[k]!) * (level - k))));
            }
          }
        }
        e.sort((a, b) => a - b);
        out[region] = { mean: e.reduce((a, b) => a + b, 0) / e.length, p99: e[Math.floor(e.length * 0.99)]!, checked: e.length };
      });
      return out;
    }

    it('the transfer is measured: monotonic, black to white', () => {
      expect(transfer[0]).toBeLessThanOrEqual(2);
      expect(transfer[255]).toBeGreaterThanOrEqual(253);
      for (let k = 1; k < 256; k++) expect(transfer[k]).toBeGreaterThanOrEqual(transfer[k - 1]!);
    });

    // Tolerances, in output steps over each region's interior pixels. Sky: the same function on
    // the same rays, so only rounding (½ step each side and the transfer's ½; measured mean 0.27,
    // p99 0.6). Terrain: Godot's own lights through terrain.gdshader's Phong against three's, on
    // a mesh of the same resolution whose float32 heights and interpolated normals differ at the
    // last bits; the fine noise bump makes single pixels differ more (measured 0.55, p99 4.0).
    // Water: the same composite, but each engine's own mirror and refraction images (Godot's
    // SubViewport at half resolution with the terrain's discard, three's oblique-clipped pass;
    // Godot's screen texture with its mipmaps) under the ripples' distortion (measured 1.12,
    // p99 6.6). Shading Compatibility's encoded values as they are, as the pack did before it
    // decoded them, gives sky 10.0 and water 18.2; a black sun, terrain 33.
    const TOLERANCE: Record<Region, { mean: number; p99: number }> = { sky: { mean: 1, p99: 2 }, terrain: { mean: 1.5, p99: 8 }, water: { mean: 2.5, p99: 12 } };

    it('sky, terrain and water each within the stated tolerance', () => {
      const found = errors(sceneCanvas(run, 'frame'), truth);
      for (const region of REGIONS) {
        expect(found[region].checked).toBeGreaterThan(region === 'water' ? 50_000 : 100_000);
        expect(found[region].mean).toBeLessThanOrEqual(TOLERANCE[region].mean);
        expect(found[region].p99).toBeLessThanOrEqual(TOLERANCE[region].p99);
      }
    });

    describe('with absorption (issue 17: the same Beer–Lambert law over the same path in both engines)', () => {
      const SIGMA = [0.3, 0.6, 1.2] as const;
      let absorbed: GodotSceneResult;
      beforeAll(async () => {
        absorbed = await runGodotScene({ files: project('lake'), args: [`--clock=${CLOCK}`, `--absorption=${SIGMA.join(',')}`], width: SIZE, height: SIZE, timeoutMs: 150_000 });
      }, 180_000);

      it('matches three.js\'s lake with the same absorption within the water\'s tolerance, and fails without it', () => {
        expect(absorbed.done).toBe(true);
        expect(absorbed.errors).toEqual([]);
        const frame = sceneCanvas(absorbed, 'frame');
        const found = errors(frame, threeLake({ water: { absorption: [...SIGMA] } }));
        expect(found.water.checked).toBeGreaterThan(50_000);
        expect(found.water.mean).toBeLessThanOrEqual(TOLERANCE.water.mean);
        expect(found.water.p99).toBeLessThanOrEqual(TOLERANCE.water.p99);
        // against three's lake without absorption the water is far off: the law is what agrees
        expect(errors(frame, truth).water.mean).toBeGreaterThan(3 * TOLERANCE.water.mean);
      }, 120_000);
    });

    describe('with a soft shoreline (issue 17: the same fade by the same water depth in both engines)', () => {
      const WIDTH = 0.25;
      let soft: GodotSceneResult;
      beforeAll(async () => {
        soft = await runGodotScene({ files: project('lake'), args: [`--clock=${CLOCK}`, `--shoreline=${WIDTH}`], width: SIZE, height: SIZE, timeoutMs: 150_000 });
      }, 180_000);

      it("matches three.js's lake with the same shorelineWidth within the water's tolerance, over the lake and over the band, and the hard line does not", () => {
        expect(soft.done).toBe(true);
        expect(soft.errors).toEqual([]);
        const frame = sceneCanvas(soft, 'frame');
        const expected = threeLake({ water: { shorelineWidth: WIDTH } });
        const found = errors(frame, expected);
        // and over the band alone: the water pixels the fade changes in three's lake
        const band = Uint8Array.from(label, (l, p) => (l === 2 && [0, 1, 2].some((c) => Math.abs(expected.data[p * 4 + c]! - truth.data[p * 4 + c]!) > 2e-3) ? 2 : l === 2 ? 3 : l));
        const inBand = errors(frame, expected, band);
        const hardInBand = errors(frame, truth, band);
        // Over the lake, measured mean 1.65, p99 13.0: the water's mean tolerance, and a p99 of 16.
        // The fade turns the water's outermost ring (which the hard line's labels keep) into the
        // bed's own colour, terrain against terrain where each engine's depth test puts the
        // waterline: one pixel further in, the p99 was 9.5 (with the six-pixel fade).
        expect(found.water.checked).toBeGreaterThan(50_000);
        expect(found.water.mean).toBeLessThanOrEqual(TOLERANCE.water.mean);
        expect(found.water.p99).toBeLessThanOrEqual(16);
        // Over the band alone (14,703 channel values), measured mean 3.8, p99 17: it is where the
        // terrain meets the water, pixels whose waterline each engine's depth test places, so
        // held to 6.5; three's hard line there is 20.1 (5.2 times as far), which fails it.
        expect(inBand.water.checked).toBeGreaterThan(5_000);
        expect(inBand.water.mean).toBeLessThanOrEqual(6.5);
        expect(hardInBand.water.mean).toBeGreaterThan(6.5);
      }, 120_000);
    });

    describe("with other octave counts (ShoalWater.octaves, three.js's octaves)", () => {
      const frames: Record<number, GodotSceneResult> = {};
      beforeAll(async () => {
        for (const n of [1, 6]) frames[n] = await runGodotScene({ files: project('lake'), args: [`--clock=${CLOCK}`, `--octaves=${n}`], width: SIZE, height: SIZE, timeoutMs: 150_000 });
      }, 330_000);

      it.each([1, 6])("%i octaves match three.js's lake with the same octaves within the water's tolerance, and three's 3 do not", (n) => {
        const run = frames[n]!;
        expect(run.done).toBe(true);
        expect(run.errors).toEqual([]);
        const frame = sceneCanvas(run, 'frame');
        // measured: 1 octave mean 1.10 (p99 6.8), 6 octaves 1.04 (p99 6.2); against three's 3
        // octaves 8.84 and 4.43, which fail the water's tolerance
        const found = errors(frame, threeLake({ water: { octaves: n } }));
        expect(found.water.checked).toBeGreaterThan(50_000);
        expect(found.water.mean).toBeLessThanOrEqual(TOLERANCE.water.mean);
        expect(found.water.p99).toBeLessThanOrEqual(TOLERANCE.water.p99);
        expect(errors(frame, truth).water.mean).toBeGreaterThan(TOLERANCE.water.mean);
      }, 120_000);
    });

    describe('with shore foam (issue 17: the same foam in the same band in both engines)', () => {
      const [WIDTH, FOAM] = [0.25, 0.6] as const;
      let foamy: GodotSceneResult;
      beforeAll(async () => {
        foamy = await runGodotScene({ files: project('lake'), args: [`--clock=${CLOCK}`, `--shoreline=${WIDTH}`, `--foam=${FOAM}`], width: SIZE, height: SIZE, timeoutMs: 150_000 });
      }, 180_000);

      it("matches three.js's lake with the same foam over the foam's pixels, and the foamless shoreline does not", () => {
        expect(foamy.done).toBe(true);
        expect(foamy.errors).toEqual([]);
        const frame = sceneCanvas(foamy, 'frame');
        const expected = threeLake({ water: { shorelineWidth: WIDTH, shoreFoam: FOAM } });
        const foamless = threeLake({ water: { shorelineWidth: WIDTH } });
        // the water pixels the foam changes in three's lake
        const foam = Uint8Array.from(label, (l, p) => (l === 2 && [0, 1, 2].some((c) => Math.abs(expected.data[p * 4 + c]! - foamless.data[p * 4 + c]!) > 2e-3) ? 2 : l === 2 ? 3 : l));
        const found = errors(frame, expected);
        const inFoam = errors(frame, expected, foam);
        // Over the lake, measured mean 2.49: the shoreline's 1.65 and the foam's patches, white on
        // the water, whose edges each engine's waterline moves by a pixel. Over the foam's pixels
        // (5,754 channel values) measured mean 4.9, p99 70, held to 10; three's shoreline without
        // the foam is 75.9 there (15 times as far), which fails it.
        expect(found.water.mean).toBeLessThanOrEqual(3);
        expect(inFoam.water.checked).toBeGreaterThan(2_000);
        expect(inFoam.water.mean).toBeLessThanOrEqual(10);
        expect(errors(frame, foamless, foam).water.mean).toBeGreaterThan(50);
      }, 120_000);
    });

    describe("with caustics (issue 17: the same ripples focus the same sun on the same bed in both engines)", () => {
      const STRENGTH = 1;
      const [TURN, SHIFT] = [30, [3, -2]] as const;
      let focused: GodotSceneResult;
      let turned: GodotSceneResult;
      let oneOctave: GodotSceneResult;
      beforeAll(async () => {
        // the water hidden in both, so the bed is seen directly, not through each engine's refraction
        focused = await runGodotScene({ files: project('lake'), args: [`--clock=${CLOCK}`, `--caustics=${STRENGTH}`, '--hide-water'], width: SIZE, height: SIZE, timeoutMs: 150_000 });
        turned = await runGodotScene({ files: project('lake'), args: [`--clock=${CLOCK}`, `--caustics=${STRENGTH}`, '--hide-water', `--water-turn=${TURN}`, `--water-shift=${SHIFT.join(',')}`], width: SIZE, height: SIZE, timeoutMs: 150_000 });
        oneOctave = await runGodotScene({ files: project('lake'), args: [`--clock=${CLOCK}`, `--caustics=${STRENGTH}`, '--hide-water', '--octaves=1'], width: SIZE, height: SIZE, timeoutMs: 150_000 });
      }, 480_000);
      /** three's lake with the water hidden, its terrain's caustics under it (moved and turned as given), or none. */
      const threeBed = (caustics: boolean, move: (water: THREE.Object3D) => void = () => {}, time = CLOCK, octaves = 3): FloatImage =>
        threeLake({ time, water: { octaves } }, ['water'], (lake) => {
          move(lake.water);
          if (caustics) lake.terrain.setCaustics(lake.water, STRENGTH);
        });
      /** The bed: the pixels three's caustics change (inside the water's square, below its plane), as the 'water' region. */
      const bedOf = (lit: FloatImage, even: FloatImage): Uint8Array =>
        Uint8Array.from(label, (l, p) => ([0, 1, 2].some((c) => Math.abs(lit.data[p * 4 + c]! - even.data[p * 4 + c]!) > 1e-3) ? 2 : l === 2 ? 3 : l));

      it("ShoalTerrain's caustics match three's terrain.setCaustics over the bed within the terrain's tolerance, and the even light does not", () => {
        expect(focused.done).toBe(true);
        expect(focused.errors).toEqual([]);
        const frame = sceneCanvas(focused, 'frame');
        const expected = threeBed(true);
        const even = threeBed(false);
        const bed = bedOf(expected, even);
        const found = errors(frame, expected, bed);
        const unfocused = errors(frame, even, bed);
        // Measured over the bed's interior pixels (15,531 channel values): mean 0.43, p99 3.9 against
        // three's caustics; 2.2 (p99 9.0) against its even light; the land above, 0.55.
        expect(found.water.checked).toBeGreaterThan(10_000);
        expect(found.water.mean).toBeLessThanOrEqual(TOLERANCE.terrain.mean);
        expect(found.water.p99).toBeLessThanOrEqual(TOLERANCE.terrain.p99);
        expect(unfocused.water.mean).toBeGreaterThan(TOLERANCE.terrain.mean);
        // land above the water is lit evenly in both
        expect(found.terrain.mean).toBeLessThanOrEqual(TOLERANCE.terrain.mean);
        // and the comparison can fail: three's pattern 0.3 s later is as far off as the even light
        expect(errors(frame, threeBed(true, undefined, CLOCK + 0.3), bed).water.mean).toBeGreaterThan(TOLERANCE.terrain.mean);
      }, 120_000);

      it('follow a moved and turned water the same way (its plane frame, origin and square)', () => {
        expect(turned.done).toBe(true);
        expect(turned.errors).toEqual([]);
        const frame = sceneCanvas(turned, 'frame');
        const move = (water: THREE.Object3D): void => {
          water.rotation.y = (TURN * Math.PI) / 180;
          water.position.x += SHIFT[0];
          water.position.z += SHIFT[1];
        };
        const expected = threeBed(true, move);
        const bed = bedOf(expected, threeBed(false));
        const found = errors(frame, expected, bed);
        // measured mean 0.46 (p99 4.9) over 16,029 channel values; against the unmoved water's pattern 2.9
        expect(found.water.checked).toBeGreaterThan(10_000);
        expect(found.water.mean).toBeLessThanOrEqual(TOLERANCE.terrain.mean);
        expect(found.water.p99).toBeLessThanOrEqual(TOLERANCE.terrain.p99);
        // three's unmoved water's pattern is off: the frame is what agrees
        expect(errors(frame, threeBed(true), bed).water.mean).toBeGreaterThan(TOLERANCE.terrain.mean);
      }, 120_000);

      it("follow the water's octave count (ShoalWater.octaves)", () => {
        expect(oneOctave.done).toBe(true);
        expect(oneOctave.errors).toEqual([]);
        const frame = sceneCanvas(oneOctave, 'frame');
        const expected = threeBed(true, undefined, CLOCK, 1);
        const bed = bedOf(expected, threeBed(false, undefined, CLOCK, 1));
        const found = errors(frame, expected, bed);
        // measured mean 0.47 (p99 2.8) over 38,115 channel values; against three's pattern of the
        // water's 3 octaves 4.8, which fails it
        expect(found.water.checked).toBeGreaterThan(10_000);
        expect(found.water.mean).toBeLessThanOrEqual(TOLERANCE.terrain.mean);
        expect(found.water.p99).toBeLessThanOrEqual(TOLERANCE.terrain.p99);
        expect(errors(frame, threeBed(true), bed).water.mean).toBeGreaterThan(TOLERANCE.terrain.mean);
      }, 120_000);
    });

    describe("from below (three's underwater view: Snell's window, and the mirror of the lake bed)", () => {
      let under: GodotSceneResult;
      beforeAll(async () => {
        under = await runGodotScene({ files: project('lake'), args: [`--clock=${CLOCK}`, '--view=underwater'], width: SIZE, height: SIZE, timeoutMs: 150_000 });
      }, 180_000);

      it("matches three.js's lake seen from below within the water's tolerance", () => {
        expect(under.done).toBe(true);
        expect(under.errors).toEqual([]);
        const frame = sceneCanvas(under, 'frame');
        writeFileSync('test-output/godot-lake-underwater.png', toPNG(frame));
        const expected = threeLake({ view: 'underwater' });
        const found = errors(frame, expected, labelsOf({ view: 'underwater' }, expected, true));
        // every ray meets the surface first: the water is nearly the whole frame
        expect(found.water.checked).toBeGreaterThan(400_000);
        // Measured mean 1.63, p99 12.9: the water's mean tolerance, and a p99 of 16. From below, the
        // bank's silhouettes and their total reflection run along the whole waterline, inside the
        // water, each engine's mirror drawing them at half resolution: away from the 3.4% of pixels
        // within one of an edge of more than 16 levels in three's image the p99 is 9. With the
        // straight lookup from below (the water as seen from above) Godot's is 5.9 mean, p99 33.
        expect(found.water.mean).toBeLessThanOrEqual(TOLERANCE.water.mean);
        expect(found.water.p99).toBeLessThanOrEqual(16);
      }, 120_000);
    });

    describe('from below with absorption (issue 17: all the surface shows reaches the eye through the water between them)', () => {
      const SIGMA = [0.3, 0.6, 1.2] as const;
      let under: GodotSceneResult;
      beforeAll(async () => {
        under = await runGodotScene({ files: project('lake'), args: [`--clock=${CLOCK}`, '--view=underwater', `--absorption=${SIGMA.join(',')}`], width: SIZE, height: SIZE, timeoutMs: 150_000 });
      }, 180_000);

      it("matches three.js's lake seen from below with the same absorption, and fails against it without", () => {
        expect(under.done).toBe(true);
        expect(under.errors).toEqual([]);
        const frame = sceneCanvas(under, 'frame');
        const options: LakeSceneOptions = { view: 'underwater', water: { absorption: [...SIGMA] } };
        const expected = threeLake(options);
        const labels = labelsOf(options, expected, true);
        const found = errors(frame, expected, labels);
        // Measured mean 0.27, p99 2.3 over 437,772 channel values (the absorbed light is darker and
        // its edges' steps smaller than the plain view's from below, p99 12.9): the water's mean
        // tolerance, and a p99 of 8. Past the critical angle both absorb what the mirror shows over
        // its own distance to the surface too (Godot through mirror_reach.gdshader); without it
        // Godot's mean was 3.08, over the tolerance (shown)
        expect(found.water.checked).toBeGreaterThan(400_000);
        expect(found.water.mean).toBeLessThanOrEqual(TOLERANCE.water.mean);
        expect(found.water.p99).toBeLessThanOrEqual(8);
        // three's underwater lake without absorption (measured mean 38.6) is far off over the same pixels: the law over
        // the eye's path to the surface is what agrees
        expect(errors(frame, threeLake({ view: 'underwater' }), labels).water.mean).toBeGreaterThan(3 * TOLERANCE.water.mean);
      }, 120_000);

      describe('split into two coplanar waters side by side (each mirror draws its reach once)', () => {
        // Coplanar waters' mirrors share one eye, and a reach quad shows in every mirror at its eye:
        // one quad among them, on a layer of each mirror, or each mirror multiplies its alpha once a
        // water. The second half's mirror leaves out layer 1 (the scene is on layer 2 too), so the
        // one quad must be on both mirrors' lowest layers
        let split: GodotSceneResult;
        beforeAll(async () => {
          split = await runGodotScene({ files: project('lake'), args: [`--clock=${CLOCK}`, '--view=underwater', `--absorption=${SIGMA.join(',')}`, '--split-water'], width: SIZE, height: SIZE, timeoutMs: 150_000 });
        }, 180_000);

        it('draws the frame of the one water', () => {
          expect(split.done).toBe(true);
          expect(split.errors).toEqual([]);
          const [one, two] = [sceneCanvas(under, 'frame'), sceneCanvas(split, 'frame')];
          const steps: number[] = [];
          for (let i = 0; i < one.data.length; i += 4) for (let c = 0; c < 3; c++) steps.push(Math.abs(one.data[i + c]! - two.data[i + c]!));
          steps.sort((a, b) => a - b);
          const mean = steps.reduce((sum, v) => sum + v, 0) / steps.length;
          const p99 = steps[Math.floor(0.99 * (steps.length - 1))]!;
          // Measured: mean 0.011, p99 0 output steps (the largest, 21, along the seam). With each
          // water's quad drawn in both mirrors, as before, mean 0.76, p99 8 (shown, with both
          // mirrors on layer 1); with the one quad on the first water's layer only, p99 2 (shown)
          expect(mean).toBeLessThanOrEqual(0.1);
          expect(p99).toBeLessThanOrEqual(1);
        }, 120_000);
      });
    });

    describe('from below, the bed seen directly through the water (issue 17: the underwater view)', () => {
      // under the water, looking down the bank: the bed fills the view (the surface is out of it),
      // so only the underwater view absorbs what is seen
      const SIGMA = [0.08, 0.15, 0.3] as const;
      const EYE = [-8, -1, 8] as const;
      const AT = [-14, -3, 14] as const;
      let down: GodotSceneResult;
      beforeAll(async () => {
        down = await runGodotScene({ files: project('lake'), args: [`--clock=${CLOCK}`, `--camera=${[...EYE, ...AT].join(',')}`, `--absorption=${SIGMA.join(',')}`, '--water-priority=5'], width: SIZE, height: SIZE, timeoutMs: 150_000 });
      }, 180_000);

      it("matches three.js's underwater view of the bed, and fails against the bed unabsorbed", () => {
        expect(down.done).toBe(true);
        expect(down.errors).toEqual([]);
        const frame = sceneCanvas(down, 'frame');
        const aim = (lake: LakeScene) => {
          lake.camera.position.set(...EYE);
          lake.camera.lookAt(...AT);
          lake.camera.updateMatrixWorld();
        };
        const options: LakeSceneOptions = { water: { absorption: [...SIGMA] } };
        const expected = threeLake(options, [], aim);
        // the water changes every pixel here: the surface is where hiding it alone changes the frame
        const noSurface = threeLake(options, [], (lake) => {
          aim(lake);
          lake.water.surface.visible = false;
        });
        const [noWater, skyOnly] = [threeLake({}, ['water'], aim), threeLake({}, ['water', 'terrain'], aim)];
        const differ = (a: FloatImage, b: FloatImage, i: number): boolean => Math.abs(a.data[i]! - b.data[i]!) + Math.abs(a.data[i + 1]! - b.data[i + 1]!) + Math.abs(a.data[i + 2]! - b.data[i + 2]!) > 1e-6;
        const labels = Uint8Array.from({ length: SIZE * SIZE }, (_, p) => (differ(expected, noSurface, p * 4) ? 2 : differ(noWater, skyOnly, p * 4) ? 1 : 0));
        const found = errors(frame, expected, labels);
        // Measured: the bed mean 0.30, p99 0.90 output steps over 364,485 channel values; the surface
        // at the top of the view (total internal reflection: the mirrored bed, absorbed over its
        // own distance to the surface as well as the eye's) mean 0.52, p99 4.0 over 70,899 (without
        // the mirror's reach in Godot, 3.99: over the tolerance, shown)
        expect(found.terrain.checked).toBeGreaterThan(300_000);
        expect(found.terrain.mean).toBeLessThanOrEqual(TOLERANCE.terrain.mean);
        expect(found.terrain.p99).toBeLessThanOrEqual(TOLERANCE.terrain.p99);
        expect(found.water.checked).toBeGreaterThan(50_000);
        expect(found.water.mean).toBeLessThanOrEqual(TOLERANCE.water.mean);
        expect(found.water.p99).toBeLessThanOrEqual(TOLERANCE.water.p99);
        // three's view with the bed unabsorbed (as Godot drew it before its underwater view) is far
        // off over the same pixels (measured mean 16.3)
        expect(errors(frame, threeLake({}, ['water'], aim), labels).terrain.mean).toBeGreaterThan(3 * TOLERANCE.terrain.mean);
      }, 120_000);

      it("draws the underwater view just before the water, following the water's render_priority", () => {
        // the water's set to 5 while it draws (frame 5 of 30): its view follows, one below
        expect(down.prints.filter((line) => line.startsWith('SHOAL_PRIORITIES'))).toEqual(['SHOAL_PRIORITIES 5 4']);
      });
    });

    it('and the comparison can fail: another terrain seed, or the ripples 0.3 s on, break it', () => {
      const seed = errors(sceneCanvas(run, 'frame'), threeLake({ terrain: { seed: 2 } }));
      expect(seed.terrain.mean).toBeGreaterThan(3 * TOLERANCE.terrain.mean);
      const later = errors(sceneCanvas(run, 'frame'), threeLake({ time: CLOCK + 0.3 }));
      expect(later.water.p99).toBeGreaterThan(TOLERANCE.water.p99);
      expect(later.sky.mean).toBeLessThanOrEqual(TOLERANCE.sky.mean);
    }, 120_000);
  });
});

describe('the soft shoreline in a Godot scene, from 10 to 320 units (issue 17: no hard line at any distance)', () => {
  // as tests/three/shoreline.test.ts and the WebGPU page have it (tests/helpers/shoreRamp.ts): a
  // ramp bed rising out of flat, still water, a hard line and a 0.6-wide fade, from each distance.
  // Measured 22%, 18%, 23% and 21% at 10, 40, 160 and 320 units. With the fade's change of depth
  // per pixel from fwidth (one value per 2×2 quad, up to a fifth off its neighbour's) and over six
  // pixels, as before, 40 units stepped 38%; by central differences over six pixels, 10 units 30.4%
  const W = 96;
  const decode = (v: number): number => { const s = v / 255; return s <= 0.04045 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4; };
  let run: GodotSceneResult;
  beforeAll(async () => {
    run = await runGodotScene({ files: project('shore'), width: W, height: W, timeoutMs: 150_000 });
  }, 180_000);

  it('runs with no script or shader error', () => {
    expect(run.done).toBe(true);
    expect(run.errors).toEqual([]);
  });

  it.each([10, 40, 160, 320])('from %i units: the largest step across the shore and the band is under 30%% of the hard line\'s', (distance) => {
    const [hard, soft] = ['hard', 'soft'].map((look) => sceneImage(run, `${distance}-${look}.png`));
    expect([hard!.width, hard!.height]).toEqual([W, W]);
    const { before, after } = shoreSteps(shoreCamera(distance), W, Array.from(hard!.data, decode), Array.from(soft!.data, decode));
    expect(before).toBeGreaterThan(0.08);
    expect(after).toBeLessThan(0.3 * before);
  });
});

describe('bad values for the nodes\' properties', () => {
  let run: GodotSceneResult;
  beforeAll(async () => {
    run = await GodotHarness.runScene({ files: project('bad_input'), timeoutMs: 120_000 });
  }, 150_000);

  it('are refused with an error naming the property and its range, and the property keeps its value', () => {
    expect(run.done).toBe(true);
    const refused = [
      'ShoalWater.size must be > 0 on both axes', 'ShoalWater.ripple_scale must be > 0', 'ShoalWater.ripple_speed must be a finite number',
      'ShoalWater.ripple_strength must be in [0, 0.5]', 'ShoalWater.normal_strength must be in [0, 10]', 'ShoalWater.ior must be in [1, 4]',
      'ShoalWater.water_opacity must be in [0, 1]', 'ShoalWater.resolution_scale must be in (0, 1]', 'ShoalWater.clock must be a finite number of seconds',
      'ShoalWater.absorption must be a Vector3 with each channel in [0, 1000] per metre', 'ShoalWater.shoreline_width must be in [0, 1000] metres', 'ShoalWater.shore_foam must be in [0, 1]', 'ShoalWater.sun_direction must be a finite, non-zero Vector3', 'ShoalWater.shininess must be in [1, 10000]',
      'ShoalWater.specular_strength must be in [0, 100]', 'ShoalWater.octaves must be an integer in [1, 6]',
      'ShoalTerrain.size must be > 0', 'ShoalTerrain.segments must be in [1, 2048]', 'ShoalTerrain.noise_strength must be ≥ 0', 'ShoalTerrain.noise_scale must be > 0',
      'ShoalTerrain.caustics_strength must be in [0, 1]',
    ];
    for (const message of refused) expect(run.errors.filter((line) => line.includes(message))).toHaveLength(1);
    const { water, terrain } = resultOf(run);
    const defaults = (name: string): number => Number(new RegExp(`var ${name} := ([-0-9.e]+)`).exec(readFileSync(`${ADDON}/shoal_water.gd`, 'utf8'))![1]);
    expect(water!.slice(0, 10)).toEqual([40, 40, defaults('ripple_scale'), defaults('ripple_speed'), defaults('ripple_strength'), defaults('normal_strength'), defaults('ior'), defaults('water_opacity'), 0.5, 5]);
    expect(water!.slice(10)).toEqual([0, 0, 0, 0.45, 0.55, -0.7, defaults('shininess'), defaults('specular_strength'), defaults('octaves')].map((v) => expect.closeTo(v, 6)));
    expect(terrain).toEqual([160, 192, 0.45, 0.035, 1]);
    // and a clock set past the ripples' period wraps into it
    expect(resultOf(run).wrapped![0]).toBeCloseTo(1.5, 6);
  });
});

describe('what lies below the water stays out of the mirror (no oblique near plane in Godot)', () => {
  let run: GodotSceneResult;
  beforeAll(async () => {
    run = await runGodotScene({ files: project('clip'), timeoutMs: 120_000 });
  }, 150_000);
  const red = (image: RGBA8Image): number => {
    let count = 0;
    for (let k = 0; k < image.data.length; k += 4) if (image.data[k]! > 2 * image.data[k + 1]! + 20 && image.data[k]! > 2 * image.data[k + 2]! + 20) count++;
    return count;
  };

  it('runs with no error', () => {
    expect(run.done).toBe(true);
    expect(run.errors).toEqual([]);
  });

  it("a submerged object in the group is not reflected; out of the group, it shows in the water", () => {
    const clipped = sceneImage(run, 'clipped.png');
    const unclipped = sceneImage(run, 'unclipped.png');
    writeFileSync('test-output/godot-clip.png', toPNG(unclipped));
    expect(red(unclipped)).toBeGreaterThan(30);
    expect(red(clipped)).toBe(0);
  });

  it('ShoalTerrain is given the water plane, facing the camera (y = 0, normal +y)', () => {
    const plane = resultOf(run).terrainPlane!;
    expect(plane.map((v) => Math.round(v * 1e6) / 1e6)).toEqual([0, 1, 0, 0]);
  });
});
