import createGL from 'gl';

/** A WebGL2 context from headless-gl, with its stack.gl extensions. */
export type HeadlessGL = WebGL2RenderingContext & createGL.StackGLExtension;

/** The largest side the kit creates; headless-gl's ANGLE backend allows 16384, most GPUs too. */
export const MAX_CONTEXT_SIDE = 16384;

export const XVFB_HINT =
  'headless-gl needs an X display. Run under Xvfb, for example:\n' +
  '  xvfb-run -a -s "-screen 0 1280x1024x24" <your command>\n' +
  '(Debian/Ubuntu: apt-get install xvfb xauth libgl1-mesa-dri libgl1 libegl1; `npm test` does this wrapping itself.)';

/** Thrown when no WebGL2 context can be created because there is no X display. */
export class NoDisplayError extends Error {
  constructor(detail: string) {
    super(`${detail}\n${XVFB_HINT}`);
    this.name = 'NoDisplayError';
  }
}

export function assertSize(name: string, value: unknown, max = MAX_CONTEXT_SIDE): asserts value is number {
  if (typeof value !== 'number' || !Number.isInteger(value) || value < 1 || value > max) {
    throw new RangeError(`${name} must be an integer in [1, ${max}], got ${String(value)}`);
  }
}

/**
 * Creates a headless WebGL2 context of the given drawing-buffer size. Throws NoDisplayError with
 * instructions when there is no X display (headless-gl returns null there), never a null context.
 */
export function createHeadlessContext(width: number, height: number, attributes: WebGLContextAttributes = {}): HeadlessGL {
  assertSize('width', width);
  assertSize('height', height);
  if (!process.env.DISPLAY) {
    throw new NoDisplayError('No X display: the DISPLAY environment variable is not set.');
  }
  const gl = createGL(width, height, { ...attributes, createWebGL2Context: true });
  if (!gl) {
    throw new NoDisplayError(`headless-gl could not create a WebGL2 context on DISPLAY=${process.env.DISPLAY}.`);
  }
  return gl as HeadlessGL;
}

/** Frees a headless-gl context now rather than at garbage collection. */
export function destroyHeadlessContext(gl: HeadlessGL): void {
  gl.getExtension('STACKGL_destroy_context')?.destroy();
  // A browser's dead context ignores calls; headless-gl's throws. three before r165 leaves a
  // disposed renderer listening to the geometries, textures and targets it drew, and frees them in
  // it when they are disposed later: let those frees do nothing, as they would in a browser.
  const dead = gl as unknown as Record<string, unknown>;
  for (const name of ['deleteBuffer', 'deleteTexture', 'deleteFramebuffer', 'deleteRenderbuffer', 'deleteVertexArray', 'deleteProgram', 'deleteShader', 'bindFramebuffer', 'bindRenderbuffer', 'bindVertexArray', 'bindBuffer', 'bindTexture']) {
    if (typeof dead[name] === 'function') dead[name] = () => undefined;
  }
}
