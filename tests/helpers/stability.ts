import { mkdirSync, writeFileSync } from 'node:fs';

/** One row of docs/stability.md: written by the test that measures it, gathered by scripts/stability-report.mjs. */
export interface StabilityRow {
  /** Order and identity in the table, e.g. '1' or '3b'. */
  id: string;
  case: string;
  breaks: string;
  naive: string;
  shoal: string;
  measured: string;
}

export const STABILITY_DIR = 'test-output/stability';

export function recordStability(row: StabilityRow): void {
  mkdirSync(STABILITY_DIR, { recursive: true });
  writeFileSync(`${STABILITY_DIR}/${row.id}.json`, `${JSON.stringify(row, null, 2)}\n`);
}

export const fmt = (v: number, digits = 3): string => (Math.abs(v) >= 1e4 || (Math.abs(v) < 1e-3 && v !== 0) ? v.toExponential(2) : v.toFixed(digits));
