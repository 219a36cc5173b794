// Step 3 of @shoal/shaders' build, after tsc, through the compiled API (one implementation of the
// chunk ordering and of the Godot translation, shared with the runtime):
//  - dist/shoal.glsl, every chunk in dependency order, for copy-paste into another engine;
//  - the Godot pack (shaders/godot/addons/shoal/): a .gdshaderinc per family, and water.gdshader
//    built around shoal_waterShade. Both are committed, so Godot users can copy the folder from
//    the repository; a test checks they match this output.
import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const packageDir = join(dirname(fileURLToPath(import.meta.url)), '..');
const { bundleChunks, chunkFamilies, godotPackFiles } = await import(pathToFileURL(join(packageDir, 'dist', 'index.js')).href);
writeFileSync(join(packageDir, 'dist', 'shoal.glsl'), bundleChunks());

const godotDir = join(packageDir, '..', '..', 'shaders', 'godot', 'addons', 'shoal');
mkdirSync(godotDir, { recursive: true });
const files = godotPackFiles();
for (const [name, text] of Object.entries(files)) writeFileSync(join(godotDir, name), text);
console.log(`@shoal/shaders: dist/shoal.glsl and ${Object.keys(files).length} Godot pack files written (${chunkFamilies.length} includes)`);
