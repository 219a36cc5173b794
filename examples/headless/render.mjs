#!/usr/bin/env node
// Renders the lake scene headlessly (headless-gl, WebGL2) to a PNG: the same scene as the demo.
//   npm run render -- --out lake.png [--width 512] [--height 512] [--preset calm|rugged]
//                     [--time 0] [--camera default|grazing|topDown] [--fresnel schlick|exact]
import { parseArgs } from 'node:util';
import { resolve } from 'node:path';
import { createHeadlessRenderer, savePNG } from '@shoal/testkit';
import { createLakeScene } from '@shoal/three';

const USAGE = 'usage: npm run render -- --out lake.png [--width 512] [--height 512] [--preset calm|rugged] [--time 0] [--camera default|grazing|topDown] [--fresnel schlick|exact]';

function fail(message) {
  console.error(`render: ${message}\n${USAGE}`);
  process.exit(2);
}

function numberOption(values, name, fallback, { integer = false, min = -Infinity, max = Infinity } = {}) {
  if (values[name] === undefined) return fallback;
  const value = Number(values[name]);
  if (values[name].trim() === '' || !Number.isFinite(value) || (integer && !Number.isInteger(value)) || value < min || value > max) {
    fail(`--${name} must be ${integer ? 'an integer' : 'a number'} in [${min}, ${max}], got '${values[name]}'`);
  }
  return value;
}

function choiceOption(values, name, choices) {
  const value = values[name] ?? choices[0];
  if (!choices.includes(value)) fail(`--${name} must be one of ${choices.join(', ')}, got '${value}'`);
  return value;
}

let values;
try {
  ({ values } = parseArgs({
    options: {
      out: { type: 'string', default: 'lake.png' },
      width: { type: 'string' },
      height: { type: 'string' },
      preset: { type: 'string' },
      time: { type: 'string' },
      camera: { type: 'string' },
      fresnel: { type: 'string' },
      help: { type: 'boolean', short: 'h' },
    },
  }));
} catch (error) {
  fail(error.message);
}
if (values.help) {
  console.log(USAGE);
  process.exit(0);
}
const width = numberOption(values, 'width', 512, { integer: true, min: 1, max: 8192 });
const height = numberOption(values, 'height', 512, { integer: true, min: 1, max: 8192 });
const time = numberOption(values, 'time', 0, { min: 0, max: 1e6 });
const preset = choiceOption(values, 'preset', ['calm', 'rugged']);
const view = choiceOption(values, 'camera', ['default', 'grazing', 'topDown']);
const fresnel = choiceOption(values, 'fresnel', ['schlick', 'exact']);

const kit = createHeadlessRenderer({ width, height });
const lake = createLakeScene({ preset, view, time, aspect: width / height, water: { fresnel } });
kit.renderer.render(lake.scene, lake.camera);
const out = savePNG(resolve(values.out), kit.readPixels());
lake.dispose();
kit.dispose();
console.log(`wrote ${out} (${width}×${height}, preset ${preset}, camera ${view}, time ${time}, ${fresnel} Fresnel)`);
