import { compareImages, type RGBA8Image } from '@shoal/testkit';
import { deltaE2000, labOf } from './colourDifference.js';

/** Error figures of one region of an image against the reference. */
export interface RegionScore {
  /** Mean CIEDE2000 (the ranking metric). */
  deltaE: number;
  /** 95th percentile of CIEDE2000. */
  deltaE95: number;
  /** Mean absolute error per channel, 0–1. */
  mae: number;
  pixels: number;
}

export interface ImageScore {
  frame: RegionScore;
  water: RegionScore;
  /** Secondary: SSIM of the water region (everything else mid-grey). Ranks poorly: see docs/bench. */
  waterSSIM: number;
}

function percentile(values: Float64Array, p: number): number {
  if (values.length === 0) return 0;
  const sorted = Float64Array.from(values).sort();
  return sorted[Math.min(sorted.length - 1, Math.floor(p * sorted.length))]!;
}

/**
 * Scores images against one reference: CIEDE2000 (mean and 95th percentile) and MAE over the
 * whole frame and over the reference's water pixels, SSIM of the water as a secondary figure.
 * The reference's CIELAB is computed once.
 */
export class ImageScorer {
  private readonly referenceLab: Float64Array;
  private readonly waterCount: number;

  constructor(private readonly reference: RGBA8Image, private readonly waterMask: Uint8Array) {
    this.referenceLab = labOf(reference.data, reference.width * reference.height);
    this.waterCount = waterMask.reduce((sum, v) => sum + (v ? 1 : 0), 0);
  }

  score(image: RGBA8Image): ImageScore {
    const n = this.reference.width * this.reference.height;
    if (image.width * image.height !== n) throw new RangeError(`ImageScorer: image is ${image.width}×${image.height}, the reference ${this.reference.width}×${this.reference.height}`);
    const lab = labOf(image.data, n);
    const frame = new Float64Array(n);
    const water = new Float64Array(this.waterCount);
    let frameAbs = 0;
    let waterAbs = 0;
    let w = 0;
    for (let k = 0; k < n; k++) {
      const d = deltaE2000(lab, k * 3, this.referenceLab, k * 3);
      let abs = 0;
      for (let c = 0; c < 3; c++) abs += Math.abs(image.data[k * 4 + c]! - this.reference.data[k * 4 + c]!) / 255;
      frame[k] = d;
      frameAbs += abs;
      if (this.waterMask[k]) {
        water[w++] = d;
        waterAbs += abs;
      }
    }
    const region = (values: Float64Array, abs: number): RegionScore => ({
      deltaE: values.reduce((sum, v) => sum + v, 0) / Math.max(values.length, 1),
      deltaE95: percentile(values, 0.95),
      mae: abs / (3 * Math.max(values.length, 1)),
      pixels: values.length,
    });
    return { frame: region(frame, frameAbs), water: region(water, waterAbs), waterSSIM: this.waterSSIM(image) };
  }

  private waterSSIM(image: RGBA8Image): number {
    const keep = (source: RGBA8Image): RGBA8Image => {
      const data = new Uint8Array(source.data);
      for (let k = 0; k < this.waterMask.length; k++) if (!this.waterMask[k]) data.set([128, 128, 128, 255], k * 4);
      return { width: source.width, height: source.height, data };
    };
    return compareImages(keep(image), keep(this.reference)).ssim;
  }
}
