// Promoted by `npm run bench -- --promote` from a benchmark run of 2026-12-24 at 128²
// on ANGLE on AMD EPYC (headless-gl (ANGLE → Mesa under Xvfb)): Shoal's water configurations on the speed/accuracy Pareto front, for
// WaterSystem's quality: 'auto'. Do not edit; promote a new run instead.
import type { QualityProfile } from './quality.js';

export const QUALITY_PROFILES_MEASURED = {"date":"2026-12-24","device":"ANGLE on AMD EPYC (headless-gl (ANGLE → Mesa under Xvfb))","size":128};

export const QUALITY_PROFILES: readonly QualityProfile[] = [
  {
    "name": "Shoal default",
    "error": 1.498,
    "ratio": 1.202,
    "options": {}
  },
  {
    "name": "targets 1/4",
    "error": 1.452,
    "ratio": 1.276,
    "options": {
      "resolutionScale": 0.25
    }
  }
];
