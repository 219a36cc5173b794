// The underwater view's figures (underwaterView.ts) as the bench writes them: underwater-view.json
// and underwater-view.md beside results.json, and the same markdown in the README.
import type { UnderwaterViewRow } from './underwaterView.js';
import { frameFigures, writeViewSection, type ViewSectionRecord } from './viewFrames.js';

export type UnderwaterViewRecord = ViewSectionRecord<UnderwaterViewRow>;

export function underwaterViewMarkdown(record: UnderwaterViewRecord): string[] {
  const [floor, inAir, seen] = record.rows as [UnderwaterViewRow, UnderwaterViewRow, UnderwaterViewRow];
  const camera = record.view.camera!;
  return [
    '## The underwater view',
    '',
    `Under the absorbing water (the clear lake's \`absorption\`) looking down the lake's bank from (${camera.position.join(', ')}) towards (${camera.target.join(', ')}), the eye sees the bed directly through the water, the surface only at the top of the view. The float64 reference absorbs each traced ray over its own path below the plane (issue 17); its two sample sets differ by ${(255 * record.reference.frameMean).toFixed(2)}/255 mean over the frame. With the underwater view (\`lastFrame.underwater\`: ${seen.underwater}) the water's frame scores ${frameFigures(seen)}; the same water with the view hidden, the bed as if in air (as it drew before the view), ${frameFigures(inAir)}. The floor is the lake without water in the same view (${floor.medianMs.toFixed(2)} ms; ${String(record.device.backend)}, ${record.size}², ${record.rounds} interleaved rounds after ${record.warmup} of warm-up, one run${record.quick ? '; --quick: a smoke check, not figures to quote' : ''}). The reference: ![${record.view.name}](reference-${record.referenceName}.png)`,
    '',
  ];
}

export function writeUnderwaterView(out: string, record: UnderwaterViewRecord): void {
  writeViewSection(out, 'underwater-view', 'The underwater view', record, underwaterViewMarkdown(record));
}
