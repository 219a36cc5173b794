import { execFileSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readdirSync, readFileSync, rmSync, symlinkSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { builtinModules } from 'node:module';
import { join, resolve } from 'node:path';

// Each package builds with its own scripts and dependencies, and `npm pack` ships a complete
// package: prepack builds dist/ (gitignored), and every entry point it declares is in the tarball.
const PUBLIC = ['reference', 'shaders', 'testkit', 'three'];
const ALL = readdirSync('packages');
const manifest = (name: string) => JSON.parse(readFileSync(join('packages', name, 'package.json'), 'utf8'));

describe.each(ALL)('packages/%s', (name) => {
  const pkg = manifest(name);
  const declared = new Set([...Object.keys(pkg.dependencies ?? {}), ...Object.keys(pkg.devDependencies ?? {}), ...Object.keys(pkg.peerDependencies ?? {})]);

  it('builds with its own scripts and declared dependencies (nothing from the top-level scripts/ or a hard-coded node_modules path)', () => {
    const scriptsDir = join('packages', name, 'scripts');
    const files = readdirSync(join('packages', name)).includes('scripts') ? readdirSync(scriptsDir).map((file) => join(scriptsDir, file)) : [];
    const texts = [JSON.stringify(pkg.scripts ?? {}), ...files.map((file) => readFileSync(file, 'utf8'))];
    for (const text of texts) {
      expect(text).not.toMatch(/\.\.\/\.\.\/\.\.\/scripts|node_modules\//);
      for (const [, specifier] of text.matchAll(/from '([^'.][^']*)'/g)) {
        const bare = specifier!.startsWith('@') ? specifier!.split('/').slice(0, 2).join('/') : specifier!.split('/')[0]!;
        if (bare.startsWith('node:') || builtinModules.includes(bare)) continue;
        expect(declared).toContain(bare);
      }
    }
    if (pkg.scripts?.build?.includes('tsc')) expect(declared).toContain('typescript');
  });
});

describe.each(PUBLIC)('npm pack of @shoal/%s', (name) => {
  const pkg = manifest(name);

  it('builds before packing (prepack) and ships every entry point it declares', () => {
    expect(pkg.scripts.prepack).toBe('npm run build');
    // --ignore-scripts: list what `npm test`'s build made, without rebuilding under other test files' feet
    const printed = execFileSync('npm', ['pack', '--dry-run', '--json', '--ignore-scripts', '-w', `packages/${name}`], { encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
    const files = new Set<string>(JSON.parse(printed.slice(printed.indexOf('[')))[0].files.map((file: { path: string }) => file.path));
    const entries = [pkg.main, pkg.types, ...Object.values(pkg.exports as Record<string, unknown>).flatMap((target) => (typeof target === 'string' ? [target] : Object.values(target as Record<string, string>)))];
    for (const entry of entries) {
      const path = String(entry).replace(/^\.\//, '');
      if (path.endsWith('/*')) expect([...files].some((file) => file.startsWith(path.slice(0, -1)))).toBe(true);
      else expect(files).toContain(path);
    }
    expect(files).toContain('README.md');
  });
});

it('the shaders tarball holds the composite and the bundle, the three tarball its passes', () => {
  const list = (name: string): string[] => {
    const printed = execFileSync('npm', ['pack', '--dry-run', '--json', '--ignore-scripts', '-w', `packages/${name}`], { encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
    return JSON.parse(printed.slice(printed.indexOf('[')))[0].files.map((file: { path: string }) => file.path);
  };
  expect(list('shaders')).toEqual(expect.arrayContaining(['water/shade.glsl', 'water/ripple-normal.glsl', 'dist/shoal.glsl', 'dist/index.js']));
  expect(list('three')).toEqual(expect.arrayContaining(['dist/passes/ReflectionPass.js', 'dist/passes/RefractionPass.js', 'dist/passes/OpaqueCopy.js', 'dist/WaterSystem.d.ts']));
  expect(list('testkit')).toContain('dist/godot/harness.html');
});

describe('from a clean checkout (no dist anywhere)', () => {
  let clone: string;
  beforeAll(() => {
    // a clone of the committed tree, its dependencies linked from this checkout's node_modules and
    // its own packages as the @shoal/* ones: nothing of it is built
    clone = join(mkdtempSync(join(tmpdir(), 'shoal-clean-')), 'repo');
    execFileSync('git', ['clone', '-q', '--no-hardlinks', resolve('.'), clone]);
    const modules = join(clone, 'node_modules');
    mkdirSync(join(modules, '@shoal'), { recursive: true });
    for (const entry of readdirSync('node_modules')) if (entry !== '@shoal') symlinkSync(resolve('node_modules', entry), join(modules, entry));
    for (const dir of ALL) symlinkSync(join(clone, 'packages', dir), join(modules, '@shoal', manifest(dir).name.slice('@shoal/'.length)));
  }, 60_000);
  afterAll(() => rmSync(join(clone, '..'), { recursive: true, force: true }));

  it('npm pack of @shoal/three builds what it needs (@shoal/shaders first) and ships a complete package', () => {
    const printed = execFileSync('npm', ['pack', '--dry-run', '--json', '-w', 'packages/three'], { cwd: clone, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
    expect(printed).toContain('shoal-build-dependencies: building @shoal/shaders first');
    const files: string[] = JSON.parse(printed.slice(printed.indexOf('\n[') + 1))[0].files.map((file: { path: string }) => file.path);
    expect(files).toEqual(expect.arrayContaining(['dist/index.js', 'dist/index.d.ts', 'dist/WaterSystem.js', 'dist/passes/ReflectionPass.js', 'README.md']));
  }, 180_000);
});
