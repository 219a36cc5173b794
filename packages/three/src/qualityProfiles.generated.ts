// Promoted by `npm run bench -- --promote` from a benchmark run of 2026-12-14 at 128²
// on ANGLE on Intel(R) Xeon(R) Processor (headless-gl (ANGLE → Mesa under Xvfb)): Shoal's water configurations on the speed/accuracy Pareto front, for
// WaterSystem's quality: 'auto'. Do not edit; promote a new run instead.
import type { QualityProfile } from './quality.js';

export const QUALITY_PROFILES_MEASURED = {"date":"2026-12-14","device":"ANGLE on Intel(R) Xeon(R) Processor (headless-gl (ANGLE → Mesa under Xvfb))","size":128};

export const QUALITY_PROFILES: readonly QualityProfile[] = [
  {
    "name": "Shoal default",
    "error": 1.87,
    "ratio": 1.383,
    "options": {}
  },
  {
    "name": "targets 1/4",
    "error": 1.823,
    "ratio": 1.493,
    "options": {
      "resolutionScale": 0.25
    }
  }
];
