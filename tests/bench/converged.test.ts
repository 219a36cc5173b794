import { mkdtempSync, readdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { renderConverged } from '@shoal/reference';
import { deltaE2000, referenceSceneFromLake } from '@shoal/bench';
import { createLakeScene } from '@shoal/three';

// The converged reference reports its own residual, is deterministic, and is cached by scene.
const lake = createLakeScene({ time: 2, view: 'grazing' });
const scene = referenceSceneFromLake(lake);
lake.dispose();
const SIZE = 20;

describe('renderConverged', () => {
  it('reports the two sample sets\' disagreement, which falls as the budget grows; the same inputs give the same image', async () => {
    const small = await renderConverged(scene, SIZE, SIZE, { maxSamples: 2, gridCells: 256, workers: 2 });
    const larger = await renderConverged(scene, SIZE, SIZE, { maxSamples: 8, gridCells: 256, workers: 2 });
    const again = await renderConverged(scene, SIZE, SIZE, { maxSamples: 8, gridCells: 256, workers: 2 });
    expect(small.waterMask.some((v) => v === 1)).toBe(true);
    expect(small.residual.samplesMax).toBe(8); // one pass at 2 × 2 a set
    expect(larger.residual.samplesMax).toBe(128);
    expect(larger.residual.waterMean).toBeLessThan(small.residual.waterMean);
    expect(larger.residual.converged).toBe(larger.residual.waterMean <= larger.residual.meanBound && larger.residual.waterP99 <= larger.residual.p99Bound);
    expect(Array.from(again.linear)).toEqual(Array.from(larger.linear));
    // the image is the mean of the two sets: the larger budget's image moved less than the small one's residual allows for
    let moved = 0;
    for (let k = 0; k < larger.linear.length; k++) moved += Math.abs(larger.linear[k]! - small.linear[k]!);
    expect(moved / larger.linear.length).toBeLessThan(4 * small.residual.frameMean + 1e-3);
  }, 120_000);

  it('is read back from the cache for an unchanged scene, and traced again for a changed one', async () => {
    const cacheDir = mkdtempSync(join(tmpdir(), 'shoal-reference-cache-'));
    const first = await renderConverged(scene, 12, 12, { maxSamples: 2, gridCells: 128, workers: 1, cacheDir });
    const second = await renderConverged(scene, 12, 12, { maxSamples: 2, gridCells: 128, workers: 1, cacheDir });
    expect([first.cached, second.cached]).toEqual([false, true]);
    expect(Array.from(second.linear)).toEqual(Array.from(first.linear));
    expect(second.residual).toEqual(first.residual);
    const changed = await renderConverged({ ...scene, water: { ...scene.water, time: 3 } }, 12, 12, { maxSamples: 2, gridCells: 128, workers: 1, cacheDir });
    expect(changed.cached).toBe(false);
    expect(readdirSync(cacheDir)).toHaveLength(2);
  }, 120_000);
});

describe('CIEDE2000 (through culori)', () => {
  it.each([
    // Sharma, Wu & Dalal 2005, Table 1: pairs 1, 7 and 17 of the published test data
    [[50, 2.6772, -79.7751], [50, 0, -82.7485], 2.0425],
    [[50, 0, 0], [50, -1, 2], 2.3669],
    [[50, 2.5, 0], [73, 25, -18], 27.1492],
  ])('%j against %j is %f, as published', (a, b, expected) => {
    expect(deltaE2000(a, 0, b, 0)).toBeCloseTo(expected, 3);
  });
});
