import { execFileSync, spawnSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, relative } from 'node:path';
import glslify from 'glslify';
import { bundleChunks } from '@shoal/shaders';
import { GodotHarness } from '@shoal/testkit';
import { useEvaluator } from '../helpers/gpu';

// The README's code must not rot: every ```ts block is type-checked against the packages, every
// ```glsl block compiled on the GPU (glslify blocks through glslify, the bundle block after the bundle).
const readme = readFileSync('README.md', 'utf8');
const blocks = (language: string): string[] => [...readme.matchAll(new RegExp('```' + language + '\\n([\\s\\S]*?)```', 'g'))].map((m) => m[1]!);
const gpu = useEvaluator();

it('has TypeScript and GLSL examples for each way in', () => {
  expect(blocks('ts').length).toBeGreaterThanOrEqual(3);
  expect(blocks('glsl').length).toBeGreaterThanOrEqual(2);
});

it('every ts block type-checks against the packages', () => {
  const dir = join('test-output', 'readme-snippets');
  rmSync(dir, { recursive: true, force: true });
  mkdirSync(dir, { recursive: true });
  blocks('ts').forEach((code, i) => writeFileSync(join(dir, `snippet-${i}.ts`), `${code}\nexport {};\n`));
  writeFileSync(
    join(dir, 'tsconfig.json'),
    JSON.stringify({ extends: relative(dir, 'tests/tsconfig.json'), compilerOptions: { noUnusedLocals: false }, include: ['*.ts'] }),
  );
  const result = spawnSync(process.execPath, ['node_modules/typescript/bin/tsc', '--noEmit', '-p', join(dir, 'tsconfig.json')], { encoding: 'utf8' });
  expect(result.stdout + result.stderr).toBe('');
  expect(result.status).toBe(0);
});

it('the type check catches a broken snippet (so the check can fail)', () => {
  const local = join('test-output', 'readme-broken');
  rmSync(local, { recursive: true, force: true });
  mkdirSync(local, { recursive: true });
  writeFileSync(join(local, 'broken.ts'), "import { WaterSystem } from '@shoal/three';\nnew WaterSystem({ size: 'big' });\nexport {};\n");
  writeFileSync(join(local, 'tsconfig.json'), JSON.stringify({ extends: relative(local, 'tests/tsconfig.json'), include: ['*.ts'] }));
  const result = spawnSync(process.execPath, ['node_modules/typescript/bin/tsc', '--noEmit', '-p', join(local, 'tsconfig.json')], { encoding: 'utf8' });
  expect(result.status).not.toBe(0);
  expect(result.stdout).toMatch(/not assignable to type 'number'/);
});

it('every glsl block compiles (through glslify, or after the pasted bundle)', () => {
  const glsl = blocks('glsl');
  const viaGlslify = glsl.filter((code) => code.includes('#pragma glslify'));
  const pasted = glsl.filter((code) => code.includes('shoal.glsl pasted here'));
  expect(viaGlslify.length + pasted.length).toBe(glsl.length);
  for (const code of viaGlslify) {
    const source = glslify.compile(code, { basedir: process.cwd() });
    expect(() => gpu.get().compile(source, 'shimmer(x.xy, x.z)')).not.toThrow();
  }
  for (const code of pasted) {
    const source = code.replace(/^.*shoal\.glsl pasted here.*$/m, bundleChunks());
    expect(() => gpu.get().compile(source, 'waterNormal(x.xy, x.z)')).not.toThrow();
  }
});

it('the gdshader block compiles in Godot 4.6', async () => {
  const [code] = blocks('gdshader');
  expect(code).toBeDefined();
  const godot = await GodotHarness.start({ resRoot: 'shaders/godot' });
  try {
    const result = await godot.compile(code!);
    expect(result.errors).toEqual([]);
  } finally {
    await godot.close();
  }
}, 180_000);

it('the committed API reference (docs/api) is what typedoc generates now', () => {
  const out = mkdtempSync(join(tmpdir(), 'shoal-api-'));
  execFileSync(process.execPath, ['node_modules/typedoc/bin/typedoc', '--out', out], { encoding: 'utf8' });
  const list = (root: string): string[] =>
    readdirSync(root, { recursive: true, withFileTypes: true })
      .filter((entry) => entry.isFile())
      .map((entry) => relative(root, join(entry.parentPath, entry.name)))
      .sort();
  const fresh = list(out);
  expect(list('docs/api')).toEqual(fresh);
  const stale = fresh.filter((file) => readFileSync(join(out, file), 'utf8') !== readFileSync(join('docs/api', file), 'utf8'));
  // run `npm run docs` after changing a public API or its comments
  expect(stale).toEqual([]);
  rmSync(out, { recursive: true, force: true });
});

it('docs/stability.md has a row for every case the stability tests record, and no other', () => {
  const documented = [...readFileSync('docs/stability.md', 'utf8').matchAll(/^\| (\d+[a-z]?) \|/gm)].map((m) => m[1]!).sort();
  const sources = ['tests/stability', 'tests/demo'].flatMap((dir) => readdirSync(dir).filter((file) => file.endsWith('.ts')).map((file) => readFileSync(join(dir, file), 'utf8')));
  const recorded = sources.flatMap((text) => [...text.matchAll(/recordStability\(\{\s*id: '([^']+)'/g)].map((m) => m[1]!)).sort();
  expect(documented).toEqual(recorded);
  expect(documented.length).toBeGreaterThanOrEqual(13);
});
