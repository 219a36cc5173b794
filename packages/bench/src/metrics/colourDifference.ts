// Perceptual colour difference of 8-bit sRGB images: CIEDE2000 (Sharma, Wu & Dalal, "The CIEDE2000
// colour-difference formula", Color Res. Appl. 30(1), 2005) through culori, in CIELAB under D65
// (sRGB's white). A difference of ~1–2.5 is about one just-noticeable difference.
import { converter, differenceCiede2000, type Lab65 } from 'culori';

const toLab = converter('lab65');
const ciede2000 = differenceCiede2000();

/** CIELAB (D65) of each pixel of an RGBA8 sRGB image, as [L, a, b] triples. */
export function labOf(data: ArrayLike<number>, pixels: number): Float64Array {
  const lab = new Float64Array(pixels * 3);
  for (let k = 0; k < pixels; k++) {
    const c = toLab({ mode: 'rgb', r: data[k * 4]! / 255, g: data[k * 4 + 1]! / 255, b: data[k * 4 + 2]! / 255 });
    lab[k * 3] = c.l;
    lab[k * 3 + 1] = c.a;
    lab[k * 3 + 2] = c.b;
  }
  return lab;
}

const _a: Lab65 = { mode: 'lab65', l: 0, a: 0, b: 0 };
const _b: Lab65 = { mode: 'lab65', l: 0, a: 0, b: 0 };

/** CIEDE2000 between two CIELAB colours given as [L, a, b] at offsets i and j of two arrays. */
export function deltaE2000(labA: ArrayLike<number>, i: number, labB: ArrayLike<number>, j: number): number {
  _a.l = labA[i]!;
  _a.a = labA[i + 1]!;
  _a.b = labA[i + 2]!;
  _b.l = labB[j]!;
  _b.a = labB[j + 1]!;
  _b.b = labB[j + 2]!;
  return ciede2000(_a, _b);
}
