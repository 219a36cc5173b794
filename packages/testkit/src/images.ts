import { readFileSync, writeFileSync, mkdirSync } from 'node:fs';
import { dirname } from 'node:path';
import pngjs from 'pngjs';

/** Top-down RGBA pixels, 8 bits per channel. */
export interface RGBA8Image {
  width: number;
  height: number;
  data: Uint8Array;
}

/** Top-down RGBA pixels, float32 per channel (linear values as stored in the target). */
export interface FloatImage {
  width: number;
  height: number;
  data: Float32Array;
}

export type Image = RGBA8Image | FloatImage;

/** Flips rows in place: GL reads bottom-up, images are top-down. */
export function flipRows<T extends Uint8Array | Float32Array>(data: T, width: number, height: number): T {
  const row = width * 4;
  const scratch = data.slice(0, row) as T;
  for (let top = 0, bottom = height - 1; top < bottom; top++, bottom--) {
    scratch.set(data.subarray(top * row, top * row + row));
    data.copyWithin(top * row, bottom * row, bottom * row + row);
    data.set(scratch, bottom * row);
  }
  return data;
}

/** 8-bit copy of an image; float channels are clamped to [0,1] and rounded (no colour-space change). */
export function toRGBA8(image: Image): RGBA8Image {
  if (image.data instanceof Uint8Array) return image as RGBA8Image;
  const out = new Uint8Array(image.data.length);
  for (let i = 0; i < out.length; i++) {
    const v = image.data[i] ?? 0;
    out[i] = Number.isNaN(v) ? 0 : Math.round(Math.min(1, Math.max(0, v)) * 255);
  }
  return { width: image.width, height: image.height, data: out };
}

/** PNG file contents of an image (float images go through toRGBA8). */
export function toPNG(image: Image): Buffer {
  const rgba = toRGBA8(image);
  if (rgba.data.length !== rgba.width * rgba.height * 4) {
    throw new RangeError(`image data has ${rgba.data.length} bytes, expected width·height·4 = ${rgba.width * rgba.height * 4}`);
  }
  return pngjs.PNG.sync.write({ width: rgba.width, height: rgba.height, data: Buffer.from(rgba.data.buffer, rgba.data.byteOffset, rgba.data.byteLength) } as pngjs.PNG);
}

/** Writes an image as PNG, creating the folder; returns the path. */
export function savePNG(path: string, image: Image): string {
  mkdirSync(dirname(path), { recursive: true });
  writeFileSync(path, toPNG(image));
  return path;
}

/** Reads a PNG (a path or its bytes) as top-down RGBA8. */
export function readPNG(source: string | Buffer): RGBA8Image {
  const png = pngjs.PNG.sync.read(typeof source === 'string' ? readFileSync(source) : source);
  return { width: png.width, height: png.height, data: new Uint8Array(png.data.buffer, png.data.byteOffset, png.data.byteLength) };
}
