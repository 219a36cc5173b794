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
  'water/direction-uv.glsl',
  'water/shade.glsl',
  'surface/face-viewer.glsl',
  'lighting/sky.glsl',
  'lighting/phong.glsl',
  'optics/fresnel-exact.glsl',
  'optics/fresnel-schlick.glsl',
  'terrain/height.glsl',
  'terrain/color.glsl',
  'noise/fbm.glsl',
  'water/screen-space-reflection.glsl',
  'water/absorption.glsl',
  'water/absorbed.glsl',
  'water/view-from-depth.glsl',
  'water/path-below.glsl',
  'water/shore-foam.glsl',
  'caustics/caustics.glsl',
];

const packageDir = join(dirname(fileURLToPath(import.meta.url)), '..');
/** The octave counts WaterMaterial's `octaves` option allows (SHOAL_FBM_OCTAVES, compile-time in GLSL). */
const OCTAVES = [1, 2, 3, 4, 5, 6];
const DEFAULT_OCTAVES = 3;
const source = resolveChunks(TSL_CHUNKS);
const translate = (octaves) => glslToTsl(preprocessGlsl(source, { SHOAL_FBM_OCTAVES: octaves }));
const functionsOf = (tsl) => new Map([...tsl.body.matchAll(/^export const (\w+) = [\s\S]*?\n\}(?:, \{[^\n]*\} \)| \));$/gm)].map((m) => [m[1], m[0]]));
const base = translate(DEFAULT_OCTAVES);
const baseFunctions = functionsOf(base);
// The functions the octave count changes, and every function that calls one: one copy of each
// per count, suffixed _octavesN (the GLSL compiles one per define; TSL needs them side by side).
const variants = new Map(OCTAVES.map((n) => [n, functionsOf(translate(n))]));
const varying = new Set([...baseFunctions.keys()].filter((name) => OCTAVES.some((n) => variants.get(n).get(name) !== baseFunctions.get(name))));
for (let grown = true; grown;) {
  grown = false;
  for (const [name, code] of baseFunctions) {
    if (varying.has(name)) continue;
    if ([...varying].some((v) => new RegExp(`\\b${v}\\(`).test(code.replace(/^export const \w+/, '')))) varying.add(name), (grown = true);
  }
}
const rename = (code, n) => [...varying].reduce((text, name) => text.replace(new RegExp(`\\b${name}\\b`, 'g'), `${name}_octaves${n}`), code);
const imports = new Set([...OCTAVES.flatMap((n) => translate(n).imports)]);
const body = [
  ...[...baseFunctions].filter(([name]) => !varying.has(name)).map(([, code]) => code),
  ...OCTAVES.flatMap((n) => [...variants.get(n)].filter(([name]) => varying.has(name)).map(([, code]) => rename(code, n))),
].join('\n\n');
const names = [...body.matchAll(/^export const (\w+) =/gm)].map((match) => match[1]);
const out = join(packageDir, 'src', 'webgpu', 'nodes.generated.ts');
mkdirSync(dirname(out), { recursive: true });
writeFileSync(out, [
  `// Generated from @shoal/shaders (${TSL_CHUNKS.join(', ')}) by packages/three/scripts/generate-tsl.mjs`,
  "// through three's GLSL → TSL transpiler. Do not edit: change the GLSL chunk and rebuild.",
  '// @ts-nocheck: the transpiler emits untyped TSL; each export is typed below as a node function.',
  `import { ${[...imports].sort().join(', ')} } from 'three/tsl';`,
  '',
  '/** A TSL function: nodes (or numbers) in, a node out. */',
  'type ShoalNodeFunction = (...args: unknown[]) => any;',
  '',
  body.replace(/^export const (\w+) =/gm, 'export const $1: ShoalNodeFunction ='),
  '',
  '/** The chunks of @shoal/shaders these functions were translated from (with what they require). */',
  `export const SHOAL_TSL_CHUNKS = ${JSON.stringify(TSL_CHUNKS)} as const;`,
  '',
  `/** The functions the octave count changes, by count: the GLSL name's copy with SHOAL_FBM_OCTAVES = N. */`,
  `export const shoalNodesByOctaves = { ${OCTAVES.map((n) => `${n}: { ${[...varying].map((v) => `${v}: ${v}_octaves${n}`).join(', ')} }`).join(', ')} } as const;`,
  '',
  `/** Every generated function, by its GLSL name (octave-dependent ones at the default count, ${DEFAULT_OCTAVES}). */`,
  `export const shoalNodes = { ${[...names.filter((n) => !/_octaves\d$/.test(n)), ...[...varying].map((v) => `${v}: ${v}_octaves${DEFAULT_OCTAVES}`)].join(', ')} } as const;`,
  '',
].join('\n'));
console.log(`@shoal/three: ${names.length} TSL functions generated from ${TSL_CHUNKS.length} chunks (${varying.size} of them once per octave count)`);
