import { GLSLEvaluator, ShaderCompileError, MAX_EVALUATIONS } from '@shoal/testkit';

describe('GLSLEvaluator', () => {
  let evaluator: GLSLEvaluator;
  beforeAll(() => {
    evaluator = new GLSLEvaluator();
  });
  afterAll(() => evaluator.dispose());

  it('evaluates 1,000,000 inputs in one call, each in its own texel', () => {
    const n = 1_000_000;
    const inputs = new Float32Array(n * 4);
    for (let i = 0; i < n; i++) inputs.set([i, -i, i * 0.5, 1], i * 4);
    const out = evaluator.evaluate({ expression: 'vec4(x.x * 2.0 + 1.0, x.y, x.z + x.w, gl_FragCoord.x)', inputs });
    expect(out.length).toBe(n * 4);
    for (let i = 0; i < n; i += 997) {
      expect(out[i * 4]).toBe(i * 2 + 1); // exact: integers below 2^24
      expect(out[i * 4 + 1]).toBe(-i);
      expect(out[i * 4 + 2]).toBe(i * 0.5 + 1);
    }
    expect(out[(n - 1) * 4]).toBe((n - 1) * 2 + 1);
  });

  it('widens float, vec2 and vec3 results and runs GLSL ES 1.00', () => {
    expect(Array.from(evaluator.evaluate({ expression: 'x.x + x.y', inputs: [[1, 2]] }))).toEqual([3, 0, 0, 0]);
    expect(Array.from(evaluator.evaluate({ expression: 'x.yx', inputs: [[1, 2]] }))).toEqual([2, 1, 0, 0]);
    expect(Array.from(evaluator.evaluate({ expression: 'x.zyx * 2.0', inputs: [[1, 2, 3]], version: '100' }))).toEqual([6, 4, 2, 0]);
  });

  it('takes up to three more input sets as x1, x2, x3', () => {
    const out = evaluator.evaluate({ expression: 'x + x1 + x2 + x3', inputs: [[1]], moreInputs: [[[10]], [[100]], [[1000]]] });
    expect(out[0]).toBe(1111);
  });

  it('throws compile errors with the log and the offending source lines numbered', () => {
    let error: unknown;
    try {
      evaluator.evaluate({ source: 'float f(float a) {\n  return a * undefinedThing;\n}', expression: 'f(x.x)', inputs: [[1]] });
    } catch (caught) {
      error = caught;
    }
    expect(error).toBeInstanceOf(ShaderCompileError);
    const message = (error as Error).message;
    expect(message).toMatch(/fragment shader failed to compile/);
    expect(message).toMatch(/undefinedThing/);
    expect(message).toMatch(/^> +\d+ \|   return a \* undefinedThing;$/m);
  });

  it.each([
    [{ expression: 'x', inputs: new Float32Array(6) }, RangeError, /multiple of 4/],
    [{ expression: 'x', inputs: new Float32Array(0) }, RangeError, /positive multiple of 4/],
    [{ expression: 'x', inputs: [] }, TypeError, /non-empty/],
    [{ expression: 'x', inputs: [[1, 2, 3, 4, 5]] }, RangeError, /inputs\[0\] must have 1 to 4 components/],
    [{ expression: '', inputs: [[1]] }, TypeError, /expression must be a non-empty/],
    [{ expression: 'x', inputs: [[1]], version: '310 es' }, RangeError, /version must be/],
    [{ expression: 'x', inputs: [[1]], moreInputs: [[[1], [2]]] }, RangeError, /moreInputs\[0\] has 2 vec4s, inputs has 1/],
    [{ expression: 'x', inputs: [[1]], moreInputs: [[[1]], [[1]], [[1]], [[1]]] }, RangeError, /at most 3/],
    [{ expression: 'x', inputs: new Float32Array((MAX_EVALUATIONS + 1) * 4) }, RangeError, /at most 16777216 inputs/],
  ])('rejects bad arguments with an error naming them (%#)', (options, type, message) => {
    expect(() => evaluator.evaluate(options as never)).toThrow(type);
    expect(() => evaluator.evaluate(options as never)).toThrow(message);
  });

  it('refuses use after dispose', () => {
    const other = new GLSLEvaluator();
    other.dispose();
    expect(() => other.evaluate({ expression: 'x', inputs: [[1]] })).toThrow(/after dispose/);
  });
});
