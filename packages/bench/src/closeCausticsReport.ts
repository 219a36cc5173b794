// The close caustics' figures (closeCaustics.ts) as the bench writes them: caustics-close.json and
// caustics-close.md beside results.json, and the same markdown in the README.
import { frameFigures, writeViewSection, type ViewFrameRow, type ViewSectionRecord } from './viewFrames.js';

export type CloseCausticsRecord = ViewSectionRecord<ViewFrameRow> & {
  /** The reference of the bed alone, the water hidden: its image is reference-<name>.png beside the record. */
  bedReferenceName: string;
  bedReference: ViewSectionRecord<ViewFrameRow>['reference'];
  /** The reference of that bed lit evenly, the water hidden. */
  bedEvenReferenceName: string;
  bedEvenReference: ViewSectionRecord<ViewFrameRow>['reference'];
};

/** The bound the caustics up close are held to: within one just-noticeable difference (ΔE00) of the terrain's own error. */
export const CLOSE_CAUSTICS_BOUND = 1;

export function closeCausticsMarkdown(record: CloseCausticsRecord): string[] {
  const [floor, even, lit, bedLit, bedOwn] = record.rows as [ViewFrameRow, ViewFrameRow, ViewFrameRow, ViewFrameRow, ViewFrameRow];
  const overOwn = bedLit.score.frame.deltaE - bedOwn.score.frame.deltaE;
  const bedGain = floor.score.frame.deltaE - bedLit.score.frame.deltaE;
  const bedVerdict = bedGain >= 0
    ? `the caustics bring the bed ${bedGain.toFixed(2)} ΔE00 nearer the reference than even light does`
    : `the caustics move the bed ${(-bedGain).toFixed(2)} ΔE00 further from the reference than even light: their pattern is not the light's own focusing at this depth`;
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
    `Seen through the water, the surface's own error (its reflections, glints and refraction) weighs in the frame as much as the bed's light. So the bed is also judged alone: the water not drawn, against the reference of the same bed with the water hidden (the camera's rays pass its plane; the sun's light on the bed is still focused by the ripples; its two sample sets differ by ${(255 * record.bedReference.frameMean).toFixed(2)}/255 mean over the frame). The bed with the terrain's caustics scores ${frameFigures(bedLit)}; evenly lit (the lake without water) ${frameFigures(floor).replace(/, [\d.]+× the floor$/, '')}: ${bedVerdict}. The terrain's own error, the evenly lit bed against a reference lit evenly too (${(255 * record.bedEvenReference.frameMean).toFixed(2)}/255 between its sample sets), is ${bedOwn.score.frame.deltaE.toFixed(2)} ΔE00, so what is left is the pattern's. The bound: the caustics' bed within ${CLOSE_CAUSTICS_BOUND} ΔE00 (one just-noticeable difference) of the terrain's own error, since the pattern is the one thing they add; ${overOwn <= CLOSE_CAUSTICS_BOUND ? `met (${overOwn.toFixed(2)} over it)` : `not met: ${overOwn.toFixed(2)} over it`}. The references: ![the bed alone](reference-${record.bedReferenceName}.png) ![the bed alone, evenly lit](reference-${record.bedEvenReferenceName}.png)`,
    '',
  ];
}

export function writeCloseCaustics(out: string, record: CloseCausticsRecord): void {
  writeViewSection(out, 'caustics-close', 'The caustics up close', record, closeCausticsMarkdown(record));
}
