/**
 * The code a GLSL compiler sees after its preprocessor: conditional blocks (#if, #ifdef, #ifndef,
 * #elif, #else, #endif) resolved with the #defines met on the way, for tests that ask what a
 * compiled program contains (a discard, a depth write) rather than what its source mentions.
 * Object-like macros only; an #if expression may use integers, defined(NAME), macros that expand
 * to integers, and C's arithmetic, comparison and logical operators; GL_ES and __VERSION__ are
 * predefined, as the compiler does. Directive lines and skipped
 * blocks are dropped; macros are not expanded in the code kept.
 */
export function preprocessGLSL(source: string, defines: Record<string, string> = {}): string {
  // what every GLSL ES compiler predefines (__VERSION__ from the #version line, or 100)
  const version = /^\s*#\s*version\s+(\d+)/m.exec(source)?.[1] ?? '100';
  const macros = new Map([['GL_ES', '1'], ['__VERSION__', version], ...Object.entries(defines)]);
  // one frame per open conditional: whether its enclosing block is live, whether a branch was taken, whether this branch is live
  const stack: Array<{ outer: boolean; taken: boolean; live: boolean }> = [];
  const live = (): boolean => stack.length === 0 || stack[stack.length - 1]!.live;
  const out: string[] = [];
  for (const line of source.split('\n')) {
    const directive = /^\s*#\s*(\w+)\s*(.*)$/.exec(line);
    if (!directive) {
      if (live()) out.push(line);
      continue;
    }
    const [, name, rest] = directive as unknown as [string, string, string];
    const argument = rest.replace(/\/\/.*$/, '').trim();
    switch (name) {
      case 'if':
      case 'ifdef':
      case 'ifndef': {
        const outer = live();
        const holds = outer && (name === 'if' ? evaluate(argument, macros) : (name === 'ifdef') === macros.has(argument.split(/\s/)[0]!));
        stack.push({ outer, taken: holds, live: holds });
        break;
      }
      case 'elif': {
        const frame = top(stack, line);
        frame.live = frame.outer && !frame.taken && evaluate(argument, macros);
        frame.taken ||= frame.live;
        break;
      }
      case 'else': {
        const frame = top(stack, line);
        frame.live = frame.outer && !frame.taken;
        frame.taken = true;
        break;
      }
      case 'endif':
        top(stack, line);
        stack.pop();
        break;
      case 'define':
        if (live()) {
          const [, macro, value] = /^(\w+)(?:\s+(.*))?$/.exec(argument) ?? [];
          if (macro) macros.set(macro, (value ?? '').trim());
        }
        break;
      case 'undef':
        if (live()) macros.delete(argument);
        break;
      default:
        // #version, #extension, #pragma, #line, #error: kept where live, as the compiler sees them
        if (live()) out.push(line);
    }
  }
  if (stack.length > 0) throw new SyntaxError(`preprocessGLSL: ${stack.length} conditional block(s) not closed by #endif`);
  return out.join('\n');
}

function top<T>(stack: T[], line: string): T {
  const frame = stack[stack.length - 1];
  if (!frame) throw new SyntaxError(`preprocessGLSL: "${line.trim()}" without an open #if`);
  return frame;
}

/** An #if expression's truth: defined() and macros replaced, then C's integer operators. */
function evaluate(expression: string, macros: Map<string, string>): boolean {
  let text = expression.replace(/defined\s*\(\s*(\w+)\s*\)|defined\s+(\w+)/g, (_, a?: string, b?: string) => (macros.has((a ?? b)!) ? '1' : '0'));
  // macros may expand to other macros: a few rounds; a name left undefined is 0, as in C
  for (let round = 0; round < 8 && /[A-Za-z_]/.test(text); round++) {
    text = text.replace(/\b[A-Za-z_]\w*\b/g, (word) => (macros.has(word) ? `(${macros.get(word) || '0'})` : '0'));
  }
  if (!/^[\d\s()<>=!&|+\-*/%~^?:]*$/.test(text)) throw new SyntaxError(`preprocessGLSL: cannot evaluate #if ${expression}`);
  // only digits, brackets and operators remain: C's and JavaScript's agree on them here (an
  // integer division would not, and #if expressions in shaders do not divide)
  return Boolean(Function(`"use strict"; return (${text.replace(/(\d+)[uU]?/g, '$1') || '0'});`)());
}
