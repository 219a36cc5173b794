// The packages as a user installs them: every public package packed, the tarballs installed into
// a fresh Vite + TypeScript app outside the monorepo with the lowest and with the latest three the
// peer range allows (and the matching @types/three), type-checked strictly, built with Vite and
// rendered in Chromium. The app's source is the README's three.js snippet, unchanged: the water
// must show (the frame differs from the same app with the water left out of the scene), with no
// console or page errors.
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import type { Browser } from 'playwright-core';
import { compareImages, readPNG, type RGBA8Image } from '@shoal/testkit';
import { launchChromium, serveFolder } from '../helpers/browser';

const PUBLIC = ['reference', 'shaders', 'testkit', 'three'];
const work = mkdtempSync(join(tmpdir(), 'shoal-fresh-app-'));
const manifest = (path: string) => JSON.parse(readFileSync(path, 'utf8'));
const range = manifest('packages/three/package.json').peerDependencies.three as string;
const versions = { lowest: manifest('node_modules/three-lowest/package.json').version as string, latest: manifest('node_modules/three/package.json').version as string };
const tooling = manifest('package.json').devDependencies as Record<string, string>;

/** The README's first ```ts block after the three.js heading: the app's main.ts. */
function readmeSnippet(): string {
  const readme = readFileSync('README.md', 'utf8');
  const section = readme.slice(readme.indexOf('### three.js'));
  return /```ts\n([\s\S]*?)```/.exec(section)![1]!;
}

let tarballs: Record<string, string>;
let browser: Browser;
beforeAll(async () => {
  const packs = join(work, 'packs');
  mkdirSync(packs);
  // --ignore-scripts: `npm test` built dist/ already (prepack would build it again)
  const printed = execFileSync('npm', ['pack', '--json', '--ignore-scripts', '--pack-destination', packs, ...PUBLIC.flatMap((name) => ['-w', `packages/${name}`])], { encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
  const packed = JSON.parse(printed.slice(printed.indexOf('['))) as Array<{ name: string; filename: string }>;
  tarballs = Object.fromEntries(packed.map((p) => [p.name, join(packs, p.filename.replace(/^@/, '').replace(/\//, '-'))]));
  browser = await launchChromium();
}, 120_000);

afterAll(async () => {
  await browser?.close();
  rmSync(work, { recursive: true, force: true });
});

/** A fresh app: the README snippet (or a variant of it) against three `version`, installed from the tarballs. */
function makeApp(name: string, version: string, main: string): string {
  const dir = join(work, name);
  mkdirSync(join(dir, 'src'), { recursive: true });
  writeFileSync(join(dir, 'package.json'), JSON.stringify({
    name: `shoal-fresh-${name}`,
    private: true,
    type: 'module',
    dependencies: { ...Object.fromEntries(Object.entries(tarballs).map(([pkg, file]) => [pkg, `file:${file}`])), three: version, '@types/three': version },
    devDependencies: { typescript: tooling.typescript, vite: tooling.vite, '@types/node': tooling['@types/node'] },
  }, null, 2));
  // node's types for the kit (its Buffer, playwright's): a user of @shoal/testkit has them
  writeFileSync(join(dir, 'tsconfig.json'), JSON.stringify({ compilerOptions: { target: 'ES2022', module: 'ESNext', moduleResolution: 'Bundler', strict: true, noEmit: true, skipLibCheck: false, lib: ['ES2022', 'DOM'], types: ['node'] }, include: ['src'] }, null, 2));
  // every public package's types, checked with the app's (the build bundles main.ts only)
  // (and @shoal/three/webgpu's, which needs three r187 or later: its three/webgpu and three/tsl)
  const entries = [...PUBLIC.map((p) => [p, `@shoal/${p}`]), ...(Number(version.split('.')[1]) >= 187 ? [['threeWebgpu', '@shoal/three/webgpu']] : [])];
  writeFileSync(join(dir, 'src', 'packages.ts'), `${entries.map(([alias, entry]) => `import type * as ${alias} from '${entry}';`).join('\n')}\nexport type Everything = [${entries.map(([alias]) => `typeof ${alias}`).join(', ')}];\n`);
  writeFileSync(join(dir, 'index.html'), '<!doctype html><html><head><meta charset="utf-8"><link rel="icon" href="data:,"><style>body{margin:0}</style></head><body><script type="module" src="./src/main.ts"></script></body></html>\n');
  writeFileSync(join(dir, 'src', 'main.ts'), main);
  return dir;
}

function run(dir: string, command: string, args: string[]): string {
  const result = spawnSync(command, args, { cwd: dir, encoding: 'utf8', env: { ...process.env, npm_config_audit: 'false', npm_config_fund: 'false' } });
  if (result.status !== 0) throw new Error(`${command} ${args.join(' ')} failed in ${dir}:\n${result.stdout}\n${result.stderr}`);
  return result.stdout + result.stderr;
}

/** Installs, type-checks and builds an app; opens it in Chromium and returns the frame and every error. */
async function buildAndOpen(dir: string): Promise<{ image: RGBA8Image; errors: string[]; typeCheck: string }> {
  run(dir, 'npm', ['install', '--prefer-offline', '--no-audit', '--no-fund', '--loglevel', 'error']);
  const typeCheck = run(dir, process.execPath, ['node_modules/typescript/bin/tsc', '-p', 'tsconfig.json']);
  run(dir, process.execPath, ['node_modules/vite/bin/vite.js', 'build', '--logLevel', 'warn']);
  const server = await serveFolder(join(dir, 'dist'));
  const page = await browser.newPage({ viewport: { width: 320, height: 200 } });
  const errors: string[] = [];
  page.on('console', (message) => {
    if (message.type() === 'error' || message.type() === 'warning') errors.push(`${message.type()}: ${message.text()}`);
  });
  page.on('pageerror', (error) => errors.push(`pageerror: ${error.message}`));
  try {
    await page.goto(server.url);
    await page.waitForFunction(() => document.querySelector('canvas') !== null, undefined, { timeout: 60_000 });
    await page.waitForTimeout(1500); // a few frames of the animation loop
    return { image: readPNG(await page.locator('canvas').screenshot()), errors, typeCheck };
  } finally {
    await page.close();
    await server.close();
  }
}

describe.each(Object.entries(versions))('a fresh app with the %s three in the range (%s)', (which, version) => {
  it(`installs the tarballs, type-checks strictly, builds with Vite and draws the water (three ${range})`, async () => {
    const snippet = readmeSnippet();
    const app = await buildAndOpen(makeApp(`${which}-water`, version, snippet));
    expect(app.typeCheck.trim()).toBe('');
    expect(app.errors).toEqual([]);
    // the same app with the water left out of the scene: the water must change the frame
    const dry = snippet.replace(/, water\);/, ');');
    expect(dry).not.toBe(snippet);
    const without = await buildAndOpen(makeApp(`${which}-dry`, version, dry));
    expect(without.errors).toEqual([]);
    const comparison = compareImages(app.image, without.image, { threshold: 0.1 });
    expect(comparison.ratio).toBeGreaterThan(0.1);
    // and it is the version asked for that was installed
    expect(manifest(join(work, `${which}-water`, 'node_modules/three/package.json')).version).toBe(version);
  }, 600_000);
});

/** Minified + gzip bytes of the JavaScript a Vite library build of `entry` (with `external` left out) emits. */
function bundledSize(dir: string, name: string, entry: string, external: string[]): { bytes: number; code: string } {
  writeFileSync(join(dir, 'src', `${name}.ts`), entry);
  writeFileSync(join(dir, `${name}.config.js`), `export default { logLevel: 'warn', build: { outDir: 'size-${name}', emptyOutDir: true, minify: true, lib: { entry: 'src/${name}.ts', formats: ['es'], fileName: '${name}' }, rollupOptions: { external: ${JSON.stringify(external)} } } };\n`);
  run(dir, process.execPath, ['node_modules/vite/bin/vite.js', 'build', '--config', `${name}.config.js`]);
  const out = join(dir, `size-${name}`);
  const code = readdirSync(out).filter((file) => file.endsWith('.js')).map((file) => readFileSync(join(out, file), 'utf8')).join('\n');
  return { bytes: gzipSync(code, { level: 9 }).length, code };
}

describe('the size budget (docs/bundle-size.md)', () => {
  const budget = JSON.parse(/```json\n([\s\S]*?)```/.exec(readFileSync('docs/bundle-size.md', 'utf8'))![1]!) as Record<string, number>;

  it('@shoal/three (three left out) and one chunk from @shoal/shaders stay within their budgets; a chunk imports no three', () => {
    const dir = join(work, 'latest-water'); // installed by the latest app's test above
    const three = bundledSize(dir, 'shoal-three', "import * as shoal from '@shoal/three';\nconsole.log(shoal);\n", ['three']);
    // three left out of this build too: any import of it stays an import in the output, which is looked for below
    const chunk = bundledSize(dir, 'one-chunk', "import { resolveChunks } from '@shoal/shaders';\nconsole.log(resolveChunks(['noise/simplex3d.glsl']));\n", ['three']);
    // recorded for docs/bundle-size.md
    process.stdout.write(`bundle sizes (min + gzip): @shoal/three ${three.bytes} B, one chunk of @shoal/shaders ${chunk.bytes} B\n`);
    expect(three.bytes).toBeLessThanOrEqual(budget['@shoal/three']!);
    expect(chunk.bytes).toBeLessThanOrEqual(budget['@shoal/shaders, one chunk']!);
    // the chunk's bundle is there and imports nothing from three; @shoal/three's does (the check can fail)
    expect(chunk.code).toMatch(/shoal_snoiseGrad/);
    const importsThree = /(?:from|import)\s*["']three["']/;
    expect(chunk.code).not.toMatch(importsThree);
    expect(three.code).toMatch(importsThree);
  }, 300_000);
});
