// preprocessGLSL: what a GLSL compiler keeps after its preprocessor (for tests of compiled programs).
import { preprocessGLSL } from '@shoal/testkit';

describe('preprocessGLSL', () => {
  it('keeps the live branches of #if, #ifdef, #ifndef, #elif and #else, nested, with the #defines met on the way', () => {
    const source = [
      '#version 300 es',
      '#define N 2',
      '#define EMPTY',
      '#if N > 0',
      'a;',
      '#if N < 0',
      'b;',
      '#elif defined(EMPTY) && N == 2',
      'c;',
      '#else',
      'd;',
      '#endif',
      '#else',
      'e;',
      '#endif',
      '#ifdef MISSING',
      'f;',
      '#elif 1',
      'g;',
      '#endif',
      '#ifndef MISSING',
      '#define LATER 3',
      '#endif',
      '#if LATER == 3 || UNDEFINED_IS_ZERO',
      'h;',
      '#endif',
      '#undef N',
      '#if defined N',
      'i;',
      '#endif',
    ].join('\n');
    expect(preprocessGLSL(source).split('\n')).toEqual(['#version 300 es', 'a;', 'c;', 'g;', 'h;']);
  });

  it('predefines GL_ES and __VERSION__ as the compiler does', () => {
    const branch = '#if __VERSION__ >= 300 && defined(GL_ES)\nes3;\n#else\nes1;\n#endif';
    expect(preprocessGLSL(`#version 300 es\n${branch}`)).toBe('#version 300 es\nes3;');
    expect(preprocessGLSL(branch)).toBe('es1;');
  });

  it('takes defines from outside, and a dead block keeps its #defines out', () => {
    expect(preprocessGLSL('#ifdef X\n#define Y\n#endif\n#ifdef Y\nyes;\n#endif', { X: '' })).toBe('yes;');
    expect(preprocessGLSL('#ifdef X\n#define Y\n#endif\n#ifdef Y\nyes;\n#endif')).toBe('');
  });

  it('refuses an unbalanced block or an expression it cannot evaluate, naming it', () => {
    expect(() => preprocessGLSL('#if 1\na;')).toThrow(/not closed by #endif/);
    expect(() => preprocessGLSL('#endif')).toThrow(/without an open #if/);
    expect(() => preprocessGLSL('#define F(x) x\n#if F(1) > "a"\n#endif')).toThrow(/cannot evaluate/);
  });
});
