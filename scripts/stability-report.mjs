#!/usr/bin/env node
// Gathers the rows the stability tests recorded (test-output/stability/*.json) into docs/stability.md.
// Run through `npm run stability`, which runs those tests first.
import { readdirSync, readFileSync, writeFileSync } from 'node:fs';

const dir = 'test-output/stability';
const rows = readdirSync(dir)
  .filter((file) => file.endsWith('.json'))
  .sort()
  .map((file) => JSON.parse(readFileSync(`${dir}/${file}`, 'utf8')));
const cell = (text) => String(text).replace(/\|/g, '\\|').replace(/\n/g, '<br>');
const lines = [
  '# Stability where the methods fail',
  '',
  'Each row is measured by `tests/stability/` on the machine that ran it (headless-gl, llvmpipe, float32) —',
  'the naive method too, where it does not fail the row says so — and regenerated with `npm run stability`.',
  '',
  '| # | case | what breaks | naive result | Shoal | measured |',
  '|---|---|---|---|---|---|',
  ...rows.map((row) => `| ${cell(row.id)} | ${cell(row.case)} | ${cell(row.breaks)} | ${cell(row.naive)} | ${cell(row.shoal)} | ${cell(row.measured)} |`),
  '',
  'Seams of the legacy kernel (case 08): corrected ![corrected](stability/seams-corrected.png) legacy ![legacy](stability/seams-legacy.png)',
  '',
];
writeFileSync('docs/stability.md', lines.join('\n'));
console.log(`docs/stability.md: ${rows.length} rows`);
