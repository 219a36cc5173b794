// Whole Godot scenes in the real engine (Godot 4.6's web export in headless Chromium): the pack's
// nodes and shaders in scenes of Godot's own nodes, built by runGodotScene from text scenes and
// GDScript in tests/godot/scenes/ and the addon as a user drops it into res://addons/shoal/.
import { readdirSync, readFileSync, mkdirSync, writeFileSync } from 'node:fs';
import { runGodotScene, sceneImage, toPNG, type GodotSceneResult, type PackFile, type RGBA8Image } from '@shoal/testkit';

const ADDON = 'shaders/godot/addons/shoal';
const SCENES = 'tests/godot/scenes';

/** The addon as res://addons/shoal/, and one of the test scenes as res://main.tscn with its script. */
function project(scene: string): PackFile[] {
  const addon = readdirSync(ADDON).map((file) => ({ path: `res://addons/shoal/${file}`, data: readFileSync(`${ADDON}/${file}`) }));
  const own = readdirSync(SCENES).filter((file) => file.endsWith('.gd')).map((file) => ({ path: `res://${file}`, data: readFileSync(`${SCENES}/${file}`) }));
  return [...addon, ...own, { path: 'res://main.tscn', data: readFileSync(`${SCENES}/${scene}.tscn`) }];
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

  it('shows the marker where the camera projects it, and its reflection where the camera projects its mirror image', () => {
    const result = resultOf(run);
    const withMarker = sceneImage(run, 'with.png');
    const without = sceneImage(run, 'without.png');
    writeFileSync('test-output/godot-mirror.png', toPNG(withMarker));
    // the water line lies between the two: split the difference there
    const split = (result.marker![1]! + result.reflection![1]!) / 2;
    // the reflection is weighed by the Fresnel reflectance (~0.05 at this angle): a fainter blob
    const [marker, reflection] = blobs(withMarker, without, [60, 6], split);
    // the marker itself first: a check of the test's own geometry
    expect(marker!.count).toBeGreaterThan(30);
    expect(Math.hypot(marker!.x - result.marker![0]!, marker!.y - result.marker![1]!)).toBeLessThan(1.5);
    // its reflection: where the mirror law puts it, within 2 px (the mirror is sampled bilinearly)
    expect(reflection!.count).toBeGreaterThan(15);
    expect(Math.hypot(reflection!.x - result.reflection![0]!, reflection!.y - result.reflection![1]!)).toBeLessThan(2);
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
    let changed = 0;
    for (let k = 0; k < before.data.length; k += 4) if (Math.abs(before.data[k]! - after.data[k]!) > 20) changed++;
    // the water (red now, and mostly its own colour) covers about half the frame
    expect(changed).toBeGreaterThan(0.2 * before.width * before.height);
  });

  it('grows no object, resource, node or video-memory counter between frame 100 and frame 1,000', () => {
    const { at100, atEnd } = resultOf(run);
    expect(atEnd).toEqual(at100);
  });
});
