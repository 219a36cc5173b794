import { createHeadlessContext, destroyHeadlessContext, type HeadlessGL } from './headlessContext.js';
import { linkProgram } from './ShaderCompileError.js';

export type GLSLVersion = '300 es' | '100';

export interface EvaluateOptions {
  /** GLSL placed before the evaluation: functions, chunks, #defines. */
  source?: string;
  /** A GLSL expression of `x` (the vec4 input; `x1`…`x3` with moreInputs) whose value is a float, vec2, vec3 or vec4. */
  expression: string;
  /** One vec4 per evaluation: a flat Float32Array (length a multiple of 4) or an array of up-to-4-tuples. */
  inputs: Float32Array | ReadonlyArray<ArrayLike<number>>;
  /** Up to 3 more vec4 per evaluation, visible as `x1`, `x2`, `x3`; each as long as `inputs`. */
  moreInputs?: ReadonlyArray<Float32Array | ReadonlyArray<ArrayLike<number>>>;
  /** Shading language version of the generated fragment shader; default '300 es'. */
  version?: GLSLVersion;
}

/** Evaluations that one call may take: 4096² texels of RGBA32F (256 MiB both ways). */
export const MAX_EVALUATIONS = 4096 * 4096;
const ROW = 4096;
const MAX_EXTRA_INPUTS = 3;

const VERTEX_300 = `#version 300 es
in vec2 shoal_evalCorner;
void main() { gl_Position = vec4(shoal_evalCorner, 0.0, 1.0); }`;
const VERTEX_100 = `attribute vec2 shoal_evalCorner;
void main() { gl_Position = vec4(shoal_evalCorner, 0.0, 1.0); }`;
const WIDEN = `vec4 shoal_evalWiden(float v) { return vec4(v, 0.0, 0.0, 0.0); }
vec4 shoal_evalWiden(vec2 v) { return vec4(v, 0.0, 0.0); }
vec4 shoal_evalWiden(vec3 v) { return vec4(v, 0.0); }
vec4 shoal_evalWiden(vec4 v) { return v; }
`;

function fragmentSource(version: GLSLVersion, source: string, expression: string, extra: number): string {
  const names = Array.from({ length: extra + 1 }, (_, k) => (k === 0 ? 'x' : `x${k}`));
  if (version === '300 es') {
    return `#version 300 es
precision highp float;
precision highp int;
precision highp sampler2D;
${source}
${WIDEN}
${names.map((_, k) => `uniform sampler2D shoal_evalInputs${k};`).join('\n')}
out vec4 shoal_evalResult;
void main() {
${names.map((name, k) => `  vec4 ${name} = texelFetch(shoal_evalInputs${k}, ivec2(gl_FragCoord.xy), 0);`).join('\n')}
  shoal_evalResult = shoal_evalWiden(${expression});
}
`;
  }
  return `precision highp float;
${source}
${WIDEN}
${names.map((_, k) => `uniform sampler2D shoal_evalInputs${k};`).join('\n')}
uniform vec2 shoal_evalSize;
void main() {
${names.map((name, k) => `  vec4 ${name} = texture2D(shoal_evalInputs${k}, gl_FragCoord.xy / shoal_evalSize);`).join('\n')}
  gl_FragColor = shoal_evalWiden(${expression});
}
`;
}

function packInputs(inputs: EvaluateOptions['inputs']): { data: Float32Array; count: number } {
  if (inputs instanceof Float32Array) {
    if (inputs.length === 0 || inputs.length % 4 !== 0) {
      throw new RangeError(`evaluateGLSL: inputs as a Float32Array must hold a positive multiple of 4 numbers (one vec4 per evaluation), got ${inputs.length}`);
    }
    return { data: inputs, count: inputs.length / 4 };
  }
  if (!Array.isArray(inputs) || inputs.length === 0) {
    throw new TypeError('evaluateGLSL: inputs must be a non-empty Float32Array or array of numeric tuples');
  }
  const data = new Float32Array(inputs.length * 4);
  inputs.forEach((tuple, i) => {
    if (tuple.length < 1 || tuple.length > 4) throw new RangeError(`evaluateGLSL: inputs[${i}] must have 1 to 4 components, got ${tuple.length}`);
    for (let c = 0; c < tuple.length; c++) data[i * 4 + c] = tuple[c] ?? 0;
  });
  return { data, count: inputs.length };
}

/**
 * Evaluates GLSL expressions on the GPU, one vec4 per input vec4, through an RGBA32F render
 * target: the way to check shader functions against a float64 reference on the hardware that will
 * run them. Owns a small headless-gl context; call dispose() when done.
 */
export class GLSLEvaluator {
  readonly gl: HeadlessGL;
  private readonly programs = new Map<string, WebGLProgram>();
  private readonly quad: WebGLBuffer;
  private disposed = false;

  constructor() {
    this.gl = createHeadlessContext(1, 1);
    if (!this.gl.getExtension('EXT_color_buffer_float')) {
      destroyHeadlessContext(this.gl);
      throw new Error('GLSLEvaluator needs EXT_color_buffer_float (RGBA32F render targets), which this context lacks');
    }
    const quad = this.gl.createBuffer();
    if (!quad) throw new Error('GLSLEvaluator: could not create a buffer');
    this.quad = quad;
    this.gl.bindBuffer(this.gl.ARRAY_BUFFER, quad);
    this.gl.bufferData(this.gl.ARRAY_BUFFER, new Float32Array([-1, -1, 1, -1, -1, 1, 1, 1]), this.gl.STATIC_DRAW);
  }

  /** Compiles (and caches) the program only; throws ShaderCompileError on failure. */
  compile(source: string, expression = '0.0', version: GLSLVersion = '300 es'): void {
    this.program(version, source, expression, 0);
  }

  evaluate(options: EvaluateOptions): Float32Array {
    if (this.disposed) throw new Error('GLSLEvaluator: used after dispose()');
    if (typeof options?.expression !== 'string' || options.expression.trim() === '') {
      throw new TypeError('evaluateGLSL: expression must be a non-empty GLSL expression of x');
    }
    const version = options.version ?? '300 es';
    if (version !== '300 es' && version !== '100') throw new RangeError(`evaluateGLSL: version must be '300 es' or '100', got ${String(version)}`);
    const { data, count } = packInputs(options.inputs);
    if (count > MAX_EVALUATIONS) throw new RangeError(`evaluateGLSL: at most ${MAX_EVALUATIONS} inputs per call, got ${count}`);
    const more = options.moreInputs ?? [];
    if (!Array.isArray(more) || more.length > MAX_EXTRA_INPUTS) {
      throw new RangeError(`evaluateGLSL: moreInputs must be an array of at most ${MAX_EXTRA_INPUTS} input sets`);
    }
    const sets = [data, ...more.map((set, k) => {
      const packed = packInputs(set);
      if (packed.count !== count) throw new RangeError(`evaluateGLSL: moreInputs[${k}] has ${packed.count} vec4s, inputs has ${count}`);
      return packed.data;
    })];

    const gl = this.gl;
    const program = this.program(version, options.source ?? '', options.expression, sets.length - 1);
    const width = Math.min(count, ROW);
    const height = Math.ceil(count / width);

    const textures = sets.map(() => gl.createTexture());
    const output = gl.createTexture();
    const framebuffer = gl.createFramebuffer();
    try {
      gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
      sets.forEach((set, k) => {
        const padded = set.length === width * height * 4 ? set : new Float32Array(width * height * 4);
        if (padded !== set) padded.set(set);
        gl.activeTexture(gl.TEXTURE0 + k);
        gl.bindTexture(gl.TEXTURE_2D, textures[k]!);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
        gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, width, height, 0, gl.RGBA, gl.FLOAT, padded);
      });

      gl.activeTexture(gl.TEXTURE0 + sets.length);
      gl.bindTexture(gl.TEXTURE_2D, output);
      gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, width, height, 0, gl.RGBA, gl.FLOAT, null);
      gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
      gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, output, 0);
      const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
      if (status !== gl.FRAMEBUFFER_COMPLETE) throw new Error(`evaluateGLSL: RGBA32F framebuffer incomplete (status 0x${status.toString(16)})`);

      gl.useProgram(program);
      sets.forEach((_, k) => gl.uniform1i(gl.getUniformLocation(program, `shoal_evalInputs${k}`), k));
      const size = gl.getUniformLocation(program, 'shoal_evalSize');
      if (size) gl.uniform2f(size, width, height);
      const corner = gl.getAttribLocation(program, 'shoal_evalCorner');
      gl.bindBuffer(gl.ARRAY_BUFFER, this.quad);
      gl.enableVertexAttribArray(corner);
      gl.vertexAttribPointer(corner, 2, gl.FLOAT, false, 0, 0);
      gl.viewport(0, 0, width, height);
      gl.disable(gl.BLEND);
      gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4);

      const result = new Float32Array(width * height * 4);
      gl.readPixels(0, 0, width, height, gl.RGBA, gl.FLOAT, result);
      const error = gl.getError();
      if (error !== gl.NO_ERROR) throw new Error(`evaluateGLSL: WebGL error 0x${error.toString(16)} during evaluation`);
      return result.length === count * 4 ? result : result.slice(0, count * 4);
    } finally {
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      gl.bindTexture(gl.TEXTURE_2D, null);
      gl.deleteFramebuffer(framebuffer);
      for (const texture of textures) gl.deleteTexture(texture);
      gl.deleteTexture(output);
      gl.activeTexture(gl.TEXTURE0);
    }
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    for (const program of this.programs.values()) this.gl.deleteProgram(program);
    this.programs.clear();
    this.gl.deleteBuffer(this.quad);
    destroyHeadlessContext(this.gl);
  }

  private program(version: GLSLVersion, source: string, expression: string, extra: number): WebGLProgram {
    const fragment = fragmentSource(version, source, expression, extra);
    const cached = this.programs.get(fragment);
    if (cached) return cached;
    const program = linkProgram(this.gl, version === '300 es' ? VERTEX_300 : VERTEX_100, fragment);
    this.programs.set(fragment, program);
    return program;
  }
}

let shared: GLSLEvaluator | null = null;

/** Evaluates on a shared evaluator, created on first use; disposeSharedEvaluator() frees it. */
export function evaluateGLSL(options: EvaluateOptions): Float32Array {
  shared ??= new GLSLEvaluator();
  return shared.evaluate(options);
}

export function disposeSharedEvaluator(): void {
  shared?.dispose();
  shared = null;
}
