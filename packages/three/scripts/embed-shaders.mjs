// Step 1 of @shoal/three's build: src/glsl/*.glsl embedded as strings (src/glsl.generated.ts),
// so the shader sources stay in their own files and still reach the browser through any bundler.
import { readdirSync, readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { embedGlsl } from '@shoal/build-tools/embed-glsl';

const packageDir = join(dirname(fileURLToPath(import.meta.url)), '..');
const glslDir = join(packageDir, 'src', 'glsl');
const sources = {};
for (const name of readdirSync(glslDir).filter((file) => file.endsWith('.glsl')).sort()) sources[name] = readFileSync(join(glslDir, name), 'utf8');
embedGlsl(sources, join(packageDir, 'src', 'glsl.generated.ts'), 'glsl', 'packages/three/src/glsl');
console.log(`@shoal/three: ${Object.keys(sources).length} shaders embedded`);
