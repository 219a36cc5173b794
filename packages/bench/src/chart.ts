// The speed-against-accuracy chart as SVG: error (whole-frame mean CIEDE2000 against the converged
// reference) against frame-time ratio to the no-water floor, the Pareto front (no configuration
// both faster and more accurate) joined, the no-water scene drawn as the worst-accuracy anchor.
export interface ChartPoint {
  name: string;
  ratio: number;
  error: number;
  kind: 'shoal' | 'peer' | 'floor';
  pareto: boolean;
}

const esc = (s: string): string => s.replace(/&/g, '&amp;').replace(/</g, '&lt;');

export function speedAccuracySVG(points: ChartPoint[], title: string): string {
  const W = 760;
  const H = 480;
  const left = 70;
  const right = 20;
  const top = 40;
  const bottom = 60;
  // log-scaled ratio (configurations span 0.4× to 15×), error axis fitted to the data
  const minRatio = Math.min(1, ...points.map((p) => p.ratio)) * 0.9;
  const maxRatio = Math.max(1.5, ...points.map((p) => p.ratio)) * 1.1;
  const minError = Math.min(...points.map((p) => p.error)) * 0.92;
  const maxError = Math.max(...points.map((p) => p.error)) * 1.05;
  const x = (r: number): number => left + (Math.log(r / minRatio) / Math.log(maxRatio / minRatio)) * (W - left - right - 90);
  const y = (e: number): number => H - bottom - ((e - minError) / (maxError - minError)) * (H - top - bottom);
  const front = points.filter((p) => p.pareto).sort((a, b) => a.ratio - b.ratio);
  const ratioTicks = [0.25, 0.5, 1, 1.5, 2, 3, 5, 10, 20, 50].filter((t) => t >= minRatio && t <= maxRatio);
  const errorTicks = Array.from({ length: 6 }, (_, i) => Number((minError + ((maxError - minError) * i) / 5).toFixed(3)));
  // labels: beside their point (right, else left), at the nearest height, alternately above and
  // below, where they overlap no label already placed
  const placed: Array<{ x: number; y: number; w: number }> = [];
  const label = (px: number, py: number, text: string): { x: number; y: number; anchor: string } => {
    const w = text.length * 6.2;
    const overlaps = (lx: number, ly: number): boolean => placed.some((b) => Math.abs(b.y - ly) < 12 && lx < b.x + b.w && b.x < lx + w);
    for (let step = 0; step < 40; step++) {
      const ly = py + 4 + (step % 2 === 0 ? -1 : 1) * 12 * Math.ceil(step / 2);
      for (const lx of [px + 7, px - 7 - w]) {
        if (lx >= left && lx + w <= W - right && !overlaps(lx, ly)) {
          placed.push({ x: lx, y: ly, w });
          return { x: lx, y: ly, anchor: 'start' };
        }
      }
    }
    return { x: px + 7, y: py - 6, anchor: 'start' };
  };
  const parts = [
    `<svg xmlns="http://www.w3.org/2000/svg" width="${W}" height="${H}" viewBox="0 0 ${W} ${H}" font-family="sans-serif" font-size="11">`,
    `<rect width="${W}" height="${H}" fill="white"/>`,
    `<text x="${W / 2}" y="22" text-anchor="middle" font-size="14">${esc(title)}</text>`,
    `<line x1="${left}" y1="${H - bottom}" x2="${W - right}" y2="${H - bottom}" stroke="black"/>`,
    `<line x1="${left}" y1="${top}" x2="${left}" y2="${H - bottom}" stroke="black"/>`,
    ...ratioTicks.map((t) => `<line x1="${x(t)}" y1="${H - bottom}" x2="${x(t)}" y2="${H - bottom + 4}" stroke="black"/><text x="${x(t)}" y="${H - bottom + 16}" text-anchor="middle">${t}×</text>`),
    ...errorTicks.map((t) => `<line x1="${left - 4}" y1="${y(t)}" x2="${left}" y2="${y(t)}" stroke="black"/><text x="${left - 8}" y="${y(t) + 4}" text-anchor="end">${t}</text>`),
    `<text x="${W / 2}" y="${H - 18}" text-anchor="middle">frame time ÷ the scene without water (log scale; lower is faster)</text>`,
    `<text transform="translate(18 ${H / 2}) rotate(-90)" text-anchor="middle">whole-frame ΔE00 against the converged reference (lower is better)</text>`,
    front.length > 1 ? `<polyline fill="none" stroke="#2a7" stroke-width="2" points="${front.map((p) => `${x(p.ratio)},${y(p.error)}`).join(' ')}"/>` : '',
    ...points.map((p) => {
      const colour = p.kind === 'floor' ? '#888' : p.kind === 'peer' ? '#c33' : p.pareto ? '#2a7' : '#47a';
      const shape =
        p.kind === 'floor'
          ? `<path d="M ${x(p.ratio)} ${y(p.error) - 6} l 6 6 l -6 6 l -6 -6 z" fill="${colour}"/>`
          : p.kind === 'peer'
            ? `<rect x="${x(p.ratio) - 5}" y="${y(p.error) - 5}" width="10" height="10" fill="${colour}"/>`
            : `<circle cx="${x(p.ratio)}" cy="${y(p.error)}" r="4.5" fill="${colour}"/>`;
      const at = label(x(p.ratio), y(p.error), p.name);
      return `${shape}<text x="${at.x}" y="${at.y}" text-anchor="${at.anchor}" fill="${colour}">${esc(p.name)}</text>`;
    }),
    `<text x="${W - right}" y="${top}" text-anchor="end" fill="#2a7">● Pareto front</text><text x="${W - right}" y="${top + 14}" text-anchor="end" fill="#47a">● Shoal</text><text x="${W - right}" y="${top + 28}" text-anchor="end" fill="#c33">■ three.js peers</text><text x="${W - right}" y="${top + 42}" text-anchor="end" fill="#888">◆ no water (anchor)</text>`,
    '</svg>',
  ];
  return parts.join('\n');
}

/** Marks the points no other point beats on both axes. */
export function markPareto<T extends { ratio: number; error: number; pareto?: boolean; kind?: string }>(points: T[]): T[] {
  // the no-water anchor is not a way to draw water: it is charted, not ranked
  const ranked = points.filter((p) => p.kind !== 'floor');
  for (const p of points) p.pareto = p.kind !== 'floor' && !ranked.some((q) => q !== p && q.ratio <= p.ratio && q.error <= p.error && (q.ratio < p.ratio || q.error < p.error));
  return points;
}
