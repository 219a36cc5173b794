// Every TSL function @shoal/three's WebGPU path calls, evaluated beside the GLSL chunk it was
// generated from, on the same inputs, for tests/chromium/chunk-equivalence.test.ts: the GLSL
// through three's WebGLRenderer, the TSL through WebGPURenderer on its WebGPU backend and on its
// WebGL2 fallback. Inputs go in as a float texture (one row per parameter), outputs come back
// from a float target one texel per sample.
import * as THREE from 'three';
import { DataTexture, FloatType, Mesh, MeshBasicNodeMaterial, NearestFilter, OrthographicCamera, PlaneGeometry, RGBAFormat, RenderTarget, Scene, WebGPURenderer } from 'three/webgpu';
import { int, ivec2, mat3, mat4, positionGeometry, screenCoordinate, texture, textureLoad, vec4 } from 'three/tsl';
import { preprocessGlsl } from '@shoal/build-tools/glsl-preprocess';
import { resolveChunks } from '@shoal/shaders';
import { SHOAL_TSL_CHUNKS, shoalNodes, shoalNodesByOctaves } from '../../../../packages/three/src/webgpu/nodes.generated';
import { depthField, inputsFor, rowsOf, screenSpaceInputs, type GlslType } from './inputs';

const COUNT = 4096;
const glsl = preprocessGlsl(resolveChunks(SHOAL_TSL_CHUNKS));
interface Signature { name: string; returns: GlslType; params: Array<{ name: string; type: GlslType }> }
// every function with no out parameter (shoal_fbmGradFiltered's is checked through shoal_rippleNormal, which returns it)
const signatures: Signature[] = [...glsl.matchAll(/^(\w+)\s+(shoal_\w+)\s*\(([^)]*)\)/gm)]
  .filter((match) => !/\bout\b/.test(match[3]!))
  .map((match) => ({
    name: match[2]!,
    returns: match[1] as GlslType,
    params: match[3]!.split(',').map((p) => p.trim().split(/\s+/)).map(([type, name]) => ({ name: name!, type: type as GlslType })),
  }));

const width = (type: GlslType): number => (type === 'float' || type === 'bool' ? 1 : Number(type.slice(3)));
const DEPTH_SIZE = 64;
/** The depth map handed to every sampler2D parameter, on both paths. */
const depthData = depthField(DEPTH_SIZE);
/** Each parameter's first row in the input texture (a matrix takes a row per column, a sampler none). */
function rowsFor(sig: Signature): number[] {
  let row = 0;
  return sig.params.map((p) => {
    const first = row;
    row += rowsOf(p.type);
    return first;
  });
}
const rowCount = (sig: Signature): number => sig.params.reduce((n, p) => n + rowsOf(p.type), 0);
/** Functions whose inputs must be drawn together (a ray and the camera that sees it), by name. */
const CORRELATED: Record<string, (count: number) => Float32Array> = { shoal_screenSpaceReflection: screenSpaceInputs };
const swizzle = (type: GlslType): string => ['x', 'x', 'xy', 'xyz', 'xyzw'][width(type)]!;

function packed(sig: Signature): Float32Array {
  const correlated = CORRELATED[sig.name];
  if (correlated) return correlated(COUNT);
  const data = new Float32Array(COUNT * 4 * Math.max(1, rowCount(sig)));
  const rows = rowsFor(sig);
  sig.params.forEach((p, k) => {
    if (rowsOf(p.type) > 0) data.set(inputsFor(sig.name, p.name, p.type, COUNT, 7919 * (k + 1) + sig.name.length), rows[k]! * COUNT * 4);
  });
  return data;
}

function depthTexture(Texture: typeof THREE.DataTexture | typeof DataTexture): THREE.DataTexture {
  const map = new Texture(depthData, DEPTH_SIZE, DEPTH_SIZE, RGBAFormat, FloatType) as THREE.DataTexture;
  map.minFilter = map.magFilter = NearestFilter;
  map.needsUpdate = true;
  return map;
}

function glslOutputs(renderer: THREE.WebGLRenderer, sig: Signature, data: Float32Array, glsl: string): Float32Array {
  const inputs = new THREE.DataTexture(data, COUNT, data.length / (COUNT * 4), THREE.RGBAFormat, THREE.FloatType);
  inputs.minFilter = inputs.magFilter = THREE.NearestFilter;
  inputs.needsUpdate = true;
  const depth = depthTexture(THREE.DataTexture);
  const rows = rowsFor(sig);
  const args = sig.params.map((p, k) => {
    const fetch = (row: number) => `texelFetch(shoalInputs, ivec2(i, ${row}), 0)`;
    if (p.type === 'sampler2D') return 'shoalDepth';
    if (p.type === 'mat4') return `mat4(${[0, 1, 2, 3].map((j) => fetch(rows[k]! + j)).join(', ')})`;
    if (p.type === 'mat3') return `mat3(${[0, 1, 2].map((j) => `${fetch(rows[k]! + j)}.xyz`).join(', ')})`;
    return p.type === 'bool' ? `${fetch(rows[k]!)}.x > 0.5` : `${fetch(rows[k]!)}.${swizzle(p.type)}`;
  });
  const pad = ['', 'vec4(r, 0.0, 0.0, 0.0)', 'vec4(r, 0.0, 0.0)', 'vec4(r, 0.0)', 'r'][width(sig.returns)];
  const material = new THREE.RawShaderMaterial({
    glslVersion: THREE.GLSL3,
    uniforms: { shoalInputs: { value: inputs }, shoalDepth: { value: depth } },
    vertexShader: 'in vec3 position;\nvoid main() { gl_Position = vec4(position.xy, 0.0, 1.0); }',
    fragmentShader: `precision highp float;\nprecision highp int;\nuniform highp sampler2D shoalInputs;\nuniform highp sampler2D shoalDepth;\nout vec4 shoalOut;\n${glsl}\nvoid main() {\n  int i = int(gl_FragCoord.x);\n  ${sig.returns} r = ${sig.name}(${args.join(', ')});\n  shoalOut = ${pad};\n}\n`,
  });
  const scene = new THREE.Scene();
  scene.add(new THREE.Mesh(new THREE.PlaneGeometry(2, 2), material));
  const target = new THREE.WebGLRenderTarget(COUNT, 1, { type: THREE.FloatType });
  renderer.setRenderTarget(target);
  renderer.render(scene, new THREE.OrthographicCamera());
  const out = new Float32Array(COUNT * 4);
  renderer.readRenderTargetPixels(target, 0, 0, COUNT, 1, out);
  renderer.setRenderTarget(null);
  target.dispose();
  material.dispose();
  inputs.dispose();
  depth.dispose();
  return out;
}

async function tslOutputs(renderer: WebGPURenderer, sig: Signature, data: Float32Array, fn: (...a: unknown[]) => any): Promise<Float32Array> {
  const inputs = new DataTexture(data, COUNT, data.length / (COUNT * 4), RGBAFormat, FloatType);
  inputs.minFilter = inputs.magFilter = NearestFilter;
  inputs.needsUpdate = true;
  const depth = depthTexture(DataTexture);
  const i = int(screenCoordinate.x);
  const rows = rowsFor(sig);
  const args = sig.params.map((p, k) => {
    const fetch = (row: number) => textureLoad(inputs, ivec2(i, row)) as any;
    if (p.type === 'sampler2D') return texture(depth);
    const r = rows[k]!;
    if (p.type === 'mat4') return mat4(fetch(r), fetch(r + 1), fetch(r + 2), fetch(r + 3));
    if (p.type === 'mat3') return mat3(fetch(r).xyz, fetch(r + 1).xyz, fetch(r + 2).xyz);
    const fetched = fetch(rows[k]!);
    return p.type === 'bool' ? fetched.x.greaterThan(0.5) : fetched[swizzle(p.type)];
  });
  const r = fn(...args);
  const n = width(sig.returns);
  const material = new MeshBasicNodeMaterial();
  material.vertexNode = vec4(positionGeometry.xy, 0, 1);
  material.fragmentNode = n === 4 ? r : n === 3 ? vec4(r, 0) : n === 2 ? vec4(r, 0, 0) : vec4(r, 0, 0, 0);
  const scene = new Scene();
  scene.add(new Mesh(new PlaneGeometry(2, 2), material));
  const target = new RenderTarget(COUNT, 1, { type: FloatType });
  renderer.setRenderTarget(target);
  renderer.render(scene, new OrthographicCamera());
  const out = (await renderer.readRenderTargetPixelsAsync(target, 0, 0, COUNT, 1)) as Float32Array;
  renderer.setRenderTarget(null);
  target.dispose();
  material.dispose();
  inputs.dispose();
  depth.dispose();
  return new Float32Array(out);
}

interface Difference { name: string; backend: string; maxAbs: number; maxRelative: number; worstReference: number; worstGot: number; nanMismatches: number; peak: number }

function compare(name: string, backend: string, reference: Float32Array, got: Float32Array, returns: GlslType): Difference {
  const n = width(returns);
  const d: Difference = { name, backend, maxAbs: 0, maxRelative: 0, worstReference: 0, worstGot: 0, nanMismatches: 0, peak: 0 };
  for (let s = 0; s < COUNT; s++) {
    for (let c = 0; c < n; c++) {
      const a = reference[s * 4 + c]!;
      const b = got[s * 4 + c]!;
      if (Number.isNaN(a) !== Number.isNaN(b)) d.nanMismatches++;
      if (Number.isNaN(a) || Number.isNaN(b)) continue;
      d.peak = Math.max(d.peak, Math.abs(a));
      const abs = Math.abs(a - b);
      const relative = abs / Math.max(1, Math.abs(a));
      if (relative > d.maxRelative) Object.assign(d, { maxRelative: relative, worstReference: a, worstGot: b });
      d.maxAbs = Math.max(d.maxAbs, abs);
    }
  }
  return d;
}

async function run() {
  const gl = new THREE.WebGLRenderer();
  const backends: Array<{ name: string; renderer: WebGPURenderer }> = [];
  for (const [name, forceWebGL] of [['WebGPU', false], ['WebGL2 fallback', true]] as const) {
    const renderer = new WebGPURenderer({ forceWebGL });
    await renderer.init();
    backends.push({ name: (renderer.backend as { isWebGPUBackend?: boolean }).isWebGPUBackend ? 'WebGPU' : name === 'WebGPU' ? 'WebGPU (fell back to WebGL2)' : name, renderer });
  }
  // every function at the default octave count, and the octave-dependent ones at each count
  type NodeFunction = (...a: unknown[]) => any;
  const cases: Array<{ label: string; sig: Signature; glsl: string; fn: NodeFunction }> = signatures.map((sig) => ({ label: sig.name, sig, glsl, fn: (shoalNodes as Record<string, NodeFunction>)[sig.name]! }));
  for (const [octaves, nodes] of Object.entries(shoalNodesByOctaves)) {
    const glslN = preprocessGlsl(resolveChunks(SHOAL_TSL_CHUNKS), { SHOAL_FBM_OCTAVES: octaves });
    for (const [name, fn] of Object.entries(nodes as Record<string, NodeFunction>)) {
      const sig = signatures.find((s) => s.name === name);
      if (sig) cases.push({ label: `${name} (${octaves} octaves)`, sig, glsl: glslN, fn });
    }
  }
  const differences: Difference[] = [];
  /** Of the screen-space march's samples, the share that found a hit (so both of its branches are compared). */
  let screenSpaceHits = 0;
  for (const c of cases) {
    const data = packed(c.sig);
    const reference = glslOutputs(gl, c.sig, data, c.glsl);
    if (c.sig.name === 'shoal_screenSpaceReflection') for (let k = 0; k < COUNT; k++) if (reference[k * 4 + 2]! > 0) screenSpaceHits += 1 / COUNT;
    for (const { name, renderer } of backends) differences.push(compare(c.label, name, reference, await tslOutputs(renderer, c.sig, data, c.fn), c.sig.returns));
  }
  gl.dispose();
  for (const { renderer } of backends) renderer.dispose();
  return { functions: signatures.map((s) => s.name), generated: Object.keys(shoalNodes), octaveCases: cases.filter((c) => c.label.includes('octaves')).map((c) => c.label), differences, screenSpaceHits };
}

run().then(
  (result) => Object.assign(window, { shoalChunkEquivalence: result }),
  (error: Error) => Object.assign(window, { shoalChunkEquivalence: { error: `${error.message}\n${error.stack}` } }),
);
