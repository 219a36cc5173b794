// npm run bench -- --promote [--from docs/bench/results.json]
// The one step that turns measured results into the profiles WaterSystem's quality: 'auto' picks
// from: Shoal's water-only configurations on the speed/accuracy Pareto front of a full run,
// written to @shoal/three with the device and date they were measured on. The benchmark itself
// writes only its own outputs; promoting is a deliberate act (commit it from the reference machine).
import { readFileSync, writeFileSync } from 'node:fs';
import type { Measurement } from './sweep.js';

export interface PromotedProfile {
  name: string;
  error: number;
  ratio: number;
  options: Record<string, unknown>;
}

interface BenchSummary {
  generated: string;
  quick: boolean;
  size: number;
  device: Record<string, unknown>;
  results: Measurement[];
  pareto: string[];
}

/** The profiles of a run: Shoal's configurations on the Pareto front that are WaterSystem options on both renderers (terrain segments, LODs and bakes are not). */
export function profilesFromResults(summary: BenchSummary): PromotedProfile[] {
  if (summary.quick) throw new Error('bench --promote: these results come from a --quick run; promote a full run only');
  return summary.results
    // the profiles serve both renderers: options WebGPURenderer lacks so far (lookups, samples,
    // shorelineWidth, absorption, the terrain's caustics) are not profiles yet
    .filter((r) => r.kind === 'shoal' && !('segments' in r.options) && !('reflectionSegments' in r.options) && !('bakeHeights' in r.options) && !('lookups' in r.options) && !('samples' in r.options) && !('shorelineWidth' in r.options) && !('caustics' in r.options) && !('absorption' in r.options) && summary.pareto.includes(r.name))
    .map((r) => ({ name: r.name, error: Number(r.score.frame.deltaE.toFixed(3)), ratio: Number(r.ratioToFloor.toFixed(3)), options: r.options }));
}

/** The TypeScript module @shoal/three reads, recording where and when the numbers were measured. */
export function profilesModule(summary: BenchSummary): string {
  const profiles = profilesFromResults(summary);
  if (profiles.length === 0) throw new Error('bench --promote: no Shoal configuration on the Pareto front to promote');
  const device = `${String(summary.device.glRenderer)} on ${String(summary.device.cpu)} (${String(summary.device.backend)})`;
  return [
    `// Promoted by \`npm run bench -- --promote\` from a benchmark run of ${summary.generated.slice(0, 10)} at ${summary.size}²`,
    `// on ${device}: Shoal's water configurations on the speed/accuracy Pareto front, for`,
    "// WaterSystem's quality: 'auto'. Do not edit; promote a new run instead.",
    "import type { QualityProfile } from './quality.js';",
    '',
    `export const QUALITY_PROFILES_MEASURED = ${JSON.stringify({ date: summary.generated.slice(0, 10), device, size: summary.size })};`,
    '',
    `export const QUALITY_PROFILES: readonly QualityProfile[] = ${JSON.stringify(profiles, null, 2)};`,
    '',
  ].join('\n');
}

export function promote(resultsPath: string, moduleFile: string): string {
  const summary = JSON.parse(readFileSync(resultsPath, 'utf8')) as BenchSummary;
  writeFileSync(moduleFile, profilesModule(summary));
  return moduleFile;
}
