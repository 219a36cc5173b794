import * as THREE from 'three';
import { resolveChunks } from '@shoal/shaders';
import { useEvaluator } from '../helpers/gpu';
import { randomInputs, seededRandom } from '../helpers/random';
import { deviation, EPS32 } from '../helpers/tolerance';
import { simplexNoiseGrad, edgeSafe, shoreFoam } from '@shoal/reference';

const gpu = useEvaluator();
const N = 20_000;

describe('shoal_rippleOffset (eqs 7–8)', () => {
  const source = resolveChunks(['water/ripple.glsl']);

  it('is strength · (snoise(u, v, t), snoise(u, v + t, c)) on 20,000 inputs', () => {
    // uv in [-20, 20], time in [0, 100] s, scale 0.35, speed 0.6, strength in [0, 0.05]
    const x = randomInputs(N, [[-20, 20], [-20, 20], [0, 100], [0, 0.05]], 51);
    const out = gpu.evaluate({ source, expression: 'shoal_rippleOffset(x.xy, x.z, 0.35, 0.6, x.w)', inputs: x });
    const expected = new Float64Array(N * 4);
    const bound = new Float64Array(N * 4);
    for (let i = 0; i < N; i++) {
      const [u, v, time, strength] = [x[i * 4]! * Math.fround(0.35), x[i * 4 + 1]! * Math.fround(0.35), x[i * 4 + 2]! * Math.fround(0.6), x[i * 4 + 3]!];
      expected[i * 4] = strength * simplexNoiseGrad(u, v, time)[0];
      expected[i * 4 + 1] = strength * simplexNoiseGrad(u, v + time, 7.31)[0];
      // simplex value bound at these coordinates (|q| ≤ 7 + 60), times the strength
      const q = Math.max(Math.abs(u), Math.abs(v) + time, time);
      bound[i * 4] = bound[i * 4 + 1] = strength * (24 * EPS32 * q + 4e-7) + 1e-9;
    }
    expect(deviation(out, expected, (i) => bound[i]!, (i) => i % 4 < 2)).toMatchObject({ failures: 0 });
  });

  it('moves with time and scales with strength', () => {
    const out = gpu.evaluate({
      source,
      expression: 'vec4(shoal_rippleOffset(x.xy, 0.0, 0.35, 0.6, 0.02), shoal_rippleOffset(x.xy, 1.0, 0.35, 0.6, 0.02) - shoal_rippleOffset(x.xy, 1.0, 0.35, 0.6, 0.01) * 2.0)',
      inputs: randomInputs(2000, [[-20, 20], [-20, 20]], 53),
    });
    const moved = gpu.evaluate({ source, expression: 'shoal_rippleOffset(x.xy, 1.0, 0.35, 0.6, 0.02)', inputs: randomInputs(2000, [[-20, 20], [-20, 20]], 53) });
    let change = 0;
    for (let i = 0; i < 2000; i++) {
      change += Math.abs(moved[i * 4]! - out[i * 4]!);
      expect(Math.abs(out[i * 4 + 2]!)).toBeLessThan(1e-8); // linear in strength (exact doubling)
      expect(Math.abs(out[i * 4]!)).toBeLessThanOrEqual(0.02);
    }
    expect(change / 2000).toBeGreaterThan(0.002);
  });
});

describe('shoal_projectiveUV', () => {
  it('maps clip space to [0,1]² texture space after the perspective divide', () => {
    const source = resolveChunks(['water/projective.glsl']);
    const x = randomInputs(N, [[-3, 3], [-3, 3], [-3, 3], [0.1, 3]], 61);
    const out = gpu.evaluate({ source, expression: 'shoal_projectiveUV(x)', inputs: x });
    const expected = Float64Array.from({ length: N * 4 }, (_, k) => (k % 4 < 2 ? (x[k]! / x[k - (k % 4) + 3]!) * 0.5 + 0.5 : 0));
    // one division and a multiply-add: 3 ulp of the result
    expect(deviation(out, expected, (_, e) => 3 * EPS32 * Math.max(1, Math.abs(e)), (i) => i % 4 < 2)).toMatchObject({ failures: 0 });
  });
});

describe('shoal_directionUV', () => {
  it('finds the image point of the point at infinity along a direction, and says where it is out of view, on 20,000 inputs', () => {
    const source = resolveChunks(['water/direction-uv.glsl']);
    // a perspective camera 3 below a surface, looking up and to the side
    const camera = new THREE.PerspectiveCamera(55, 1.5, 0.1, 300);
    camera.position.set(1, -3, 6);
    camera.lookAt(4, 5, -2);
    camera.updateMatrixWorld();
    const rotation = new THREE.Matrix3().setFromMatrix4(camera.matrixWorldInverse);
    const projection = camera.projectionMatrix;
    const glsl = (m: { elements: ArrayLike<number> }) => Array.from(m.elements, (v) => v.toPrecision(9)).join(', ');
    const x = randomInputs(N, [[-1, 1], [-1, 1], [-1, 1]], 83);
    const out = gpu.evaluate({ source, expression: `vec4(shoal_directionUV(x.xyz, mat3(${glsl(rotation)}), mat4(${glsl(projection)})), 0.0)`, inputs: x });
    let inside = 0;
    let borderline = 0;
    for (let i = 0; i < N; i++) {
      const clip = new THREE.Vector4(x[i * 4]!, x[i * 4 + 1]!, x[i * 4 + 2]!, 0).applyMatrix4(camera.matrixWorldInverse).applyMatrix4(projection);
      const edge = Math.max(Math.abs(clip.x), Math.abs(clip.y));
      // float32 rounding decides the flag within a few ulp of the view's edge, or of w = 0
      if (Math.abs(edge - clip.w) < 1e-5 * (edge + Math.abs(clip.w)) || Math.abs(clip.w) < 1e-6) {
        borderline++;
        continue;
      }
      const expected = clip.w > 0 && edge <= clip.w;
      expect(out[i * 4 + 2]!).toBe(expected ? 1 : 0);
      if (!expected) continue;
      inside++;
      // two matrix products and a division, of values ≤ 2 after it: 64 ulp of 2
      expect(Math.abs(out[i * 4]! - ((clip.x / clip.w) * 0.5 + 0.5))).toBeLessThan(64 * EPS32 * 2);
      expect(Math.abs(out[i * 4 + 1]! - ((clip.y / clip.w) * 0.5 + 0.5))).toBeLessThan(64 * EPS32 * 2);
    }
    // both kinds of input were met (the view holds some 10% of directions)
    expect(inside).toBeGreaterThan(500);
    expect(N - inside - borderline).toBeGreaterThan(10_000);
    expect(borderline).toBeLessThan(20);
  });

  it('finds nothing for the zero direction (past the critical angle refract() gives 0)', () => {
    const source = resolveChunks(['water/direction-uv.glsl']);
    const out = gpu.evaluate({ source, expression: 'vec4(shoal_directionUV(vec3(0.0), mat3(1.0), mat4(1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, -1.0, -1.0, 0.0, 0.0, -0.2, 0.0)), 0.0)', inputs: randomInputs(4, [[0, 1]], 1) });
    expect(out[2]).toBe(0);
  });
});

describe('shoal_shoreFoam', () => {
  const source = resolveChunks(['water/shore-foam.glsl']);

  it('is its float64 definition on 20,000 inputs', () => {
    // q in [-20, 20]², slice in [0, 100], band in [0, 1], footprints 0 and 0.3, cover 0.8
    const x = randomInputs(N, [[-20, 20], [-20, 20], [0, 100], [0, 1]], 89);
    const out = gpu.evaluate({ source, expression: 'vec4(shoal_shoreFoam(x.xy, x.z, x.w, 0.0, 0.8), shoal_shoreFoam(x.xy, x.z, x.w, 0.3, 0.8), 0.0, 0.0)', inputs: x });
    const expected = new Float64Array(N * 4);
    const bound = new Float64Array(N * 4);
    for (let i = 0; i < N; i++) {
      const [qx, qy, t, band] = [x[i * 4]!, x[i * 4 + 1]!, x[i * 4 + 2]!, x[i * 4 + 3]!];
      expected[i * 4] = shoreFoam(qx, qy, t, band, 0, 0.8);
      expected[i * 4 + 1] = shoreFoam(qx, qy, t, band, 0.3, 0.8);
      // the simplex value's bound at these coordinates (|p| ≤ 6·20 and 1.7·100 + 11), through the
      // smoothstep's steepest slope (1.5 / 0.4) and the cover
      const p = Math.max(Math.abs(qx), Math.abs(qy)) * 6 + t * 1.7 + 11;
      bound[i * 4] = bound[i * 4 + 1] = 0.8 * 3.75 * (24 * EPS32 * p + 4e-7) + 1e-6;
    }
    expect(deviation(out, expected, (i) => bound[i]!, (i) => i % 4 < 2)).toMatchObject({ failures: 0 });
  });

  it('is none at the band\'s edge, mostly cover at the waterline, and its average far away', () => {
    const x = randomInputs(4000, [[-20, 20], [-20, 20], [0, 100]], 101);
    const out = gpu.evaluate({ source, expression: 'vec4(shoal_shoreFoam(x.xy, x.z, 0.0, 0.0, 1.0), shoal_shoreFoam(x.xy, x.z, 1.0, 0.0, 1.0), shoal_shoreFoam(x.xy, x.z, 0.5, 100.0, 1.0), shoal_shoreFoam(x.xy, x.z, 0.5, 0.0, 1.0))', inputs: x });
    let waterline = 0;
    const patches = new Set<number>();
    for (let i = 0; i < 4000; i++) {
      expect(out[i * 4]).toBe(0);
      waterline += out[i * 4 + 1]! / 4000;
      // unresolved (footprint 100: 600 pixel cells): the band's average, smoothstep(-0.2, 0.2, -0.2) = 0, to float32
      expect(out[i * 4 + 2]!).toBeLessThan(1e-4);
      patches.add(Math.round(out[i * 4 + 3]! * 4));
    }
    expect(waterline).toBeGreaterThan(0.85);
    // resolved, halfway across the band: patches, not a flat cover (every level from none to full)
    expect([...patches].sort()).toEqual([0, 1, 2, 3, 4]);
  });
});

describe('shoal_edgeSafeUV and shoal_sampleEdgeSafe', () => {
  const source = resolveChunks(['water/edge-safe.glsl', 'water/sample-edge-safe.glsl']);
  const texel = 1 / 256;

  it('matches its float64 definition on 20,000 inputs', () => {
    const x = randomInputs(N, [[-0.1, 1.1], [-0.1, 1.1], [-0.08, 0.08], [-0.08, 0.08]], 79);
    const out = gpu.evaluate({ source, expression: `shoal_edgeSafeUV(x.xy, x.zw, vec2(${texel}), 0.05)`, inputs: x });
    const expected = Float64Array.from({ length: N * 4 }, (_, k) => (k % 4 < 2 ? edgeSafe(x[k]!, x[k + 2]!, texel, 0.05) : 0));
    // room/margin and the multiply-add: ~4 roundings of values ≤ 1.1 → 4·EPS32·1.1·(1 + |offset|/margin)
    expect(deviation(out, expected, () => 4 * EPS32 * 1.1 * 2.6, (i) => i % 4 < 2)).toMatchObject({ failures: 0 });
  });

  it('never leaves [texel/2, 1 − texel/2]², whatever the offset', () => {
    const x = randomInputs(N, [[-0.1, 1.1], [-0.1, 1.1], [-0.5, 0.5], [-0.5, 0.5]], 71);
    const out = gpu.evaluate({ source, expression: `shoal_edgeSafeUV(x.xy, x.zw, vec2(${texel}), 0.05)`, inputs: x });
    for (let i = 0; i < N; i++) {
      for (let c = 0; c < 2; c++) {
        expect(out[i * 4 + c]!).toBeGreaterThanOrEqual(texel / 2 - 1e-7);
        expect(out[i * 4 + c]!).toBeLessThanOrEqual(1 - texel / 2 + 1e-7);
      }
    }
  });

  it('is exactly uv + offset away from the borders', () => {
    const x = randomInputs(N, [[0.2, 0.8], [0.2, 0.8], [-0.05, 0.05], [-0.05, 0.05]], 73);
    const out = gpu.evaluate({ source, expression: `shoal_edgeSafeUV(x.xy, x.zw, vec2(${texel}), 0.05) - (x.xy + x.zw)`, inputs: x });
    for (let i = 0; i < N; i++) expect(Math.max(Math.abs(out[i * 4]!), Math.abs(out[i * 4 + 1]!))).toBe(0);
  });

  it('fades the offset continuously and monotonically towards both edges', () => {
    // offset −0.03 with margin 0.05: slope 1 ± 0.6 near the edges, 1 inside; no jumps, no fold
    for (const offset of [-0.03, 0.03]) {
      const x = Array.from({ length: 2001 }, (_, i) => [i / 2000, 0.5, offset, 0.0]);
      const out = gpu.evaluate({ source, expression: `shoal_edgeSafeUV(x.xy, x.zw, vec2(${texel}), 0.05).x`, inputs: x });
      for (let i = 1; i < 2001; i++) {
        const step = out[i * 4]! - out[(i - 1) * 4]!;
        expect(step).toBeGreaterThanOrEqual(-1e-7);
        expect(step).toBeLessThanOrEqual(1.6 * 0.0005 + 1e-6);
      }
    }
  });

  it('keeps pixels near the border distinct (a clamp would map a whole band to one texel)', () => {
    const x = Array.from({ length: 101 }, (_, i) => [(0.5 + i * 0.1) / 256, 0.5, -0.03, 0.0]); // the first 10 texels
    const out = gpu.evaluate({ source, expression: `shoal_edgeSafeUV(x.xy, x.zw, vec2(${texel}), 0.05).x`, inputs: x });
    const distinct = new Set(Array.from({ length: 101 }, (_, i) => Math.floor(out[i * 4]! * 256)));
    expect(distinct.size).toBeGreaterThan(3); // clamp(uv − 0.03) would give texel 0 for all of them
  });

  it('samples the texel the kept-inside coordinate names, on 12,288 lookups (the evaluator\'s own input texture)', () => {
    // The evaluator's first input texture (shoal_evalInputs0, NEAREST, 4096 texels a row) holds x;
    // with 12,288 inputs it is 4096×3 and x.x is the texel's own index, so a lookup returns the
    // index of the texel it hit: compare with the float64 kept-inside coordinate.
    const width = 4096;
    const rows = 3;
    const n = width * rows;
    const x = randomInputs(n, [[0, 0], [-0.05, 1.05], [-0.05, 1.05], [-0.3, 0.3]], 83);
    for (let i = 0; i < n; i++) x[i * 4] = i;
    const texelX = 1 / width;
    const texelY = 1 / rows;
    const out = gpu.evaluate({
      source,
      expression: `shoal_sampleEdgeSafe(shoal_evalInputs0, x.yz, vec2(x.w, -x.w), vec2(${texelX}, ${texelY}), 0.3).x`,
      inputs: x,
    });
    let mismatches = 0;
    for (let i = 0; i < n; i++) {
      const u = edgeSafe(x[i * 4 + 1]!, x[i * 4 + 3]!, texelX, 0.3);
      const v = edgeSafe(x[i * 4 + 2]!, -x[i * 4 + 3]!, texelY, 0.3);
      const column = Math.floor(u * width);
      const row = Math.floor(v * rows);
      // a coordinate within float32 rounding of a texel boundary may land on either side
      const nearBoundary = Math.abs(u * width - Math.round(u * width)) < 1e-3 || Math.abs(v * rows - Math.round(v * rows)) < 1e-5;
      if (out[i * 4] !== row * width + column && !nearBoundary) mismatches++;
    }
    expect(mismatches).toBe(0);
  });
});

describe('shoal_lookupSpread and shoal_sampleSpread (the reflection blurred by unresolved ripples)', () => {
  const source = resolveChunks(['water/edge-safe.glsl', 'water/sample-edge-safe.glsl', 'water/lookup-spread.glsl']);
  // the evaluator's second input texture (shoal_evalInputs1, NEAREST, 4096 texels a row): with
  // 12,288 inputs it is 4096 × 3, and what it holds is the texture sampled
  const width = 4096;
  const rows = 3;
  const n = width * rows;
  const texelX = 1 / width;
  const texelY = 1 / rows;

  it('averages the 3 × 3 Gauss–Hermite taps where each edge-safe lookup lands, on 12,288 lookups of a random texture', () => {
    const x = randomInputs(n, [[-0.02, 1.02], [0.05, 0.95], [0, 12 * texelX], [0, 0.6 * texelY]], 87);
    const values = randomInputs(n, [[0, 1]], 89);
    const offset = [0.004, -0.01];
    const margin = 0.05;
    const out = gpu.evaluate({
      source,
      expression: `shoal_sampleSpread(shoal_evalInputs1, x.xy, vec2(${offset[0]}, ${offset[1]}), x.zw, vec2(${texelX}, ${texelY}), ${margin}).x`,
      inputs: x,
      moreInputs: [values],
    });
    const texelAt = (u: number, v: number): number => values[(Math.floor(v * rows) * width + Math.floor(u * width)) * 4]!;
    const nearBoundary = (u: number, v: number): boolean => Math.abs(u * width - Math.round(u * width)) < 1e-3 || Math.abs(v * rows - Math.round(v * rows)) < 1e-5;
    let blurred = 0;
    let compared = 0;
    let failures = 0;
    for (let i = 0; i < n; i++) {
      const [u, v, su, sv] = [x[i * 4]!, x[i * 4 + 1]!, x[i * 4 + 2]!, x[i * 4 + 3]!];
      let expected = 0;
      let ambiguous = false;
      if (su < 0.25 * texelX && sv < 0.25 * texelY) {
        const [eu, ev] = [edgeSafe(u, offset[0]!, texelX, margin), edgeSafe(v, offset[1]!, texelY, margin)];
        ambiguous = nearBoundary(eu, ev);
        expected = texelAt(eu, ev);
      } else {
        blurred++;
        const reach = margin + Math.sqrt(3) * Math.max(su, sv);
        for (const i1 of [-1, 0, 1]) {
          for (const j1 of [-1, 0, 1]) {
            const weight = (i1 === 0 ? 2 / 3 : 1 / 6) * (j1 === 0 ? 2 / 3 : 1 / 6);
            const eu = edgeSafe(u, offset[0]! + Math.sqrt(3) * su * i1, texelX, reach);
            const ev = edgeSafe(v, offset[1]! + Math.sqrt(3) * sv * j1, texelY, reach);
            ambiguous ||= nearBoundary(eu, ev);
            expected += weight * texelAt(eu, ev);
          }
        }
      }
      if (ambiguous) continue;
      compared++;
      // nine products and sums of values ≤ 1, and the weights' own float32 rounding
      if (!(Math.abs(out[i * 4]! - expected) <= 2e-6)) failures++;
    }
    expect(blurred).toBeGreaterThan(n * 0.9);
    expect(compared).toBeGreaterThan(n * 0.9);
    expect(failures).toBe(0);
  });

  it('blurs a sinusoid as a Gaussian of that spread does, exp(−(ωσ)²/2), within 0.005 for ωσ ≤ 1', () => {
    // an independent model: the Gaussian blur's closed form on 0.5 + 0.4 sin(ωu), eight periods across
    const omega = 2 * Math.PI * 8;
    const x = randomInputs(n, [[0.1, 0.9], [0.5, 0.5], [0, 1 / omega]], 93);
    for (let i = 0; i < n; i++) x[i * 4 + 1] = (Math.floor(i / width) + 0.5) / rows; // the lookups stay in their row
    const wave = Float32Array.from({ length: n * 4 }, (_, k) => (k % 4 === 0 ? 0.5 + 0.4 * Math.sin(omega * ((Math.floor(k / 4) % width) + 0.5) * texelX) : 0));
    const out = gpu.evaluate({ source, expression: `shoal_sampleSpread(shoal_evalInputs1, x.xy, vec2(0.0), vec2(x.z, 0.0), vec2(${texelX}, ${texelY}), 0.05).x`, inputs: x, moreInputs: [wave] });
    const expected = Float64Array.from({ length: n * 4 }, (_, k) => (k % 4 === 0 ? 0.5 + 0.4 * Math.exp(-0.5 * (omega * x[k + 2]!) ** 2) * Math.sin(omega * x[k]!) : 0));
    // the rule's own error: 0.4 · (2/3 + cos(√3 ωσ)/3 − exp(−(ωσ)²/2)) ≤ 0.0027 at ωσ = 1; the
    // texture's steps: 0.4 · ω · texel / 2 = 0.0025
    expect(deviation(out, expected, () => 0.0055, (k) => k % 4 === 0)).toMatchObject({ failures: 0 });
  });

  it('is the spread of the mirror law: reflected lookups of Gaussian slopes, in float64', () => {
    // A camera pitched down by β over the plane y = 0 sees the surface at distance D at its view
    // centre; there the facets' normals have slopes N(0, σ²) on each axis. Each reflects the view
    // ray to what lies `reach` along it (Infinity: the sky); the mirror shows it where the camera
    // sees the mirrored point (the mirror's image flipped). The standard deviation of those
    // lookups (uv) is the law's; shoal_lookupSpread the model (perspective: P/2 per unit of
    // x/depth; orthographic, 2 units wide and high: P/2 per unit across).
    const cases = [
      { pitch: 0.15, sigma: 0.02, reach: Infinity, eye: 10 },
      { pitch: 0.35, sigma: 0.04, reach: Infinity, eye: 4 },
      { pitch: 0.8, sigma: 0.03, reach: Infinity, eye: 30 },
      { pitch: 1.3, sigma: 0.05, reach: Infinity, eye: 2 },
      { pitch: 0.3, sigma: 0.04, reach: 3, eye: 12 },
      { pitch: 0.6, sigma: 0.03, reach: 20, eye: 5 },
      { pitch: 0.5, sigma: 0.03, reach: 4, eye: -1 }, // orthographic
    ];
    const focal = [1.2, 2.1];
    const random = seededRandom(97);
    const gauss = (): number => Math.sqrt(-2 * Math.log(1 - random())) * Math.cos(2 * Math.PI * random());
    const dot = (a: number[], b: number[]): number => a[0]! * b[0]! + a[1]! * b[1]! + a[2]! * b[2]!;
    const inputs = cases.map(({ pitch, sigma }) => [sigma * sigma, Math.sin(pitch), focal[0]!, focal[1]!]);
    const more = cases.map(({ reach, eye }) => [Number.isFinite(reach) ? reach : -1, eye, 0, 0]);
    const out = gpu.evaluate({ source, expression: 'vec4(shoal_lookupSpread(x.x, x.y, x.zw, x1.x, x1.y), 0.0, 0.0)', inputs, moreInputs: [more] });
    cases.forEach(({ pitch, sigma, reach, eye }, c) => {
      const forward = [0, -Math.sin(pitch), -Math.cos(pitch)];
      const up = [0, Math.cos(pitch), -Math.sin(pitch)];
      const right = [1, 0, 0];
      const orthographic = eye < 0;
      const distance = orthographic ? 10 : eye;
      const surface = forward.map((f) => distance * f); // the camera at the origin
      const samples = 40_000;
      const u = new Float64Array(samples);
      const v = new Float64Array(samples);
      for (let k = 0; k < samples; k++) {
        const [sx, sz] = [sigma * gauss(), sigma * gauss()];
        const len = Math.hypot(sx, 1, sz);
        const nrm = [-sx / len, 1 / len, -sz / len];
        const d = dot(forward, nrm);
        const r = forward.map((f, a) => f - 2 * d * nrm[a]!);
        const m = [r[0]!, -r[1]!, r[2]!]; // the mirrored direction: the flat facet's is the view ray
        if (Number.isFinite(reach)) {
          // the mirrored point, seen from the camera
          const p = surface.map((s0, a) => s0 + reach * m[a]!);
          const depth = orthographic ? 1 : dot(p, forward);
          u[k] = (0.5 * focal[0]! * dot(p, right)) / depth;
          v[k] = (0.5 * focal[1]! * dot(p, up)) / depth;
        } else {
          u[k] = (0.5 * focal[0]! * dot(m, right)) / dot(m, forward);
          v[k] = (0.5 * focal[1]! * dot(m, up)) / dot(m, forward);
        }
      }
      const spread = (a: Float64Array): number => {
        const mean = a.reduce((sum, x) => sum + x, 0) / samples;
        return Math.sqrt(a.reduce((sum, x) => sum + (x - mean) ** 2, 0) / samples);
      };
      // the model is the law's first order in σ; 40,000 samples estimate a spread within ~1%
      expect(Math.abs(out[c * 4]! / spread(u) - 1)).toBeLessThan(0.04);
      expect(Math.abs(out[c * 4 + 1]! / spread(v) - 1)).toBeLessThan(0.04);
    });
  });

  it('spreads nothing for the sky in an orthographic mirror, nor without unresolved slopes', () => {
    const out = gpu.evaluate({ source, expression: 'vec4(shoal_lookupSpread(0.01, 0.5, vec2(1.5), -1.0, -1.0), shoal_lookupSpread(0.0, 0.5, vec2(1.5), 5.0, 3.0))', inputs: [[0, 0, 0, 0]] });
    expect([...out]).toEqual([0, 0, 0, 0]);
  });
});

describe('shoal_rippleClock', () => {
  const source = resolveChunks(['water/ripple-clock.glsl', 'water/ripple.glsl']);

  it('matches its float64 definition on 20,000 times', () => {
    const x = randomInputs(N, [[0, 7200], [0, 2], [60, 3600]], 91); // time, speed, period
    const out = gpu.evaluate({ source, expression: 'shoal_rippleClock(x.x, x.y, x.z)', inputs: x });
    const expected = new Float64Array(N * 4);
    for (let i = 0; i < N; i++) {
      const [time, speed, period] = [x[i * 4]!, x[i * 4 + 1]!, x[i * 4 + 2]!];
      const r = (period * speed) / (2 * Math.PI);
      const angle = 2 * Math.PI * ((time / period) % 1);
      expected.set([r * (Math.cos(angle) - 1), r * Math.sin(angle)], i * 4);
    }
    // time/period rounds to ulp(time/period), so the phase is off by up to 2·EPS32·time/period turns: a
    // position error r·2π·that = 2·EPS32·speed·time; cos and sin add a few ulp of the radius r
    const bound = (i: number): number => {
      const k = i - (i % 4);
      const [time, speed, period] = [x[k]!, x[k + 1]!, x[k + 2]!];
      return 1e-6 + EPS32 * (4 * speed * time + 8 * (period * speed) / (2 * Math.PI));
    };
    expect(deviation(out, expected, bound, (i) => i % 4 < 2)).toMatchObject({ failures: 0 });
  });

  it('repeats exactly after one period, so a clock that wraps there (Godot\'s TIME at 3600 s) does not jump', () => {
    // ripple offsets just before the wrap and just after restarting from 0: equal up to the step
    const expression = (t: string): string => `shoal_rippleOffsetAt(x.xy * 0.35 + vec2(shoal_rippleClock(${t}, 0.4, 3600.0).x, 0.0), shoal_rippleClock(${t}, 0.4, 3600.0).y, 0.02)`;
    const x = randomInputs(4000, [[-50, 50], [-50, 50]], 93);
    const wrapped = gpu.evaluate({ source, expression: `vec4(${expression('3599.999')}, ${expression('0.001')})`, inputs: x });
    const linear = gpu.evaluate({ source, expression: 'vec4(shoal_rippleOffset(x.xy, 3599.999, 0.35, 0.4, 0.02), shoal_rippleOffset(x.xy, 0.001, 0.35, 0.4, 0.02))', inputs: x });
    let clockJump = 0;
    let naiveJump = 0;
    for (let i = 0; i < 4000; i++) {
      clockJump = Math.max(clockJump, Math.abs(wrapped[i * 4]! - wrapped[i * 4 + 2]!), Math.abs(wrapped[i * 4 + 1]! - wrapped[i * 4 + 3]!));
      naiveJump = Math.max(naiveJump, Math.abs(linear[i * 4]! - linear[i * 4 + 2]!), Math.abs(linear[i * 4 + 1]! - linear[i * 4 + 3]!));
    }
    // 2 ms of motion at 0.4 units/s moves the noise by 8e-4 units: offsets change by ≤ 0.02·3·8e-4·… ≈ 1e-4;
    // the linear clock t·speed jumps from 1440 to 0 — an unrelated pattern, offsets differ by ~strength
    expect(clockJump).toBeLessThan(2e-4);
    expect(naiveJump).toBeGreaterThan(0.015);
  });

  it('runs at the given speed: for short times it is eq 7\'s t = time · speed', () => {
    const out = gpu.evaluate({ source, expression: 'shoal_rippleClock(x.x, 0.4, 3600.0)', inputs: [[0], [1], [10]] });
    expect(out[0]).toBe(0);
    expect(out[1]).toBe(0);
    expect(out[5]!).toBeCloseTo(0.4, 5);
    expect(out[9]!).toBeCloseTo(4 * (1 - (2 * Math.PI * 10 / 3600) ** 2 / 6), 3); // 4·sinc
  });
});
