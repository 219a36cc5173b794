#!/usr/bin/env node
// Renders Shoal's default test scene headlessly (headless-gl, WebGL2) to a PNG.
//   npm run render -- --out lake.png [--width 512 --height 512 --time 0 --seed 1]
import { parseArgs } from 'node:util';
import { resolve } from 'node:path';
import * as THREE from 'three';
import { createHeadlessRenderer, savePNG } from '@shoal/testkit';
import { createTestScene } from './test-scene/createTestScene.mjs';

function fail(message) {
  console.error(`render: ${message}`);
  process.exit(2);
}

function numberOption(values, name, fallback, { integer = false, min = -Infinity, max = Infinity } = {}) {
  if (values[name] === undefined) return fallback;
  const value = Number(values[name]);
  if (!Number.isFinite(value) || (integer && !Number.isInteger(value)) || value < min || value > max) {
    fail(`--${name} must be ${integer ? 'an integer' : 'a number'} in [${min}, ${max}], got '${values[name]}'`);
  }
  return value;
}

let values;
try {
  ({ values } = parseArgs({
    options: {
      out: { type: 'string', default: 'lake.png' },
      width: { type: 'string' },
      height: { type: 'string' },
      time: { type: 'string' },
      seed: { type: 'string' },
      help: { type: 'boolean', short: 'h' },
    },
  }));
} catch (error) {
  fail(error.message);
}
if (values.help) {
  console.log('usage: npm run render -- --out lake.png [--width 512] [--height 512] [--time 0] [--seed 1]');
  process.exit(0);
}
const width = numberOption(values, 'width', 512, { integer: true, min: 1, max: 8192 });
const height = numberOption(values, 'height', 512, { integer: true, min: 1, max: 8192 });
const time = numberOption(values, 'time', 0, { min: 0, max: 1e4 });
const seed = numberOption(values, 'seed', 1, { min: -1000, max: 1000 });

const kit = createHeadlessRenderer({ width, height });
const { scene, camera, dispose } = createTestScene({ time, seed });
camera.aspect = width / height;
camera.updateProjectionMatrix();
kit.renderer.outputColorSpace = THREE.SRGBColorSpace;
kit.renderer.render(scene, camera);
const out = savePNG(resolve(values.out), kit.readPixels());
dispose();
kit.dispose();
console.log(`wrote ${out} (${width}×${height}, time ${time}, seed ${seed})`);
