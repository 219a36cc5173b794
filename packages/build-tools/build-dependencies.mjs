#!/usr/bin/env node
// shoal-build-dependencies: builds the @shoal/* packages that the package in the working directory
// depends on and that are not built yet (their main file is missing), dependencies first. A
// package's build then works from a clean checkout on its own (`npm run build -w packages/three`,
// `npm pack`), without the whole workspace having been built before it.
import { execFileSync } from 'node:child_process';
import { existsSync, readFileSync, realpathSync } from 'node:fs';
import { dirname, join } from 'node:path';

const readManifest = (dir) => JSON.parse(readFileSync(join(dir, 'package.json'), 'utf8'));

/** Where `name` is installed as seen from `dir`: Node's lookup, up the node_modules folders. */
function installedDir(name, dir) {
  for (let at = dir; ; at = dirname(at)) {
    const candidate = join(at, 'node_modules', name);
    if (existsSync(join(candidate, 'package.json'))) return realpathSync(candidate);
    if (dirname(at) === at) return null;
  }
}

function runBuild(dir) {
  // under npm, the npm that runs us; otherwise the one on PATH
  const [command, args] = process.env.npm_execpath ? [process.execPath, [process.env.npm_execpath, 'run', 'build']] : ['npm', ['run', 'build']];
  execFileSync(command, args, { cwd: dir, stdio: 'inherit' });
}

function buildDependencies(dir, seen) {
  const manifest = readManifest(dir);
  const names = Object.keys({ ...manifest.dependencies, ...manifest.devDependencies }).filter((name) => name.startsWith('@shoal/'));
  for (const name of names) {
    const depDir = installedDir(name, dir);
    if (depDir === null || seen.has(depDir)) continue;
    seen.add(depDir);
    buildDependencies(depDir, seen);
    const dep = readManifest(depDir);
    if (dep.scripts?.build && dep.main && !existsSync(join(depDir, dep.main))) {
      console.log(`shoal-build-dependencies: building ${name} first`);
      runBuild(depDir);
    }
  }
}

buildDependencies(process.cwd(), new Set());
