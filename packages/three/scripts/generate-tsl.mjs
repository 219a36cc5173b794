// Step 2 of @shoal/three's build (after embed-shaders.mjs, before tsc): the shading chunks the WebGPU path calls, translated from
// @shoal/shaders' GLSL (the one source) to TSL functions in src/webgpu/nodes.generated.ts.
// The chunks are preprocessed first (their include guards and options decided: the defaults,
// GLSL ES 3.00), then handed to three's transpiler (@shoal/build-tools/glsl-to-tsl).
import { writeFileSync, mkdirSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { resolveChunks } from '@shoal/shaders';
import { preprocessGlsl } from '@shoal/build-tools/glsl-preprocess';
import { glslToTsl } from '@shoal/build-tools/glsl-to-tsl';

/** What the WebGPU water, terrain and sky call; their dependencies come with them. */
export const TSL_CHUNKS = [
  'water/ripple-clock.glsl',
  'water/ripple.glsl',
  'water/ripple-normal.glsl',
  'water/reflected-ray.glsl',
  'water/edge-safe.glsl',
  'water/shade.glsl',
  'surface/face-viewer.glsl',
  'lighting/sky.glsl',
  'lighting/phong.glsl',
  'optics/fresnel-exact.glsl',
  'optics/fresnel-schlick.glsl',
  'terrain/height.glsl',
  'terrain/color.glsl',
];

const packageDir = join(dirname(fileURLToPath(import.meta.url)), '..');
const glsl = preprocessGlsl(resolveChunks(TSL_CHUNKS));
const { imports, body } = glslToTsl(glsl);
const names = [...body.matchAll(/^export const (\w+) =/gm)].map((match) => match[1]);
const out = join(packageDir, 'src', 'webgpu', 'nodes.generated.ts');
mkdirSync(dirname(out), { recursive: true });
writeFileSync(out, [
  `// Generated from @shoal/shaders (${TSL_CHUNKS.join(', ')}) by packages/three/scripts/generate-tsl.mjs`,
  "// through three's GLSL → TSL transpiler. Do not edit: change the GLSL chunk and rebuild.",
  '// @ts-nocheck: the transpiler emits untyped TSL; each export is typed below as a node function.',
  `import { ${imports.join(', ')} } from 'three/tsl';`,
  '',
  '/** A TSL function: nodes (or numbers) in, a node out. */',
  'type ShoalNodeFunction = (...args: unknown[]) => any;',
  '',
  body.replace(/^export const (\w+) =/gm, 'export const $1: ShoalNodeFunction ='),
  '',
  '/** The chunks of @shoal/shaders these functions were translated from (with what they require). */',
  `export const SHOAL_TSL_CHUNKS = ${JSON.stringify(TSL_CHUNKS)} as const;`,
  '',
  `/** Every generated function, by its GLSL name. */`,
  `export const shoalNodes = { ${names.join(', ')} } as const;`,
  '',
].join('\n'));
console.log(`@shoal/three: ${names.length} TSL functions generated from ${TSL_CHUNKS.length} chunks`);
