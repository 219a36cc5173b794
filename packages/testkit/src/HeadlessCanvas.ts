import type { HeadlessGL } from './headlessContext.js';

/**
 * Just enough of an HTMLCanvasElement for THREE.WebGLRenderer: a size that, when three sets it,
 * resizes headless-gl's drawing buffer (which has no canvas of its own), a style object and
 * inert event listeners (a headless context is never lost by the browser).
 */
export class HeadlessCanvas {
  readonly style: Record<string, string> = {};
  private widthValue: number;
  private heightValue: number;

  constructor(private readonly gl: HeadlessGL, width: number, height: number) {
    this.widthValue = width;
    this.heightValue = height;
  }

  get width(): number {
    return this.widthValue;
  }
  set width(value: number) {
    this.widthValue = Math.max(1, Math.floor(value));
    this.resizeDrawingBuffer();
  }
  get height(): number {
    return this.heightValue;
  }
  set height(value: number) {
    this.heightValue = Math.max(1, Math.floor(value));
    this.resizeDrawingBuffer();
  }

  getContext(): HeadlessGL {
    return this.gl;
  }
  addEventListener(): void {}
  removeEventListener(): void {}

  private resizeDrawingBuffer(): void {
    this.gl.getExtension('STACKGL_resize_drawingbuffer')?.resize(this.widthValue, this.heightValue);
  }
}
