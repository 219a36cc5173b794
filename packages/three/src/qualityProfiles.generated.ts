// Promoted by `npm run bench -- --promote` from a benchmark run of 2026-12-13 at 256²
// on ANGLE on AMD EPYC (headless-gl (ANGLE → Mesa under Xvfb)): Shoal's water configurations on the speed/accuracy Pareto front, for
// WaterSystem's quality: 'auto'. Do not edit; promote a new run instead.
import type { QualityProfile } from './quality.js';

export const QUALITY_PROFILES_MEASURED = {"date":"2026-12-13","device":"ANGLE on AMD EPYC (headless-gl (ANGLE → Mesa under Xvfb))","size":256};

export const QUALITY_PROFILES: readonly QualityProfile[] = [
  {
    "name": "exact Fresnel",
    "error": 0.1665,
    "ratio": 1.142,
    "options": {
      "fresnel": "exact"
    }
  },
  {
    "name": "targets 1/4",
    "error": 0.1705,
    "ratio": 1.042,
    "options": {
      "resolutionScale": 0.25
    }
  },
  {
    "name": "2 octaves",
    "error": 0.1688,
    "ratio": 1.128,
    "options": {
      "octaves": 2
    }
  }
];
