// Step 1 of @shoal/three's build: src/glsl/*.glsl embedded as strings (src/glsl.generated.ts),
// and @shoal/shaders' chunk families they include (src/families.generated.ts), so the shader
// sources stay in their own files and still reach the browser through any bundler.
// Their comments stay in the files: what a user's bundle carries is the code (about 4.6 kB of
// the package's gzipped size was comments; docs/bundle-size.md).
import { readdirSync, readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { embedGlsl } from '@shoal/build-tools/embed-glsl';
import { chunkFamilies, familySource } from '@shoal/shaders';

const packageDir = join(dirname(fileURLToPath(import.meta.url)), '..');
const glslDir = join(packageDir, 'src', 'glsl');
const sources = {};
/** The GLSL without its // comments (the shaders have no block comments) and the blank lines they leave. */
const withoutComments = (text) => text.replace(/[ \t]*\/\/.*$/gm, '').replace(/\n{2,}/g, '\n').replace(/^\n/, '');
for (const name of readdirSync(glslDir).filter((file) => file.endsWith('.glsl')).sort()) {
  const text = readFileSync(join(glslDir, name), 'utf8');
  if (text.includes('/*')) throw new Error(`${name}: block comments are not stripped from the embedded shaders; use //`);
  sources[name] = withoutComments(text);
}
embedGlsl(sources, join(packageDir, 'src', 'glsl.generated.ts'), 'glsl', 'packages/three/src/glsl');
// The chunk families the shaders include (@shoal/shaders, resolved and guarded), without their
// comments too: the package then carries these instead of @shoal/shaders' commented sources.
const families = {};
for (const family of chunkFamilies) {
  const text = familySource(family);
  if (text.includes('/*')) throw new Error(`family ${family}: block comments are not stripped from the embedded chunks; use //`);
  families[family] = withoutComments(text);
}
embedGlsl(families, join(packageDir, 'src', 'families.generated.ts'), 'families', '@shoal/shaders (its chunk families)');
console.log(`@shoal/three: ${Object.keys(sources).length} shaders and ${chunkFamilies.length} chunk families embedded`);
