// The close caustics' figures (closeCaustics.ts) as the bench writes them: caustics-close.json and
// caustics-close.md beside results.json, and the same markdown in the README.
import { frameFigures, writeViewSection, type ViewFrameRow, type ViewSectionRecord } from './viewFrames.js';

export type CloseCausticsRecord = ViewSectionRecord<ViewFrameRow>;

export function closeCausticsMarkdown(record: CloseCausticsRecord): string[] {
  const [floor, even, lit] = record.rows as [ViewFrameRow, ViewFrameRow, ViewFrameRow];
  const camera = record.view.camera!;
  const gain = even.score.frame.deltaE - lit.score.frame.deltaE;
  const verdict = gain >= 0
    ? `The caustics bring the frame ${gain.toFixed(2)} ΔE00 nearer the reference here.`
    : `The caustics move the frame ${(-gain).toFixed(2)} ΔE00 further from the reference here: their pattern is not the one the light's own focusing makes at this distance.`;
  return [
    '## The caustics up close',
    '',
    `Over the clear lake's shallows (its \`absorption\`), from (${camera.position.join(', ')}) looking down at the bed about 2 units under the surface at (${camera.target.join(', ')}): a pixel of the bed is a few centimetres, far finer than the pattern the ripples focus, so here the metric judges the pattern itself. The float64 reference lights the bed through the ripples (the sun's rays traced forward: @shoal/reference's CausticMap); its two sample sets differ by ${(255 * record.reference.frameMean).toFixed(2)}/255 mean over the frame. With the terrain's caustics the frame scores ${frameFigures(lit)}; the same water over the evenly lit bed ${frameFigures(even)}. ${verdict} The floor is the lake without water in the same view (${floor.medianMs.toFixed(2)} ms; ${String(record.device.backend)}, ${record.size}², ${record.rounds} interleaved rounds after ${record.warmup} of warm-up, one run${record.quick ? '; --quick: a smoke check, not figures to quote' : ''}). The reference: ![${record.view.name}](reference-${record.referenceName}.png)`,
    '',
  ];
}

export function writeCloseCaustics(out: string, record: CloseCausticsRecord): void {
  writeViewSection(out, 'caustics-close', 'The caustics up close', record, closeCausticsMarkdown(record));
}
