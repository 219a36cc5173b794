// Builds @shoal/shaders from the one source of every shader, the repository's shaders/ folder:
//  1. copies each chunk to the package (same relative path), so glslify and bundlers can require
//     '@shoal/shaders/noise/simplex3d.glsl';
//  2. writes src/chunks.generated.ts, every chunk as a string keyed by that path;
//  3. compiles the TypeScript;
//  4. writes dist/shoal.glsl, every chunk in dependency order, through the compiled bundler (one
//     implementation of the ordering, shared with the runtime API);
//  5. writes the Godot pack's .gdshaderinc files (shaders/godot/addons/shoal/).
import { execFileSync } from 'node:child_process';
import { appendFileSync, cpSync, mkdirSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { dirname, join, relative, sep } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { embedGlsl } from '../../../scripts/embed-glsl.mjs';

const packageDir = join(dirname(fileURLToPath(import.meta.url)), '..');
const sourceDir = join(packageDir, '..', '..', 'shaders');
// Engine packs (shaders/godot) are derived elsewhere; only the GLSL families belong here.
const families = ['noise', 'optics', 'lighting', 'surface', 'terrain', 'water'];

function listGlsl(dir) {
  return readdirSync(dir, { withFileTypes: true }).flatMap((entry) => {
    const path = join(dir, entry.name);
    if (entry.isDirectory()) return listGlsl(path);
    return entry.name.endsWith('.glsl') ? [path] : [];
  });
}

const chunkPaths = families.flatMap((family) => listGlsl(join(sourceDir, family))).sort();
const chunks = {};
for (const file of chunkPaths) {
  chunks[relative(sourceDir, file).split(sep).join('/')] = readFileSync(file, 'utf8');
}

for (const family of families) {
  rmSync(join(packageDir, family), { recursive: true, force: true });
  cpSync(join(sourceDir, family), join(packageDir, family), { recursive: true });
}

embedGlsl(chunks, join(packageDir, 'src', 'chunks.generated.ts'), 'chunkSources', "the repository's shaders/ folder");
appendFileSync(join(packageDir, 'src', 'chunks.generated.ts'), '\nexport type ChunkPath = keyof typeof chunkSources;\n');

execFileSync(process.execPath, [join(packageDir, '..', '..', 'node_modules', 'typescript', 'bin', 'tsc'), '-p', packageDir], {
  stdio: 'inherit',
});

const { bundleChunks, chunkFamilies, toGodotInclude } = await import(pathToFileURL(join(packageDir, 'dist', 'index.js')).href);
mkdirSync(join(packageDir, 'dist'), { recursive: true });
writeFileSync(join(packageDir, 'dist', 'shoal.glsl'), bundleChunks());

// 5. The Godot pack's includes, committed so Godot users can copy the folder from the repository
//    (a test checks they match this output).
const godotDir = join(sourceDir, 'godot', 'addons', 'shoal');
mkdirSync(godotDir, { recursive: true });
for (const family of chunkFamilies) writeFileSync(join(godotDir, `${family}.gdshaderinc`), toGodotInclude(family));
console.log(`@shoal/shaders: ${chunkPaths.length} chunks, dist/shoal.glsl and ${chunkFamilies.length} Godot includes written`);
