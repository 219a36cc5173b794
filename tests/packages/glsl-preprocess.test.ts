// The preprocessor that readies the GLSL chunks for three's transpiler (the WebGPU path's
// generated TSL): guards and options decided, macros substituted, what it cannot do refused.
import { preprocessGlsl } from '@shoal/build-tools/glsl-preprocess';

const squash = (glsl: string): string => glsl.replace(/\s+/g, ' ').trim();

it('keeps the branch its defines select, at every depth', () => {
  const source = ['#ifdef A', 'a();', '#elif defined(B) && !defined(C)', 'b();', '#else', '#ifndef D', 'd();', '#endif', '#endif'].join('\n');
  expect(squash(preprocessGlsl(source, { A: '' }))).toBe('a();');
  expect(squash(preprocessGlsl(source, { B: '' }))).toBe('b();');
  expect(squash(preprocessGlsl(source, { B: '', C: '' }))).toBe('d();');
  expect(squash(preprocessGlsl(source, { D: '' }))).toBe('');
});

it('includes a guarded chunk once and reads __VERSION__', () => {
  const chunk = '#if !defined(G) || defined(GLSLIFY)\n#define G\nfloat f() { return 1.0; }\n#endif\n';
  expect(preprocessGlsl(chunk + chunk).match(/float f/g)).toHaveLength(1);
  const versioned = '#if __VERSION__ >= 300\nnew();\n#else\nold();\n#endif';
  expect(squash(preprocessGlsl(versioned, {}, 300))).toBe('new();');
  expect(squash(preprocessGlsl(versioned, {}, 100))).toBe('old();');
});

it('substitutes the object-like macros a chunk defines, and drops comments and other directives', () => {
  const out = preprocessGlsl('#define STEPS 24 // steps\n#pragma glslify: x = require(./x.glsl)\n/* note */ for (int k = 0; k < STEPS; k++) {} // loop');
  expect(squash(out)).toBe('for (int k = 0; k < 24; k++) {}');
});

it("follows a macro that names another (as noise/fbm-filtered.glsl's count names the fbm's), whichever was defined first", () => {
  const chunk = '#ifndef N\n#define N 3\n#endif\n#ifndef M\n#define M N\n#endif\n#if M > 2\nmany();\n#endif\nfor (int k = 0; k < M; k++) {}';
  expect(squash(preprocessGlsl(chunk))).toBe('many(); for (int k = 0; k < 3; k++) {}');
  expect(squash(preprocessGlsl(chunk, { N: 2 }))).toBe('for (int k = 0; k < 2; k++) {}');
  expect(squash(preprocessGlsl(chunk, { M: 5 }))).toBe('many(); for (int k = 0; k < 5; k++) {}');
});

it('refuses what it cannot translate faithfully', () => {
  expect(() => preprocessGlsl('#define SQ(x) ((x) * (x))')).toThrow(/function-like macro SQ/);
  expect(() => preprocessGlsl('#if A\n')).toThrow(/without #endif/);
  expect(() => preprocessGlsl('#endif')).toThrow(/without #if/);
  expect(() => preprocessGlsl('#if foo(1)\n#endif')).toThrow(/cannot evaluate/);
});
