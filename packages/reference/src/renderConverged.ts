// Ground truth that says how true it is: each pixel is the integral of the model over its
// footprint, estimated twice, by two independent stratified sample sets; pixels whose two estimates
// disagree are sampled again, four times as densely, until the sets agree within the bounds on the
// water (mean and 99th percentile of their difference, in 8-bit sRGB steps) or the sample budget is
// spent. The image is the mean of the two sets; its residual is reported, not assumed.
import { createHash } from 'node:crypto';
import { existsSync, mkdirSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { availableParallelism } from 'node:os';
import { join } from 'node:path';
import { Worker } from 'node:worker_threads';
import type { ReferenceImage, ReferenceScene } from './LakeReference.js';

export interface ConvergenceOptions {
  /** The largest mean difference of the two sets over the water pixels, sRGB 0–1. Default 0.5/255. */
  meanBound?: number;
  /** The largest 99th-percentile difference over the water pixels, sRGB 0–1. Default 1/255. */
  p99Bound?: number;
  /** Samples per axis per set in the first pass. Default 2 (4 a set). */
  startSamples?: number;
  /** The most samples per axis per set. Default 32 (1024 a set). */
  maxSamples?: number;
  /** Worker threads; default every core. */
  workers?: number;
  /** Cells of the ray-march height grid; default 1024. */
  gridCells?: number;
  /** Where traced images are kept, keyed by a hash of the scene and these options; null: no cache. */
  cacheDir?: string | null;
  /** Told the progress: pass, samples, share done. */
  progress?: (state: { pass: number; samples: number; done: number; total: number }) => void;
}

/** How far the image can be from the model's integral: the two sample sets' disagreement. */
export interface Residual {
  /** Mean over the water pixels of |A − B| (channel mean, sRGB 0–1). */
  waterMean: number;
  waterP99: number;
  /** The same over every pixel. */
  frameMean: number;
  frameP99: number;
  /** Whether the water met both bounds. */
  converged: boolean;
  meanBound: number;
  p99Bound: number;
  /** Samples per pixel (both sets), the least and the most used. */
  samplesMin: number;
  samplesMax: number;
  /** Rays traced in all (primary rays; each spawns its reflected and refracted ones). */
  samples: number;
}

export interface ConvergedImage extends ReferenceImage {
  residual: Residual;
  /** Whether it came from the cache. */
  cached: boolean;
  /** Seconds spent tracing it (when it was traced). */
  seconds: number;
}

const encode = (v: number): number => {
  const c = Math.min(1, Math.max(0, v));
  return c <= 0.0031308 ? 12.92 * c : 1.055 * c ** (1 / 2.4) - 0.055;
};

function percentile(values: Float64Array, p: number): number {
  if (values.length === 0) return 0;
  const sorted = Float64Array.from(values).sort();
  return sorted[Math.min(sorted.length - 1, Math.floor(p * sorted.length))]!;
}

/** A hash of the tracer's own built code: a change to the model invalidates every cached image. */
let modelHash: string | null = null;
function modelSourceHash(): string {
  if (modelHash) return modelHash;
  const hash = createHash('sha256');
  const here = new URL('.', import.meta.url);
  for (const file of readdirSync(here).filter((f) => f.endsWith('.js')).sort()) hash.update(file).update(readFileSync(new URL(file, here)));
  modelHash = hash.digest('hex');
  return modelHash;
}

/** A fixed pool of tracing workers, each with its own LakeReference. */
class TracerPool {
  private readonly workers: Worker[];
  private readonly ready: Promise<unknown>[];

  constructor(scene: ReferenceScene, gridCells: number, width: number, height: number, count: number) {
    const script = new URL('../worker/converged-worker.mjs', import.meta.url);
    this.workers = Array.from({ length: count }, () => new Worker(script, { workerData: { scene, gridCells, width, height } }));
    this.ready = this.workers.map((worker) => new Promise((resolve, reject) => {
      worker.once('message', resolve);
      worker.once('error', reject);
    }));
  }

  /** Traces `pixels` at n × n per set, in batches spread over the workers; onBatch(out, batch) as each returns. */
  async trace(pixels: Int32Array, n: number, pass: number, onBatch: (out: Float64Array, batch: Int32Array) => void): Promise<void> {
    await Promise.all(this.ready);
    const batchSize = Math.max(16, Math.ceil(256 / (n * n)));
    let next = 0;
    const work = async (worker: Worker): Promise<void> => {
      while (next < pixels.length) {
        const batch = pixels.slice(next, next + batchSize);
        next += batchSize;
        const out = await new Promise<Float64Array>((resolve, reject) => {
          const onMessage = (message: { out: Float64Array }): void => {
            worker.off('error', onError);
            resolve(message.out);
          };
          const onError = (error: Error): void => {
            worker.off('message', onMessage);
            reject(error);
          };
          worker.once('message', onMessage);
          worker.once('error', onError);
          worker.postMessage({ id: next, pixels: batch, n, pass });
        });
        onBatch(out, batch);
      }
    };
    await Promise.all(this.workers.map(work));
  }

  async close(): Promise<void> {
    await Promise.all(this.workers.map((worker) => worker.terminate()));
  }
}

interface CacheEntry {
  width: number;
  height: number;
  residual: Residual;
  linear: string;
  waterMask: string;
}

/** The model's integral over each pixel of a width × height view, to the stated convergence. */
export async function renderConverged(scene: ReferenceScene, width: number, height: number, options: ConvergenceOptions = {}): Promise<ConvergedImage> {
  const meanBound = options.meanBound ?? 0.5 / 255;
  const p99Bound = options.p99Bound ?? 1 / 255;
  const startSamples = options.startSamples ?? 2;
  const maxSamples = options.maxSamples ?? 32;
  const gridCells = options.gridCells ?? 1024;
  const key = createHash('sha256').update(JSON.stringify({ model: modelSourceHash(), scene, width, height, meanBound, p99Bound, startSamples, maxSamples, gridCells })).digest('hex').slice(0, 32);
  const cacheFile = options.cacheDir ? join(options.cacheDir, `reference-${key}.json`) : null;
  if (cacheFile && existsSync(cacheFile)) {
    const entry = JSON.parse(readFileSync(cacheFile, 'utf8')) as CacheEntry;
    const linear = new Float64Array(new Uint8Array(Buffer.from(entry.linear, 'base64')).buffer);
    return { width, height, linear, waterMask: new Uint8Array(Buffer.from(entry.waterMask, 'base64')), residual: entry.residual, cached: true, seconds: 0 };
  }

  const started = Date.now();
  const count = width * height;
  const a = new Float64Array(count * 3);
  const b = new Float64Array(count * 3);
  const waterMask = new Uint8Array(count);
  const samplesPerSet = new Uint32Array(count);
  const difference = new Float64Array(count);
  const pool = new TracerPool(scene, gridCells, width, height, Math.max(1, Math.min(options.workers ?? availableParallelism(), 64)));
  let pending = Int32Array.from({ length: count }, (_, k) => k);
  let n = startSamples;
  let samples = 0;
  let residual: Residual;
  try {
    for (let pass = 0; ; pass++) {
      let done = 0;
      await pool.trace(pending, n, pass, (out, batch) => {
        batch.forEach((pixel, k) => {
          a.set(out.subarray(k * 7, k * 7 + 3), pixel * 3);
          b.set(out.subarray(k * 7 + 3, k * 7 + 6), pixel * 3);
          if (pass === 0) waterMask[pixel] = out[k * 7 + 6]!;
          samplesPerSet[pixel] = n * n;
          let d = 0;
          for (let c = 0; c < 3; c++) d += Math.abs(encode(a[pixel * 3 + c]!) - encode(b[pixel * 3 + c]!));
          difference[pixel] = d / 3;
        });
        samples += 2 * n * n * batch.length;
        done += batch.length;
        options.progress?.({ pass, samples: n * n, done, total: pending.length });
      });
      const water = difference.filter((_, k) => waterMask[k] === 1);
      const waterMean = water.reduce((sum, v) => sum + v, 0) / Math.max(1, water.length);
      const waterP99 = percentile(water, 0.99);
      const converged = waterMean <= meanBound && waterP99 <= p99Bound;
      const spread = samplesPerSet.reduce((range, v) => [Math.min(range[0]!, v), Math.max(range[1]!, v)], [Infinity, 0]);
      residual = {
        waterMean,
        waterP99,
        frameMean: difference.reduce((sum, v) => sum + v, 0) / count,
        frameP99: percentile(difference, 0.99),
        converged,
        meanBound,
        p99Bound,
        samplesMin: 2 * spread[0]!,
        samplesMax: 2 * spread[1]!,
        samples,
      };
      if (converged || n * 2 > maxSamples) break;
      // sample again, four times as densely, where the two sets still disagree by more than the mean bound
      pending = Int32Array.from(difference.reduce<number[]>((list, d, k) => (d > meanBound ? (list.push(k), list) : list), []));
      if (pending.length === 0) break;
      n *= 2;
    }
  } finally {
    await pool.close();
  }
  const linear = new Float64Array(count * 3);
  for (let i = 0; i < linear.length; i++) linear[i] = (a[i]! + b[i]!) / 2;
  const image: ConvergedImage = { width, height, linear, waterMask, residual: residual!, cached: false, seconds: (Date.now() - started) / 1000 };
  if (cacheFile) {
    mkdirSync(options.cacheDir!, { recursive: true });
    const entry: CacheEntry = { width, height, residual: residual!, linear: Buffer.from(linear.buffer).toString('base64'), waterMask: Buffer.from(waterMask).toString('base64') };
    writeFileSync(cacheFile, JSON.stringify(entry));
  }
  return image;
}
