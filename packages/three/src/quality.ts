import type { FresnelMode } from './WaterMaterial.js';
import type { RefractionMode } from './waterSystemOptions.js';
import { QUALITY_PROFILES, QUALITY_PROFILES_MEASURED } from './qualityProfiles.generated.js';

/** One measured configuration: its error against the ray-traced reference and its cost. */
export interface QualityProfile {
  name: string;
  /** Whole-frame mean CIEDE2000 against the converged float64 reference, the mean over the bench's views (docs/bench). */
  error: number;
  /** Frame time ÷ the same scene without water. */
  ratio: number;
  options: { refraction?: RefractionMode; resolutionScale?: number; octaves?: number; fresnel?: FresnelMode };
}

/**
 * "No more than the scene needs", made executable: the cheapest measured configuration whose error
 * is within the budget (of equally cheap ones, the more accurate), or the most accurate one when
 * none is.
 */
export function chooseQualityProfile(errorBudget: number, profiles: readonly QualityProfile[] = QUALITY_PROFILES): QualityProfile {
  if (profiles.length === 0) throw new Error('chooseQualityProfile: no measured profiles (run npm run bench, then npm run bench -- --promote)');
  const within = profiles.filter((p) => p.error <= errorBudget);
  // the cheapest; of equally cheap ones, the more accurate
  if (within.length > 0) return within.reduce((best, p) => (p.ratio < best.ratio || (p.ratio === best.ratio && p.error < best.error) ? p : best));
  return profiles.reduce((best, p) => (p.error < best.error ? p : best));
}

/** The profiles, and where and when they were measured (promoted from a benchmark run). */
export { QUALITY_PROFILES, QUALITY_PROFILES_MEASURED };
