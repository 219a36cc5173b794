#!/usr/bin/env node
// Regenerates the golden images of the lake scene (tests/three/goldens/*.png) from cases.json.
// Run after an intended change of the look: npm run goldens — then look at them before committing.
import { readFileSync } from 'node:fs';
import { createHeadlessRenderer, savePNG } from '@shoal/testkit';
import { createLakeScene } from '@shoal/three';

const dir = new URL('../tests/three/goldens/', import.meta.url);
const { width, height, cases } = JSON.parse(readFileSync(new URL('cases.json', dir), 'utf8'));
const kit = createHeadlessRenderer({ width, height });
for (const [name, options] of Object.entries(cases)) {
  const lake = createLakeScene({ aspect: width / height, ...options });
  kit.renderer.render(lake.scene, lake.camera);
  console.log(`wrote ${savePNG(new URL(`${name}.png`, dir).pathname, kit.readPixels())}`);
  lake.dispose();
}
kit.dispose();
