// Image comparisons and compiled-program lookups several suites share.
import * as THREE from 'three';
import { preprocessGLSL, type HeadlessRenderer, type RGBA8Image } from '@shoal/testkit';

/** The largest channel difference between two images, 0–255. */
export function maxDiff(a: RGBA8Image, b: RGBA8Image): number {
  let worst = 0;
  for (let i = 0; i < a.data.length; i++) worst = Math.max(worst, Math.abs(a.data[i]! - b.data[i]!));
  return worst;
}

/**
 * How two RGBA images (flat arrays of one layout) differ over their colour channels, alpha left
 * out: the mean and largest difference, and the share of channels off by more than `over`.
 */
export function channelDifference(a: ArrayLike<number>, b: ArrayLike<number>, over = 4): { mean: number; worst: number; off: number } {
  let sum = 0;
  let worst = 0;
  let off = 0;
  let channels = 0;
  for (let k = 0; k < a.length; k++) {
    if (k % 4 === 3) continue;
    const d = Math.abs(a[k]! - b[k]!);
    sum += d;
    worst = Math.max(worst, d);
    if (d > over) off++;
    channels++;
  }
  return { mean: sum / channels, worst, off: off / channels };
}

/**
 * The code three compiled for a material's vertex or fragment shader (after a render), as the
 * compiler keeps it (preprocessor resolved), comments stripped.
 */
export function compiledCode(kit: HeadlessRenderer, material: THREE.Material, stage: 'vertex' | 'fragment'): string {
  const program = (kit.renderer.properties.get(material) as { currentProgram: { program: WebGLProgram } }).currentProgram.program;
  const gl = kit.renderer.getContext();
  const type = stage === 'vertex' ? gl.VERTEX_SHADER : gl.FRAGMENT_SHADER;
  const shader = gl.getAttachedShaders(program)!.find((s) => gl.getShaderParameter(s, gl.SHADER_TYPE) === type)!;
  return preprocessGLSL(gl.getShaderSource(shader)!).replace(/\/\/[^\n]*/g, '').replace(/\/\*[\s\S]*?\*\//g, '');
}

/**
 * The scene rendered `renders` times into a linear float target with a depth buffer, as a
 * post-processing chain draws (headless-gl's canvas cannot hand over its depth): the last
 * render's pixels, rows bottom-up. A second render gives the water what it keeps from the frame
 * before.
 */
export function floatFrame(kit: HeadlessRenderer, scene: THREE.Scene, camera: THREE.Camera, renders = 1): Float32Array {
  const size = kit.renderer.getSize(new THREE.Vector2());
  const view = new THREE.WebGLRenderTarget(size.x, size.y, { type: THREE.FloatType, depthBuffer: true });
  kit.renderer.setRenderTarget(view);
  for (let i = 0; i < renders; i++) kit.renderer.render(scene, camera);
  const pixels = kit.readPixels(view, 'float32').data;
  kit.renderer.setRenderTarget(null);
  view.dispose();
  return pixels;
}
