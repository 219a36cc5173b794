// Promoted by `npm run bench -- --promote` from a benchmark run of 2026-12-13 at 128²
// on ANGLE on Intel(R) Xeon(R) Processor (headless-gl (ANGLE → Mesa under Xvfb)): Shoal's water configurations on the speed/accuracy Pareto front, for
// WaterSystem's quality: 'auto'. Do not edit; promote a new run instead.
import type { QualityProfile } from './quality.js';

export const QUALITY_PROFILES_MEASURED = {"date":"2026-12-13","device":"ANGLE on Intel(R) Xeon(R) Processor (headless-gl (ANGLE → Mesa under Xvfb))","size":128};

export const QUALITY_PROFILES: readonly QualityProfile[] = [
  {
    "name": "targets 1/4",
    "error": 1.823,
    "ratio": 1.288,
    "options": {
      "resolutionScale": 0.25
    }
  }
];
