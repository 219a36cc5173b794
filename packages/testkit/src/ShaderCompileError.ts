/** A shader that failed to compile or link: the driver's log with the offending lines, numbered. */
export class ShaderCompileError extends Error {
  constructor(
    readonly stage: 'vertex' | 'fragment' | 'link',
    readonly log: string,
    readonly source: string,
  ) {
    super(`${stage === 'link' ? 'Program failed to link' : `${stage} shader failed to compile`}:\n${log.trim()}\n${excerpt(log, source)}`);
    this.name = 'ShaderCompileError';
  }
}

/** Source lines named in a GLSL info log (`ERROR: 0:12: …`), each with two lines of context. */
function excerpt(log: string, source: string): string {
  const lines = source.split('\n');
  const named = new Set<number>();
  for (const match of log.matchAll(/(?:ERROR|WARNING):\s*\d+:(\d+)/g)) named.add(Number(match[1]));
  if (named.size === 0) return numbered(lines, 1, lines.length, named);
  const shown: string[] = [];
  for (const line of [...named].sort((a, b) => a - b)) {
    shown.push(numbered(lines, Math.max(1, line - 2), Math.min(lines.length, line + 2), named));
  }
  return shown.join('\n    ...\n');
}

function numbered(lines: string[], from: number, to: number, marked: Set<number>): string {
  const width = String(to).length;
  const out: string[] = [];
  for (let n = from; n <= to; n++) {
    out.push(`${marked.has(n) ? '>' : ' '} ${String(n).padStart(width)} | ${lines[n - 1] ?? ''}`);
  }
  return out.join('\n');
}

/** Compiles and links a program, or throws ShaderCompileError with the log and numbered source. */
export function linkProgram(gl: WebGL2RenderingContext, vertexSource: string, fragmentSource: string): WebGLProgram {
  const shaders: WebGLShader[] = [];
  const compile = (type: number, stage: 'vertex' | 'fragment', source: string): WebGLShader => {
    const shader = gl.createShader(type);
    if (!shader) throw new Error(`could not create a ${stage} shader (context lost?)`);
    shaders.push(shader);
    gl.shaderSource(shader, source);
    gl.compileShader(shader);
    if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS)) {
      const log = gl.getShaderInfoLog(shader) ?? '';
      for (const s of shaders) gl.deleteShader(s);
      throw new ShaderCompileError(stage, log, source);
    }
    return shader;
  };
  const vertex = compile(gl.VERTEX_SHADER, 'vertex', vertexSource);
  const fragment = compile(gl.FRAGMENT_SHADER, 'fragment', fragmentSource);
  const program = gl.createProgram();
  if (!program) throw new Error('could not create a program (context lost?)');
  gl.attachShader(program, vertex);
  gl.attachShader(program, fragment);
  gl.linkProgram(program);
  gl.deleteShader(vertex);
  gl.deleteShader(fragment);
  if (!gl.getProgramParameter(program, gl.LINK_STATUS)) {
    const log = gl.getProgramInfoLog(program) ?? '';
    gl.deleteProgram(program);
    throw new ShaderCompileError('link', log, `${vertexSource}\n// ---- fragment\n${fragmentSource}`);
  }
  return program;
}
