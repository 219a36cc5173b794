import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { compareImages, readPNG, savePNG, toPNG, toRGBA8, type RGBA8Image } from '@shoal/testkit';
import { seededRandom } from '../helpers/random';

function noiseImage(width: number, height: number, seed: number): RGBA8Image {
  const random = seededRandom(seed);
  const data = new Uint8Array(width * height * 4);
  for (let i = 0; i < data.length; i++) data[i] = i % 4 === 3 ? 255 : Math.floor(random() * 256);
  return { width, height, data };
}

describe('compareImages', () => {
  const a = noiseImage(64, 48, 1);

  it('finds identical images identical', () => {
    const result = compareImages(a, { ...a, data: a.data.slice() });
    expect(result.mismatched).toBe(0);
    expect(result.ratio).toBe(0);
    expect(result.ssim).toBeCloseTo(1, 6);
  });

  it('counts exactly the pixels that were changed, and lowers SSIM', () => {
    const b = { ...a, data: a.data.slice() };
    for (let p = 0; p < 100; p++) {
      const i = (p * 31) * 4;
      b.data[i] = 255 - b.data[i]!;
      b.data[i + 1] = 255 - b.data[i + 1]!;
      b.data[i + 2] = 255 - b.data[i + 2]!;
    }
    const result = compareImages(a, b, { includeAA: true, threshold: 0 });
    expect(result.mismatched).toBe(100);
    expect(result.ratio).toBeCloseTo(100 / (64 * 48), 9);
    expect(result.ssim).toBeLessThan(0.99);
    const diff = readPNG(result.diffPNG);
    expect([diff.width, diff.height]).toEqual([64, 48]);
  });

  it('rejects different sizes and a bad threshold', () => {
    expect(() => compareImages(a, noiseImage(64, 47, 2))).toThrow(/sizes differ \(64×48 vs 64×47\)/);
    expect(() => compareImages(a, a, { threshold: 2 })).toThrow(/threshold must be in \[0, 1\]/);
  });
});

describe('PNG', () => {
  it('round-trips through savePNG and readPNG', () => {
    const image = noiseImage(17, 9, 3);
    const path = savePNG(join(mkdtempSync(join(tmpdir(), 'shoal-')), 'sub', 'x.png'), image);
    const back = readPNG(path);
    expect(back.width).toBe(17);
    expect(Array.from(back.data)).toEqual(Array.from(image.data));
    expect(readFileSync(path).subarray(1, 4).toString()).toBe('PNG');
  });

  it('converts float images by clamping to [0,1] without a colour-space change', () => {
    const rgba = toRGBA8({ width: 1, height: 1, data: new Float32Array([-1, 0.5, 2, Number.NaN]) });
    expect(Array.from(rgba.data)).toEqual([0, 128, 255, 0]);
    expect(() => toPNG({ width: 2, height: 2, data: new Uint8Array(3) })).toThrow(/expected width·height·4 = 16/);
  });
});
