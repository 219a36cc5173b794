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

describe('what a user installs: complete and honest packages', () => {
  const list = (name: string): string[] => {
    const printed = execFileSync('npm', ['pack', '--dry-run', '--json', '--ignore-scripts', '-w', `packages/${name}`], { encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
    return JSON.parse(printed.slice(printed.indexOf('[')))[0].files.map((file: { path: string }) => file.path);
  };
  const license = readFileSync('LICENSE', 'utf8');

  it.each(PUBLIC)('@shoal/%s ships the MIT LICENSE its manifest names (the root one, unchanged)', (name) => {
    expect(manifest(name).license).toBe('MIT');
    expect(license).toMatch(/^MIT License/);
    expect(list(name)).toContain('LICENSE');
    expect(readFileSync(join('packages', name, 'LICENSE'), 'utf8')).toBe(license);
  });

  it('CHANGELOG.md states the version policy and lists the version every public package is at', () => {
    const changelog = readFileSync('CHANGELOG.md', 'utf8');
    expect(changelog).toMatch(/## Version policy/);
    const versions = new Set(PUBLIC.map((name) => manifest(name).version as string));
    expect(versions.size).toBe(1); // one version for all
    expect(changelog).toMatch(new RegExp(`^## ${[...versions][0]!.replace(/\./g, '\\.')}$`, 'm'));
  });

  it('the Godot pack carries the same LICENSE into res://addons/shoal', () => {
    expect(readFileSync('shaders/godot/addons/shoal/LICENSE', 'utf8')).toBe(license);
  });

  it.each(ALL)('packages/%s names its @shoal dependencies by caret ranges of their versions', (name) => {
    const pkg = manifest(name);
    for (const field of ['dependencies', 'devDependencies', 'peerDependencies'] as const) {
      for (const [dependency, range] of Object.entries((pkg[field] ?? {}) as Record<string, string>)) {
        if (!dependency.startsWith('@shoal/')) continue;
        expect({ dependency, range }).toEqual({ dependency, range: `^${manifest(dependency.slice('@shoal/'.length)).version}` });
      }
    }
  });

  it.each(['three', 'testkit'])('@shoal/%s asks for @types/three as an optional peer over the range it tests three on', (name) => {
    const pkg = manifest(name);
    expect(pkg.peerDependencies['@types/three']).toBe(pkg.peerDependencies.three);
    expect(pkg.peerDependenciesMeta['@types/three']).toEqual({ optional: true });
  });

  it.each(PUBLIC)('@shoal/%s ships source maps that carry their sources, and no declaration maps into unshipped code', (name) => {
    const files = list(name);
    const maps = files.filter((file) => file.endsWith('.js.map'));
    expect(maps.length).toBeGreaterThan(0);
    expect(files.filter((file) => file.endsWith('.d.ts.map'))).toEqual([]);
    for (const file of maps) {
      const map = JSON.parse(readFileSync(join('packages', name, file), 'utf8'));
      expect(map.sourcesContent?.length).toBe(map.sources.length);
      for (const content of map.sourcesContent) expect(content.length).toBeGreaterThan(0);
    }
  });

  it.each(PUBLIC)('@shoal/%s states its Node floor (require() of an ES module: Node 20.19), and require() loads it there', (name) => {
    expect(manifest(name).engines).toEqual({ node: '>=20.19' });
    const [major, minor] = process.versions.node.split('.').map(Number);
    expect(major! > 20 || (major === 20 && minor! >= 19)).toBe(true);
    if (name === 'testkit') return; // needs a display and the browser: loaded by the suites that use it
    const loaded = execFileSync(process.execPath, ['-e', `const m = require('@shoal/${name}'); console.log(Object.keys(m).length)`], { encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
    expect(Number(loaded.trim())).toBeGreaterThan(0);
  });
});
