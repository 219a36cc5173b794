// GLSL → TSL at build time, through three's own transpiler (three/examples/jsm/transpiler:
// GLSLDecoder → TSLEncoder), so the chunks in shaders/ stay the one source of the shading and the
// WebGPU path never holds a second, hand-written copy. Repairs to its output:
// - a local that is assigned after its declaration must be a TSL variable (.toVar()), or the
//   assignment writes to a shared expression node;
// - an `out` or `inout` parameter must be the caller's node, not the transpiler's local copy of it
//   (it copies every written parameter): the function is emitted without a layout, so TSL
//   inlines it and the writes reach the caller's variable; its other parameters then arrive as
//   given (a JS number, say), so each is made a node first;
// - a negated literal that is then operated on comes out as `- 0.5.mul( x )` (not JS): for a
//   product or quotient it is `float( - 0.5 ).mul( x )`; any other such case stops the build;
// - a function that takes a sampler2D is emitted without a layout too (inlined: a texture node
//   is not a value a TSL function layout can pass), and the sampler arrives as given — any
//   object with a sample(uv) that returns a texture node, so a caller may adapt the lookup;
// - the import line goes: the generated module imports from 'three/tsl' itself, once.
import GLSLDecoder from 'three/examples/jsm/transpiler/GLSLDecoder.js';
import TSLEncoder from 'three/examples/jsm/transpiler/TSLEncoder.js';
import Transpiler from 'three/examples/jsm/transpiler/Transpiler.js';

const ASSIGNING = ['assign', 'addAssign', 'subAssign', 'mulAssign', 'divAssign'];

/** The functions (Fn) of plain GLSL as TSL source, with the TSL names they use. */
export function glslToTsl(glsl) {
  const emitted = new Transpiler(new GLSLDecoder(), new TSLEncoder()).parse(glsl);
  const importLine = emitted.match(/^import \{([^}]*)\} from 'three\/tsl';$/m);
  const imports = new Set((importLine?.[1] ?? '').split(',').map((name) => name.trim()).filter(Boolean));
  const outParameters = new Set([...glsl.matchAll(/\b(?:out|inout)\s+\w+\s+(\w+)\s*[,)]/g)].map((match) => match[1]));
  const samplers = new Set([...glsl.matchAll(/\bsampler2D\s+(\w+)\s*[,)]/g)].map((match) => match[1]));
  let body = emitted.replace(/^\/\/ Three\.js Transpiler.*$/m, '').replace(/^import .*$/gm, '').trim();
  body = body.replace(/- (\d+(?:\.\d*)?(?:e-?\d+)?)\.(\w+)\(/g, (whole, literal, method) => {
    if (method !== 'mul' && method !== 'div') throw new Error(`glsl-to-tsl: cannot repair '${whole}' (a negated literal, then ${method})`);
    imports.add('float');
    return `float( - ${literal} ).${method}(`;
  });
  body = body.replace(/\n\}, \{ [^\n]*'sampler2D'[^\n]* \} \);/g, '\n} );');
  // each Fn body, with or without a layout
  body = body.replace(/Fn\( \( \[([^\]]*)\] \) => \{([\s\S]*?)\n\}(, \{| \);)/g, (whole, parameters, inner, after) => {
    let params = parameters;
    let code = inner;
    for (const name of outParameters) {
      if (!params.includes(`${name}_immutable`)) continue;
      params = params.replace(`${name}_immutable`, name);
      code = code.replace(new RegExp(`^\\t+const ${name} = ${name}_immutable\\.toVar\\(\\);\\n`, 'm'), '');
    }
    if (after === ' );') {
      const names = params.split(',').map((name) => name.trim()).filter((name) => name && !outParameters.has(name) && !samplers.has(name));
      for (const name of names) params = params.replace(new RegExp(`\\b${name}\\b`), `${name}_given`);
      code = `\n${names.map((name) => `\tconst ${name} = nodeObject( ${name}_given );`).join('\n')}${code}`;
      imports.add('nodeObject');
    }
    // its const locals that are assigned later become variables
    const assigned = new Set();
    for (const match of code.matchAll(new RegExp(`\\b(\\w+)(?:\\.\\w+)?\\.(?:${ASSIGNING.join('|')})\\(`, 'g'))) assigned.add(match[1]);
    code = code.replace(/^(\t+)const (\w+) = (.*);$/gm, (line, indent, name, expression) => (assigned.has(name) && !expression.endsWith('.toVar()') ? `${indent}const ${name} = ${expression}.toVar();` : line));
    return `Fn( ( [${params}] ) => {${code}\n}${after}`;
  });
  return { imports: [...imports].sort(), body };
}
