// The sweep: every configuration renders the same lake, camera and resolution in one process;
// timings are interleaved (A B C … A B C …, after warm-up rounds) and reduced to medians, and each
// image is compared with the float64 reference on the water pixels.
import { cpus } from 'node:os';
import { compareImages, type HeadlessRenderer, type RGBA8Image } from '@shoal/testkit';
import { build, configurations, type Built, type Configuration } from './scenes.js';

export interface Measurement {
  name: string;
  kind: Configuration['kind'];
  options: Record<string, unknown>;
  medianMs: number;
  ratioToFloor: number;
  ssim: number;
  meanAbsoluteError: number;
  visibleShare: number;
  drawCalls: number;
}

/** One frame, waited for: a 1-pixel readback makes the GPU finish before the clock stops. */
function frame(kit: HeadlessRenderer, built: Built): number {
  const start = performance.now();
  kit.renderer.render(built.lake.scene, built.lake.camera);
  kit.readPixels(null, 'rgba8', { x: 0, y: 0, width: 1, height: 1 });
  return performance.now() - start;
}

const median = (values: number[]): number => {
  const sorted = [...values].sort((a, b) => a - b);
  const mid = sorted.length >> 1;
  return sorted.length % 2 ? sorted[mid]! : (sorted[mid - 1]! + sorted[mid]!) / 2;
};

/** Errors on the reference's water pixels: mean absolute error (0–1), share over 8/255 in any channel. */
function waterErrors(image: RGBA8Image, reference: RGBA8Image, mask: Uint8Array): { mae: number; visible: number } {
  let sum = 0;
  let over = 0;
  let count = 0;
  for (let k = 0; k < mask.length; k++) {
    if (!mask[k]) continue;
    let worst = 0;
    for (let c = 0; c < 3; c++) {
      const d = Math.abs(image.data[k * 4 + c]! - reference.data[k * 4 + c]!);
      sum += d / 255;
      worst = Math.max(worst, d);
    }
    if (worst > 8) over++;
    count++;
  }
  return { mae: sum / (3 * Math.max(count, 1)), visible: over / Math.max(count, 1) };
}

/** SSIM of the water region only: both images with everything but the water set to mid-grey. */
function waterSSIM(image: RGBA8Image, reference: RGBA8Image, mask: Uint8Array): number {
  const keep = (source: RGBA8Image): RGBA8Image => {
    const data = new Uint8Array(source.data);
    for (let k = 0; k < mask.length; k++) if (!mask[k]) data.set([128, 128, 128, 255], k * 4);
    return { width: source.width, height: source.height, data };
  };
  return compareImages(keep(image), keep(reference)).ssim;
}

export interface SweepOptions {
  kit: HeadlessRenderer;
  reference: RGBA8Image;
  waterMask: Uint8Array;
  time: number;
  rounds: number;
  warmup: number;
  quick: boolean;
  log?: (line: string) => void;
}

export function waterMetrics(image: RGBA8Image, reference: RGBA8Image, mask: Uint8Array): { ssim: number; mae: number; visible: number } {
  const { mae, visible } = waterErrors(image, reference, mask);
  return { ssim: waterSSIM(image, reference, mask), mae, visible };
}

export function runSweep(options: SweepOptions): Measurement[] {
  const { kit, reference, waterMask } = options;
  const aspect = reference.width / reference.height;
  const built = configurations(options.quick).map((config) => build(config, aspect, options.time));
  const times = built.map(() => [] as number[]);
  for (let round = 0; round < options.warmup + options.rounds; round++) {
    built.forEach((b, i) => {
      const ms = frame(kit, b);
      if (round >= options.warmup) times[i]!.push(ms);
    });
    options.log?.(`round ${round + 1}/${options.warmup + options.rounds}`);
  }
  const floor = median(times[0]!);
  const results = built.map((b, i): Measurement => {
    kit.renderer.info.autoReset = false;
    kit.renderer.info.reset();
    kit.renderer.render(b.lake.scene, b.lake.camera);
    const drawCalls = kit.renderer.info.render.calls;
    kit.renderer.info.autoReset = true;
    const image = kit.readPixels();
    const { mae, visible } = waterErrors(image, reference, waterMask);
    return {
      name: b.config.name,
      kind: b.config.kind,
      options: { ...(b.config.water ?? {}), ...(b.config.segments ? { segments: b.config.segments } : {}), ...(b.config.peer ? { peer: b.config.peer } : {}) },
      medianMs: median(times[i]!),
      ratioToFloor: median(times[i]!) / floor,
      ssim: waterSSIM(image, reference, waterMask),
      meanAbsoluteError: mae,
      visibleShare: visible,
      drawCalls,
    };
  });
  for (const b of built) {
    b.peer?.dispose();
    b.lake.dispose();
  }
  return results;
}

/** Where the numbers came from: never mix ratios from different devices. */
export function deviceRecord(kit: HeadlessRenderer): Record<string, unknown> {
  const caps = kit.capabilities();
  return {
    backend: 'headless-gl (ANGLE → Mesa under Xvfb)',
    glVersion: caps.version,
    glRenderer: caps.renderer,
    glVendor: caps.vendor,
    cpu: cpus()[0]?.model ?? 'unknown',
    cores: cpus().length,
    node: process.version,
    platform: `${process.platform} ${process.arch}`,
  };
}
