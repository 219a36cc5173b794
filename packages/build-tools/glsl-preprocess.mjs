// A small GLSL preprocessor for translating Shoal's chunks: resolves #if / #ifdef / #ifndef /
// #elif / #else / #endif against a set of defines, records #define, substitutes object-like
// macros, drops every other directive and the comments. Translators (three's GLSLDecoder) read
// plain GLSL only; the chunks' guards and options must be decided before they see it.

/**
 * @param {string} source                      GLSL with preprocessor directives
 * @param {Record<string, string | number>} defines  what is defined (value '' for a bare #define)
 * @param {number} version                      the value of __VERSION__ (300: GLSL ES 3.00)
 * @returns {string} plain GLSL
 */
export function preprocessGlsl(source, defines = {}, version = 300) {
  const defined = new Map(Object.entries(defines).map(([k, v]) => [k, String(v)]));
  /** @type {Array<{ on: boolean, taken: boolean }>} */
  const stack = [];
  const active = () => stack.every((frame) => frame.on);
  // a defined name's value, through macros that name others (#define A B); 0 if undefined
  const valueOf = (name, depth = 0) => {
    if (!defined.has(name)) return '0';
    const value = defined.get(name) || '1';
    return depth < 8 && /^[A-Za-z_]\w*$/.test(value) ? valueOf(value, depth + 1) : value;
  };
  const evaluate = (condition) => {
    const expression = condition
      .replace(/defined\s*\(\s*(\w+)\s*\)/g, (_, name) => (defined.has(name) ? '1' : '0'))
      .replace(/\bdefined\s+(\w+)/g, (_, name) => (defined.has(name) ? '1' : '0'))
      .replace(/\b__VERSION__\b/g, String(version))
      .replace(/\b[A-Za-z_]\w*\b/g, (name) => valueOf(name));
    const refuse = () => new Error(`glsl-preprocess: cannot evaluate #if ${condition}`);
    if (!/^[\d\s()!&|<>=+\-*/.]*$/.test(expression) || /\d\s*\(/.test(expression)) throw refuse();
    try {
      return Boolean(Function(`"use strict"; return (${expression});`)());
    } catch {
      throw refuse();
    }
  };
  const lines = [];
  const text = source.replace(/\/\*[\s\S]*?\*\//g, '').replace(/\\\r?\n/g, ' ');
  for (const line of text.split(/\r?\n/)) {
    const directive = line.trim().match(/^#\s*(\w+)\s*(.*)$/);
    if (!directive) {
      if (active()) lines.push(line.replace(/\/\/.*$/, '').trimEnd());
      continue;
    }
    const [, name, rest] = directive;
    const argument = rest.replace(/\/\/.*$/, '').trim();
    if (name === 'ifdef' || name === 'ifndef') {
      const on = defined.has(argument) === (name === 'ifdef');
      stack.push({ on, taken: on });
    } else if (name === 'if') {
      const on = active() && evaluate(argument);
      stack.push({ on, taken: on });
    } else if (name === 'elif') {
      const frame = stack.at(-1);
      if (!frame) throw new Error('glsl-preprocess: #elif without #if');
      frame.on = !frame.taken && evaluate(argument);
      frame.taken ||= frame.on;
    } else if (name === 'else') {
      const frame = stack.at(-1);
      if (!frame) throw new Error('glsl-preprocess: #else without #if');
      frame.on = !frame.taken;
      frame.taken = true;
    } else if (name === 'endif') {
      if (!stack.pop()) throw new Error('glsl-preprocess: #endif without #if');
    } else if (name === 'define' && active()) {
      const macro = argument.match(/^(\w+)(\(?)\s*(.*)$/);
      if (macro?.[2]) throw new Error(`glsl-preprocess: function-like macro ${macro[1]} is not supported`);
      if (macro) defined.set(macro[1], macro[3]);
    } else if (name === 'undef' && active()) {
      defined.delete(argument);
    }
    // #pragma, #extension, #version, #include: nothing for a translator
  }
  if (stack.length) throw new Error('glsl-preprocess: #if without #endif');
  let out = lines.filter((line, k, all) => line !== '' || (all[k - 1] ?? '') !== '').join('\n');
  // again until nothing changes: a macro's value may name another (#define A B), in any order
  for (let pass = 0; pass < 8; pass++) {
    const before = out;
    for (const [name, value] of defined) {
      if (value !== '') out = out.replace(new RegExp(`\\b${name}\\b`, 'g'), value);
    }
    if (out === before) break;
  }
  return out;
}
