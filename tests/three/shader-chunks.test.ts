// Shoal's materials resolve their chunks themselves (shaderSource.ts): nothing is written into
// three's global ShaderChunk, so a second copy of Shoal (or anything else) writing chunks of the
// same names there changes nothing in what this copy draws.
import * as THREE from 'three';
import { createHeadlessRenderer } from '@shoal/testkit';
import { createLakeScene } from '@shoal/three';
import { maxDiff } from '../helpers/images';

const shoalChunks = (): string[] => Object.keys(THREE.ShaderChunk).filter((name) => name.startsWith('shoal_'));

it("draws the lake without touching THREE.ShaderChunk, and as it did when another copy's chunks are there", () => {
  const kit = createHeadlessRenderer({ width: 64, height: 64 });
  const before = shoalChunks();
  const lake = createLakeScene({ time: 2 });
  kit.renderer.render(lake.scene, lake.camera);
  const image = kit.readPixels();
  expect(shoalChunks()).toEqual(before);
  lake.dispose();
  // another copy's chunks of the same names, broken on purpose: a fresh lake compiles and draws the same
  const table = THREE.ShaderChunk as unknown as Record<string, string>;
  for (const family of ['noise', 'optics', 'lighting', 'surface', 'terrain', 'water', 'caustics']) table[`shoal_${family}`] = '#error another copy of Shoal';
  try {
    const again = createLakeScene({ time: 2 });
    kit.renderer.render(again.scene, again.camera);
    expect(maxDiff(kit.readPixels(), image)).toBe(0);
    again.dispose();
  } finally {
    for (const family of ['noise', 'optics', 'lighting', 'surface', 'terrain', 'water', 'caustics']) delete table[`shoal_${family}`];
    kit.dispose();
  }
});
