import pixelmatch from 'pixelmatch';
import { ssim } from 'ssim.js';
import { toPNG, toRGBA8, type Image } from './images.js';

export interface CompareOptions {
  /** pixelmatch's per-pixel colour threshold in [0,1] (YIQ distance); default 0.1. */
  threshold?: number;
  /** Count anti-aliased pixels as differences too; default false (pixelmatch's choice). */
  includeAA?: boolean;
}

export interface ImageComparison {
  /** Pixels that differ beyond the threshold. */
  mismatched: number;
  /** mismatched / total pixels. */
  ratio: number;
  /** Mean structural similarity (1 = identical). */
  ssim: number;
  /** A PNG that marks the differing pixels in red over a faded copy of `a`. */
  diffPNG: Buffer;
}

export function compareImages(a: Image, b: Image, options: CompareOptions = {}): ImageComparison {
  if (a.width !== b.width || a.height !== b.height) {
    throw new RangeError(`compareImages: sizes differ (${a.width}×${a.height} vs ${b.width}×${b.height})`);
  }
  const threshold = options.threshold ?? 0.1;
  if (!(threshold >= 0 && threshold <= 1)) {
    throw new RangeError(`compareImages: threshold must be in [0, 1], got ${String(options.threshold)}`);
  }
  const left = toRGBA8(a);
  const right = toRGBA8(b);
  const { width, height } = left;
  const diff = new Uint8Array(width * height * 4);
  const mismatched = pixelmatch(left.data, right.data, diff, width, height, {
    threshold,
    includeAA: options.includeAA ?? false,
  });
  const similarity = ssim(
    { data: new Uint8ClampedArray(left.data.buffer, left.data.byteOffset, left.data.byteLength), width, height },
    { data: new Uint8ClampedArray(right.data.buffer, right.data.byteOffset, right.data.byteLength), width, height },
  ).mssim;
  return { mismatched, ratio: mismatched / (width * height), ssim: similarity, diffPNG: toPNG({ width, height, data: diff }) };
}
