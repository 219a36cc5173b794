import { GLSLEvaluator, type EvaluateOptions } from '@shoal/testkit';

/** One evaluator (one headless-gl context) per test file, freed after it. */
export function useEvaluator(): { evaluate: (options: EvaluateOptions) => Float32Array; get: () => GLSLEvaluator } {
  let evaluator: GLSLEvaluator | null = null;
  const get = (): GLSLEvaluator => (evaluator ??= new GLSLEvaluator());
  afterAll(() => {
    evaluator?.dispose();
    evaluator = null;
  });
  return { evaluate: (options) => get().evaluate(options), get };
}
