import type { HeadlessGL } from './headlessContext.js';

/**
 * Just enough of an HTMLCanvasElement for THREE.WebGLRenderer: a size that, when three sets it,
 * resizes headless-gl's drawing buffer (which has no canvas of its own), a style object and
 * event listeners, which only `dispatch` calls (a headless context is never lost by itself: a test
 * can play a loss and a restore with HeadlessRenderer.simulateContextLoss).
 */
export class HeadlessCanvas {
  readonly style: Record<string, string> = {};
  private readonly listeners = new Map<string, Set<(event: { type: string; preventDefault(): void }) => void>>();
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
  addEventListener(type: string, listener: (event: { type: string; preventDefault(): void }) => void): void {
    let forType = this.listeners.get(type);
    if (!forType) this.listeners.set(type, (forType = new Set()));
    forType.add(listener);
  }
  removeEventListener(type: string, listener: (event: { type: string; preventDefault(): void }) => void): void {
    this.listeners.get(type)?.delete(listener);
  }

  /** Calls the listeners of `type` with an event whose preventDefault does nothing. */
  dispatch(type: string): void {
    for (const listener of [...(this.listeners.get(type) ?? [])]) listener({ type, preventDefault() {} });
  }

  private resizeDrawingBuffer(): void {
    this.gl.getExtension('STACKGL_resize_drawingbuffer')?.resize(this.widthValue, this.heightValue);
  }
}
