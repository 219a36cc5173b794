import { DepthFormat, DepthStencilFormat, FloatType, UnsignedInt248Type, UnsignedIntType, UnsignedShortType, type DepthTexturePixelFormat, type TextureDataType } from 'three';

/** How a three DepthTexture stores depth: what a blit of a framebuffer's depth must match. */
export interface DepthLayout {
  type: TextureDataType;
  format: DepthTexturePixelFormat;
}

const layout = (type: TextureDataType, stencil: boolean): DepthLayout => ({ type, format: stencil ? DepthStencilFormat : DepthFormat });
/** For the canvas, likeliest first: browsers give it a packed depth-stencil even without a stencil (Chromium does). */
const CANVAS_LAYOUTS: readonly DepthLayout[] = [layout(UnsignedInt248Type, true), layout(UnsignedIntType, false), layout(FloatType, false), layout(UnsignedShortType, false), layout(FloatType, true)];

/**
 * The depth layouts a three depth texture could copy the framebuffer being drawn into (a blit
 * needs formats that match), likeliest first: a target's, as it reports it; for the canvas the
 * usual ones (its depth cannot be asked for everywhere: headless-gl emulates it). None without
 * depth. The queries stall: call this once per framebuffer, not per frame.
 */
export function drawnDepthLayouts(gl: WebGL2RenderingContext): readonly DepthLayout[] {
  if (gl.getParameter(gl.DRAW_FRAMEBUFFER_BINDING) === null) return gl.getContextAttributes()?.depth ? CANVAS_LAYOUTS : [];
  const ask = (point: number, name: number): number | null => gl.getFramebufferAttachmentParameter(gl.DRAW_FRAMEBUFFER, point, name) as number | null;
  if (ask(gl.DEPTH_ATTACHMENT, gl.FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE) === gl.NONE) return [];
  const bits = ask(gl.DEPTH_ATTACHMENT, gl.FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE) ?? 0;
  if (!bits) return [];
  const float = ask(gl.DEPTH_ATTACHMENT, gl.FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE) === gl.FLOAT;
  const stencil = ask(gl.STENCIL_ATTACHMENT, gl.FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE) !== gl.NONE && (ask(gl.STENCIL_ATTACHMENT, gl.FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE) ?? 0) > 0;
  return [layout(float ? FloatType : bits <= 16 ? UnsignedShortType : stencil ? UnsignedInt248Type : UnsignedIntType, stencil)];
}
