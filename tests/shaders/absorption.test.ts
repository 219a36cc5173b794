// Light through water (issue 17): the Beer–Lambert transmittance and the view-space point a depth
// texture holds, on the GPU against their float64 definitions (@shoal/reference's absorption.ts).
import * as THREE from 'three';
import { resolveChunks } from '@shoal/shaders';
import { viewFromDepth, waterAbsorbed, waterPathBelow, waterTransmittance } from '@shoal/reference';
import { useEvaluator } from '../helpers/gpu';
import { randomInputs } from '../helpers/random';
import { deviation, EPS32 } from '../helpers/tolerance';

const gpu = useEvaluator();
const N = 20_000;

describe('shoal_waterTransmittance (Beer–Lambert)', () => {
  const source = resolveChunks(['water/absorption.glsl']);

  it('is (1 − opacity) · exp(−σ d) per channel on 20,000 inputs', () => {
    // σ per channel in [0, 2] per unit, d in [−1, 30] (below 0: no water), opacity in [0, 1]
    const x = randomInputs(N, [[0, 2], [-1, 30], [0, 1], [0, 1]], 171);
    const out = gpu.evaluate({ source, expression: 'vec4(shoal_waterTransmittance(vec3(x.x, 0.5 * x.x, x.w), x.y, x.z), 0.0)', inputs: x });
    const expected = new Float64Array(N * 4);
    for (let i = 0; i < N; i++) {
      const [sigma, d, opacity, w] = [x[i * 4]!, x[i * 4 + 1]!, x[i * 4 + 2]!, x[i * 4 + 3]!];
      const t = waterTransmittance([sigma, Math.fround(0.5 * sigma), w], d, opacity);
      expected.set([...t, 0], i * 4);
    }
    // float32 exp of an argument up to 60 (relative error ~ |arg| · ε) and the product
    const bound = (i: number, e: number) => Math.abs(e) * (8 + 2 * Math.abs(x[Math.floor(i / 4) * 4]! * 30)) * EPS32 + 1e-9;
    expect(deviation(out, expected, bound, (i) => i % 4 < 3)).toMatchObject({ failures: 0 });
  });

  it('is 1 − opacity with no water or no absorption, and falls tenfold per ln 10 / σ of water', () => {
    const x = randomInputs(64, [[0, 1]], 172);
    const out = gpu.evaluate({ source, expression: 'vec4(shoal_waterTransmittance(vec3(0.0), 12.0, 0.25).x, shoal_waterTransmittance(vec3(0.7), -3.0, 0.25).x, shoal_waterTransmittance(vec3(0.5), log(10.0) / 0.5, 0.0).x, 0.0)', inputs: x });
    expect(out[0]).toBeCloseTo(0.75, 7);
    expect(out[1]).toBeCloseTo(0.75, 7);
    expect(out[2]).toBeCloseTo(0.1, 6);
  });
});

describe('shoal_waterAbsorbed', () => {
  const source = resolveChunks(['water/absorbed.glsl', 'water/absorption.glsl']);

  it('is the scattered colour where the light is lost, what lies beyond where it passes, on 20,000 inputs', () => {
    // seen in [0, 4] (HDR), scatter in [0, 1], σ in [0, 1], d in [0, 20]
    const x = randomInputs(N, [[0, 4], [0, 1], [0, 1], [0, 20]], 174);
    const out = gpu.evaluate({ source, expression: 'vec4(shoal_waterAbsorbed(vec3(x.x, 0.5, x.x * 0.25), vec3(x.y, 0.1, 0.8), shoal_waterTransmittance(vec3(x.z, 0.2, 0.05), x.w, 0.1)), 0.0)', inputs: x });
    const expected = new Float64Array(N * 4);
    for (let i = 0; i < N; i++) {
      const [seen, scatter, sigma, d] = [x[i * 4]!, x[i * 4 + 1]!, x[i * 4 + 2]!, x[i * 4 + 3]!];
      const t = waterTransmittance([sigma, Math.fround(0.2), Math.fround(0.05)], d, Math.fround(0.1));
      expected.set([...waterAbsorbed([seen, 0.5, Math.fround(seen * 0.25)], [scatter, Math.fround(0.1), Math.fround(0.8)], t), 0], i * 4);
    }
    const bound = (_i: number, e: number) => (Math.abs(e) + 4) * 64 * EPS32;
    expect(deviation(out, expected, bound, (i) => i % 4 < 3)).toMatchObject({ failures: 0 });
  });
});

describe('shoal_waterPathBelow (what an eye under the water sees through)', () => {
  const source = resolveChunks(['water/path-below.glsl']);
  const n = new THREE.Vector3(0.3, 0.9, -0.2).normalize();
  const plane = [n.x, n.y, n.z, 0.7].map(Math.fround) as [number, number, number, number];
  const planeGlsl = `vec4(${plane.map((v) => v.toPrecision(9)).join(', ')})`;

  it('is its float64 definition on 20,000 segments and rays, each side of the plane and across it', () => {
    // start and end in [−10, 10]³ (about half of each on either side); x.w > 0.5: the ray, not the segment
    const x = randomInputs(N, [[-10, 10], [-10, 10], [-10, 10], [0, 1]], 175);
    const x1 = randomInputs(N, [[-10, 10], [-10, 10], [-10, 10]], 176);
    const out = gpu.evaluate({ source, expression: `vec4(shoal_waterPathBelow(x.xyz, x1.xyz, x.w > 0.5, ${planeGlsl}), 0.0, 0.0, 0.0)`, inputs: x, moreInputs: [x1] });
    const kinds = { inside: 0, outside: 0, crossing: 0, endless: 0, risingOut: 0 };
    let failures = 0;
    for (let i = 0; i < N; i++) {
      const start = [x[i * 4]!, x[i * 4 + 1]!, x[i * 4 + 2]!] as [number, number, number];
      const end = [x1[i * 4]!, x1[i * 4 + 1]!, x1[i * 4 + 2]!] as [number, number, number];
      const endless = x[i * 4 + 3]! > 0.5;
      const expected = waterPathBelow(start, end, endless, plane);
      const side = (p: number[]) => plane[0] * p[0]! + plane[1] * p[1]! + plane[2] * p[2]! + plane[3];
      const [s0, s1] = [side(start), side(end)];
      if (endless) kinds[expected === Infinity ? 'endless' : 'risingOut']++;
      else kinds[s0 <= 0 && s1 <= 0 ? 'inside' : s0 > 0 && s1 > 0 ? 'outside' : 'crossing']++;
      const got = out[i * 4]!;
      if (expected === Infinity) {
        if (got !== 1e30 && Math.fround(1e30) !== got) failures++;
        continue;
      }
      const span = Math.hypot(end[0] - start[0], end[1] - start[1], end[2] - start[2]);
      // float32 rounding of the sides (|p| ≤ 18) through the crossing's s0 / (s0 − s1), which a
      // nearly level ray's endless path (up to 10⁴ spans) carries whole
      const bound = 32 * EPS32 * (span + (18 * Math.max(span, expected)) / Math.max(Math.abs(s1 - s0), 1e-6)) + 1e-6;
      if (!(Math.abs(got - expected) <= bound)) failures++;
    }
    expect(failures).toBe(0);
    for (const count of Object.values(kinds)) expect(count).toBeGreaterThan(1000);
  });

  it('is the whole segment in the water, none above it, the part on its side across it; a level ray stays where it is', () => {
    const x = randomInputs(1, [[0, 1]], 177);
    const flat = 'vec4(0.0, 1.0, 0.0, 0.0)';
    const out = gpu.evaluate({
      source,
      expression: `vec4(shoal_waterPathBelow(vec3(0.0, -2.0, 0.0), vec3(3.0, -6.0, 0.0), false, ${flat}), shoal_waterPathBelow(vec3(0.0, -1.0, 0.0), vec3(0.0, 3.0, 0.0), false, ${flat}), shoal_waterPathBelow(vec3(0.0, -1.0, 0.0), vec3(0.0, 3.0, 0.0), true, ${flat}), shoal_waterPathBelow(vec3(0.0, -1.0, 0.0), vec3(5.0, -1.0, 0.0), true, ${flat}))`,
      inputs: x,
    });
    expect(out[0]).toBeCloseTo(5, 5);
    expect(out[1]).toBeCloseTo(1, 6);
    expect(out[2]).toBeCloseTo(1, 6);
    expect(out[3]).toBe(Math.fround(1e30));
  });
});

describe('shoal_viewFromDepth', () => {
  const source = resolveChunks(['water/view-from-depth.glsl']);
  // a perspective and an orthographic camera's inverse projections, as three builds them
  const perspective = new THREE.PerspectiveCamera(55, 1.3, 0.5, 300);
  const orthographic = new THREE.OrthographicCamera(-12, 12, 9, -9, 0.1, 80);
  const mat4 = (m: THREE.Matrix4) => `mat4(${m.elements.map((v) => v.toPrecision(9)).join(', ')})`;

  it.each([['perspective', perspective], ['orthographic', orthographic]] as const)('inverts the %s projection that drew a depth, on 20,000 points', (_name, camera) => {
    camera.updateProjectionMatrix();
    const inverse = camera.projectionMatrixInverse;
    const x = randomInputs(N, [[0, 1], [0, 1], [0, 0.999]], 173);
    const out = gpu.evaluate({ source, expression: `vec4(shoal_viewFromDepth(x.xy, x.z, vec2(2.0, -1.0), ${mat4(inverse)}), 0.0)`, inputs: x });
    const expected = new Float64Array(N * 4);
    const m = inverse.elements.map((v) => Number(v.toPrecision(9)));
    for (let i = 0; i < N; i++) expected.set([...viewFromDepth([x[i * 4]!, x[i * 4 + 1]!], x[i * 4 + 2]!, [2, -1], m), 0], i * 4);
    // the divide by w amplifies float32 rounding near the far plane (w small for perspective): relative 1e-3 of the distance there
    const bound = (i: number, e: number) => {
      const k = Math.floor(i / 4) * 4;
      const distance = Math.hypot(expected[k]!, expected[k + 1]!, expected[k + 2]!);
      return distance * (64 * EPS32 / Math.max(1 - x[k + 2]!, 1e-3)) + 1e-5 + Math.abs(e) * 16 * EPS32;
    };
    expect(deviation(out, expected, bound, (i) => i % 4 < 3)).toMatchObject({ failures: 0 });
    // and it is the point three's own unproject gives
    const point = new THREE.Vector3(0.3 * 2 - 1, 0.6 * 2 - 1, 0.4 * 2 - 1).applyMatrix4(inverse);
    const [px, py, pz] = viewFromDepth([0.3, 0.6], 0.4, [2, -1], inverse.elements);
    expect([px, py, pz].map((v) => v.toFixed(9))).toEqual(point.toArray().map((v) => v.toFixed(9)));
  });
});
