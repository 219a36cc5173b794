/** Plain GLSL's functions as TSL source (three's transpiler, repaired), with the 'three/tsl' names they use. */
export function glslToTsl(glsl: string): { imports: string[]; body: string };
