// The target every headless-gl configuration draws into, as a post-processing chain draws: the
// frame's size, with a depth buffer, sRGB-encoded as the canvas is (so images and costs compare
// with a canvas frame's). headless-gl's emulated canvas cannot hand over its depth, which the
// screen-space reflection needs; a target can.
import { SRGBColorSpace, WebGLRenderTarget } from 'three';
import type { HeadlessRenderer } from '@shoal/testkit';

export function createViewTarget(kit: HeadlessRenderer): WebGLRenderTarget {
  const view = new WebGLRenderTarget(kit.width, kit.height, { depthBuffer: true });
  view.texture.colorSpace = SRGBColorSpace;
  return view;
}
