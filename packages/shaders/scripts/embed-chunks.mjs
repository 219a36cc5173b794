// Step 1 of @shoal/shaders' build, from the one source of every shader (the repository's shaders/):
//  - copies each chunk into the package at the same relative path, so glslify and bundlers can
//    require '@shoal/shaders/noise/simplex3d.glsl';
//  - writes src/chunks.generated.ts, every chunk as a string keyed by that path (tsc compiles it next).
import { appendFileSync, cpSync, readdirSync, readFileSync, rmSync } from 'node:fs';
import { dirname, join, relative, sep } from 'node:path';
import { fileURLToPath } from 'node:url';
import { embedGlsl } from '@shoal/build-tools/embed-glsl';

const packageDir = join(dirname(fileURLToPath(import.meta.url)), '..');
const sourceDir = join(packageDir, '..', '..', 'shaders');
// Engine packs (shaders/godot) are derived from these by write-engine-files.mjs; only the GLSL families belong here.
const families = ['noise', 'optics', 'lighting', 'surface', 'terrain', 'water', 'caustics'];

function listGlsl(dir) {
  return readdirSync(dir, { withFileTypes: true }).flatMap((entry) => {
    const path = join(dir, entry.name);
    if (entry.isDirectory()) return listGlsl(path);
    return entry.name.endsWith('.glsl') ? [path] : [];
  });
}

const chunkPaths = families.flatMap((family) => listGlsl(join(sourceDir, family))).sort();
const chunks = {};
for (const file of chunkPaths) chunks[relative(sourceDir, file).split(sep).join('/')] = readFileSync(file, 'utf8');

for (const family of families) {
  rmSync(join(packageDir, family), { recursive: true, force: true });
  cpSync(join(sourceDir, family), join(packageDir, family), { recursive: true });
}

const generated = join(packageDir, 'src', 'chunks.generated.ts');
embedGlsl(chunks, generated, 'chunkSources', "the repository's shaders/ folder");
appendFileSync(generated, '\nexport type ChunkPath = keyof typeof chunkSources;\n');
// The Godot pack's shader templates, filled in by the compiled API (godotWater.ts).
const templateDir = join(sourceDir, 'godot', 'templates');
const templates = {};
for (const name of readdirSync(templateDir).filter((file) => file.endsWith('.gdshader') || file.endsWith('.gd')).sort()) templates[name] = readFileSync(join(templateDir, name), 'utf8');
embedGlsl(templates, join(packageDir, 'src', 'godotTemplates.generated.ts'), 'godotTemplates', 'shaders/godot/templates');

console.log(`@shoal/shaders: ${chunkPaths.length} chunks embedded`);
