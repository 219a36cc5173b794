import * as THREE from 'three';
import { readCapabilities, type GLCapabilities } from './capabilities.js';
import { assertSize, createHeadlessContext, destroyHeadlessContext, type HeadlessGL } from './headlessContext.js';
import { HeadlessCanvas } from './HeadlessCanvas.js';
import { flipRows, type FloatImage, type RGBA8Image } from './images.js';

export interface HeadlessRendererOptions {
  width: number;
  height: number;
  /** Passed to WebGLRenderer (antialias is ignored: headless-gl forces it off). */
  renderer?: Omit<THREE.WebGLRendererParameters, 'canvas' | 'context'>;
}

export interface ReadRect {
  x?: number;
  y?: number;
  width?: number;
  height?: number;
}

/** A THREE.WebGLRenderer on a headless-gl WebGL2 context, for tests and offline renders in node. */
export class HeadlessRenderer {
  readonly gl: HeadlessGL;
  readonly canvas: HeadlessCanvas;
  readonly renderer: THREE.WebGLRenderer;
  private disposed = false;

  constructor(options: HeadlessRendererOptions) {
    if (typeof options !== 'object' || options === null) throw new TypeError('createHeadlessRenderer: options must be an object { width, height }');
    assertSize('width', options.width);
    assertSize('height', options.height);
    this.gl = createHeadlessContext(options.width, options.height, { antialias: false, preserveDrawingBuffer: true });
    this.canvas = new HeadlessCanvas(this.gl, options.width, options.height);
    this.renderer = new THREE.WebGLRenderer({
      ...options.renderer,
      antialias: false,
      canvas: this.canvas as unknown as HTMLCanvasElement,
      context: this.gl,
    });
    this.renderer.setSize(options.width, options.height, false);
  }

  get width(): number {
    return this.gl.drawingBufferWidth;
  }
  get height(): number {
    return this.gl.drawingBufferHeight;
  }

  capabilities(): GLCapabilities {
    this.assertAlive();
    return readCapabilities(this.gl);
  }

  /**
   * Reads the canvas (no target) or a render target as a top-down image. The kit allocates the
   * buffer: headless-gl crashes the process on a readPixels into a buffer that is too small.
   * 'rgba8' from a float target clamps to [0,1]; 'float32' from an 8-bit target gives value/255.
   */
  readPixels(target?: THREE.WebGLRenderTarget | null, format?: 'rgba8', rect?: ReadRect): RGBA8Image;
  readPixels(target: THREE.WebGLRenderTarget | null | undefined, format: 'float32', rect?: ReadRect): FloatImage;
  readPixels(target: THREE.WebGLRenderTarget | null = null, format: 'rgba8' | 'float32' = 'rgba8', rect: ReadRect = {}): RGBA8Image | FloatImage {
    this.assertAlive();
    const fullWidth = target ? target.width : this.width;
    const fullHeight = target ? target.height : this.height;
    const x = rect.x ?? 0;
    const y = rect.y ?? 0;
    const width = rect.width ?? fullWidth - x;
    const height = rect.height ?? fullHeight - y;
    if (!Number.isInteger(x) || x < 0 || x >= fullWidth) throw new RangeError(`readPixels: x must be an integer in [0, ${fullWidth - 1}], got ${x}`);
    if (!Number.isInteger(y) || y < 0 || y >= fullHeight) throw new RangeError(`readPixels: y must be an integer in [0, ${fullHeight - 1}], got ${y}`);
    assertSize('readPixels: width', width, fullWidth - x);
    assertSize('readPixels: height', height, fullHeight - y);
    // rect.y counts from the top, like the returned image.
    const glY = fullHeight - y - height;
    const type = target ? target.texture.type : THREE.UnsignedByteType;
    let raw: Uint8Array | Float32Array;
    if (type === THREE.FloatType) raw = new Float32Array(width * height * 4);
    else if (type === THREE.HalfFloatType) raw = new Float32Array(width * height * 4);
    else if (type === THREE.UnsignedByteType) raw = new Uint8Array(width * height * 4);
    else throw new TypeError(`readPixels: render targets of texture type ${type} are not supported (use UnsignedByteType, HalfFloatType or FloatType)`);
    // three logs and reads nothing from any other format, and the buffer holds four channels
    if (target && target.texture.format !== THREE.RGBAFormat) throw new TypeError(`readPixels: render targets of texture format ${target.texture.format} are not supported (use RGBAFormat)`);

    // errors left by earlier calls are not this read's: clear them, to name only its own below
    while (this.gl.getError() !== this.gl.NO_ERROR && !this.gl.isContextLost());
    if (target) {
      this.assertReadable(target);
      if (type === THREE.HalfFloatType) {
        const half = new Uint16Array(width * height * 4);
        this.renderer.readRenderTargetPixels(target, x, glY, width, height, half);
        for (let i = 0; i < half.length; i++) raw[i] = THREE.DataUtils.fromHalfFloat(half[i] ?? 0);
      } else {
        this.renderer.readRenderTargetPixels(target, x, glY, width, height, raw);
      }
    } else {
      this.renderer.setRenderTarget(null);
      this.gl.readPixels(x, glY, width, height, this.gl.RGBA, this.gl.UNSIGNED_BYTE, raw);
    }
    const failed = this.gl.getError();
    if (failed !== this.gl.NO_ERROR) throw new Error(`readPixels: WebGL error 0x${failed.toString(16)} while reading, so the pixels are not the frame's`);
    flipRows(raw, width, height);

    if (format === 'float32') {
      const data = raw instanceof Float32Array ? raw : Float32Array.from(raw, (v) => v / 255);
      return { width, height, data };
    }
    if (raw instanceof Uint8Array) return { width, height, data: raw };
    const bytes = new Uint8Array(raw.length);
    for (let i = 0; i < raw.length; i++) bytes[i] = Math.round(Math.min(1, Math.max(0, raw[i] ?? 0)) * 255);
    return { width, height, data: bytes };
  }

  /**
   * Plays a lost and restored context to the renderer (three's webglcontextlost and
   * webglcontextrestored handlers): three forgets every GPU resource it made and starts over,
   * while headless-gl's context stays whole — to test that what was on the GPU is made again.
   */
  simulateContextLoss(): void {
    this.assertAlive();
    this.canvas.dispatch('webglcontextlost');
    this.canvas.dispatch('webglcontextrestored');
  }

  /** Resizes the canvas and the drawing buffer. */
  setSize(width: number, height: number): void {
    this.assertAlive();
    assertSize('width', width);
    assertSize('height', height);
    this.renderer.setSize(width, height, false);
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    try {
      this.renderer.dispose();
    } catch (error) {
      // three r163 (the oldest in the peer range) ends dispose() by stopping its animation loop on
      // `self`, which node lacks: everything else was freed by then
      if (!(error instanceof TypeError && /cancelAnimationFrame/.test(error.message))) throw error;
    }
    destroyHeadlessContext(this.gl);
  }

  private assertAlive(): void {
    if (this.disposed) throw new Error('HeadlessRenderer: used after dispose()');
  }

  /**
   * What three's readRenderTargetPixels passes over with at most a log, leaving the buffer at zeros
   * that a test would read as black (or, divided, as NaN): a target never drawn to (no framebuffer
   * yet: nothing is read) or one whose framebuffer is incomplete (its readPixels fails). Throws.
   */
  private assertReadable(target: THREE.WebGLRenderTarget): void {
    const { renderer, gl } = this;
    if (gl.isContextLost()) throw new Error('readPixels: the WebGL context is lost');
    if (!(renderer.properties.get(target) as { __webglFramebuffer?: unknown }).__webglFramebuffer) throw new Error('readPixels: the render target was never drawn to, so it holds nothing to read');
    const previous = [renderer.getRenderTarget(), renderer.getActiveCubeFace(), renderer.getActiveMipmapLevel()] as const;
    renderer.setRenderTarget(target);
    const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
    renderer.setRenderTarget(...previous);
    if (status !== gl.FRAMEBUFFER_COMPLETE) throw new Error(`readPixels: the render target's framebuffer is incomplete (status 0x${status.toString(16)}), so nothing can be read from it`);
  }
}

export function createHeadlessRenderer(options: HeadlessRendererOptions): HeadlessRenderer {
  return new HeadlessRenderer(options);
}
