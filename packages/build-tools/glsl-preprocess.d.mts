/** Plain GLSL: #if / #ifdef / #ifndef / #elif / #else / #endif resolved against `defines`, macros substituted, other directives and comments dropped. */
export function preprocessGlsl(source: string, defines?: Record<string, string | number>, version?: number): string;
