// Builds @shoal/three: embeds src/glsl/*.glsl as strings (src/glsl.generated.ts), then compiles.
import { execFileSync } from 'node:child_process';
import { readdirSync, readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { embedGlsl } from '../../../scripts/embed-glsl.mjs';

const packageDir = join(dirname(fileURLToPath(import.meta.url)), '..');
const glslDir = join(packageDir, 'src', 'glsl');
const sources = {};
for (const name of readdirSync(glslDir).filter((file) => file.endsWith('.glsl')).sort()) {
  sources[name] = readFileSync(join(glslDir, name), 'utf8');
}
embedGlsl(sources, join(packageDir, 'src', 'glsl.generated.ts'), 'glsl', 'packages/three/src/glsl');
execFileSync(process.execPath, [join(packageDir, '..', '..', 'node_modules', 'typescript', 'bin', 'tsc'), '-p', packageDir], { stdio: 'inherit' });
console.log(`@shoal/three: ${Object.keys(sources).length} shaders embedded, compiled`);
