import { readFileSync } from 'node:fs';
import { profilesFromResults, profilesModule } from '@shoal/bench';
import { QUALITY_PROFILES, QUALITY_PROFILES_MEASURED } from '@shoal/three';

// `npm run bench -- --promote`: the explicit step from measured results to quality: 'auto'.
const results = JSON.parse(readFileSync('docs/bench/results.json', 'utf8'));

it("the committed profiles are the promotion of the committed full run, with its device and date", () => {
  expect(readFileSync('packages/three/src/qualityProfiles.generated.ts', 'utf8')).toBe(profilesModule(results));
  expect(QUALITY_PROFILES_MEASURED).toEqual({ date: results.generated.slice(0, 10), device: expect.stringContaining(String(results.device.cpu)), size: results.size });
  expect(QUALITY_PROFILES.map((p) => p.name)).toEqual(profilesFromResults(results).map((p) => p.name));
});

it('promotes only Pareto-front WaterSystem configurations, and refuses a --quick run', () => {
  const names = profilesFromResults(results).map((p) => p.name);
  expect(names.length).toBeGreaterThan(0);
  for (const name of names) expect(results.pareto).toContain(name);
  expect(names).not.toContain('terrain 64'); // on the front, but a terrain option, not the water's
  expect(() => profilesFromResults({ ...results, quick: true })).toThrow(/--quick run; promote a full run only/);
});
