import { mkdirSync, writeFileSync } from 'node:fs';
import { resolveChunks } from '@shoal/shaders';
import { useEvaluator } from '../helpers/gpu';
import { randomInputs } from '../helpers/random';
import { deviation, EPS32 } from '../helpers/tolerance';
import { fresnelExact, schlickCorrected, schlickNaive } from '@shoal/reference';

const gpu = useEvaluator();
const source = resolveChunks(['optics/fresnel-exact.glsl', 'optics/fresnel-schlick.glsl']);
const AIR = 1.0;
const WATER = 1.333;
const CRITICAL_COS = Math.sqrt(1 - (AIR / WATER) ** 2); // cos of the critical angle, water → air (48.6°)

// x = (cosθ, n1, n2): both directions and random index pairs in [1, 2.5].
function inputs(): Float32Array {
  const random = randomInputs(30_000, [[0, 1], [1, 2.5], [1, 2.5]], 23);
  for (let i = 0; i < 10_000; i++) {
    random[i * 4 + 1] = i % 2 ? AIR : WATER;
    random[i * 4 + 2] = i % 2 ? WATER : AIR;
  }
  return random;
}

function evaluate(expression: string, x: Float32Array): Float32Array {
  const out = gpu.evaluate({ source, expression, inputs: x });
  return Float32Array.from({ length: x.length / 4 }, (_, i) => out[i * 4]!);
}

describe.each([
  ['shoal_fresnelExact', fresnelExact],
  ['shoal_fresnelSchlick', schlickCorrected],
] as const)('%s', (name, reference) => {
  const x = inputs();
  const expected = Float64Array.from({ length: x.length / 4 }, (_, i) => reference(x[i * 4]!, x[i * 4 + 1]!, x[i * 4 + 2]!));

  it('matches its float64 equations on 30,000 inputs', () => {
    // float32 forms n1/n2 and (n1/n2)²·sin²θ with a few roundings; near the critical angle, and at
    // grazing incidence with n1 ≈ n2, R is ill-conditioned in exactly that quantity. So the bound
    // is the float64 function's own change when the index ratio moves by 4 ulp, plus 2e-6 for
    // the remaining well-conditioned arithmetic (values of size 1, ~10 roundings).
    const bound = (i: number): number => {
      const [c, n1, n2] = [x[i * 4]!, x[i * 4 + 1]!, x[i * 4 + 2]!];
      const r = reference(c, n1, n2);
      const spread = Math.max(Math.abs(reference(c, n1 * (1 + 4 * EPS32), n2) - r), Math.abs(reference(c, n1 * (1 - 4 * EPS32), n2) - r));
      return 2e-6 + spread;
    };
    expect(deviation(evaluate(`${name}(x.x, x.y, x.z)`, x), expected, bound)).toMatchObject({ failures: 0 });
  });

  it('gives R0 at normal incidence and 1 at grazing incidence', () => {
    const r0 = ((AIR - WATER) / (AIR + WATER)) ** 2;
    const out = evaluate(`${name}(x.x, x.y, x.z)`, new Float32Array([1, AIR, WATER, 0, 1, WATER, AIR, 0, 0, AIR, WATER, 0, 1e-4, AIR, WATER, 0]));
    expect(out[0]).toBeCloseTo(r0, 6);
    expect(out[1]).toBeCloseTo(r0, 6); // reciprocity: the same from below at normal incidence
    expect(out[2]).toBeCloseTo(1, 6);
    expect(out[3]).toBeGreaterThan(0.998);
  });

  it('reflects totally from underwater past the critical angle', () => {
    const angles = Float32Array.from({ length: 200 * 4 }, (_, i) => (i % 4 === 0 ? (CRITICAL_COS * Math.floor(i / 4)) / 200 : i % 4 === 1 ? WATER : i % 4 === 2 ? AIR : 0));
    const out = evaluate(`${name}(x.x, x.y, x.z)`, angles);
    expect(Math.min(...out)).toBe(1);
  });

  it('clamps cosθ outside [0, 1] as documented', () => {
    const out = gpu.evaluate({ source, expression: `vec4(${name}(-0.5, x.y, x.z), ${name}(0.0, x.y, x.z), ${name}(1.5, x.y, x.z), ${name}(1.0, x.y, x.z))`, inputs: [[0, AIR, WATER]] });
    expect(out[0]).toBe(out[1]);
    expect(out[2]).toBe(out[3]);
  });
});

describe("Schlick's approximation against the exact Fresnel equations", () => {
  it('naive eq 5 fails from underwater; the transmitted-angle form holds (table in test-output/)', () => {
    const steps = 901; // every 0.1°
    const rows: string[] = ['| direction | form | max abs error | at angle | mean abs error |', '|---|---|---|---|---|'];
    const worst: Record<string, number> = {};
    for (const [direction, n1, n2] of [['air → water', AIR, WATER], ['water → air', WATER, AIR]] as const) {
      const x = new Float32Array(steps * 4);
      for (let s = 0; s < steps; s++) {
        x[s * 4] = Math.cos(((s / (steps - 1)) * 90 * Math.PI) / 180);
        x[s * 4 + 1] = n1;
        x[s * 4 + 2] = n2;
      }
      const exact = evaluate('shoal_fresnelExact(x.x, x.y, x.z)', x);
      const corrected = evaluate('shoal_fresnelSchlick(x.x, x.y, x.z)', x);
      // The naive form, eqs 5–6 as printed, written here: the library does not ship it.
      const naive = evaluate('(pow((x.y - x.z) / (x.y + x.z), 2.0) + (1.0 - pow((x.y - x.z) / (x.y + x.z), 2.0)) * pow(1.0 - x.x, 5.0))', x);
      for (const [form, values] of [['naive (eq 5 at θi)', naive], ['Shoal (eq 5 at θt when n1 > n2)', corrected]] as const) {
        let max = 0;
        let at = 0;
        let sum = 0;
        for (let s = 0; s < steps; s++) {
          const error = Math.abs(values[s]! - exact[s]!);
          // the GPU's exact form agrees with the float64 one (checked above); check the naive one too
          sum += error;
          if (error > max) {
            max = error;
            at = (s / (steps - 1)) * 90;
          }
        }
        worst[`${direction} ${form}`] = max;
        rows.push(`| ${direction} | ${form} | ${max.toFixed(4)} | ${at.toFixed(1)}° | ${(sum / steps).toFixed(4)} |`);
      }
      // The naive GLSL line really is eq 5: compare with its float64 form.
      for (let s = 0; s < steps; s++) expect(Math.abs(naive[s]! - schlickNaive(x[s * 4]!, n1, n2))).toBeLessThan(1e-5);
    }
    mkdirSync('test-output', { recursive: true });
    writeFileSync('test-output/fresnel-schlick-error.md', `${rows.join('\n')}\n`);
    expect(worst['water → air naive (eq 5 at θi)']).toBeGreaterThan(0.5);
    // Schlick's own error from the side it is meant for is 0.059 (at ~84°); the corrected form
    // must keep that from underwater too, where the naive one errs by ~0.98 near 48.6°.
    expect(worst['water → air Shoal (eq 5 at θt when n1 > n2)']).toBeLessThan(0.06);
    expect(worst['air → water Shoal (eq 5 at θt when n1 > n2)']).toBeLessThan(0.06);
  });
});
