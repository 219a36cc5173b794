// The speed-against-accuracy chart as SVG: error (1 − SSIM on the water) against frame-time ratio
// to the no-water floor, the Pareto front (no configuration both faster and more accurate) joined.
export interface ChartPoint {
  name: string;
  ratio: number;
  error: number;
  kind: 'shoal' | 'peer';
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
  // labels: beside their point, moved up past any label already placed where they would overlap
  const placed: Array<{ x: number; y: number; w: number }> = [];
  const labelY = (px: number, py: number, text: string): number => {
    const w = text.length * 6.2;
    let ly = py - 6;
    for (let guard = 0; guard < 40 && placed.some((b) => Math.abs(b.y - ly) < 12 && px + 7 < b.x + b.w && b.x < px + 7 + w); guard++) ly -= 12;
    placed.push({ x: px + 7, y: ly, w });
    return ly;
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
    `<text transform="translate(18 ${H / 2}) rotate(-90)" text-anchor="middle">1 − SSIM against the ray-traced reference (lower is more accurate)</text>`,
    front.length > 1 ? `<polyline fill="none" stroke="#2a7" stroke-width="2" points="${front.map((p) => `${x(p.ratio)},${y(p.error)}`).join(' ')}"/>` : '',
    ...points.map((p) => {
      const colour = p.kind === 'peer' ? '#c33' : p.pareto ? '#2a7' : '#47a';
      const shape = p.kind === 'peer' ? `<rect x="${x(p.ratio) - 5}" y="${y(p.error) - 5}" width="10" height="10" fill="${colour}"/>` : `<circle cx="${x(p.ratio)}" cy="${y(p.error)}" r="4.5" fill="${colour}"/>`;
      return `${shape}<text x="${x(p.ratio) + 7}" y="${labelY(x(p.ratio), y(p.error), p.name)}" fill="${colour}">${esc(p.name)}</text>`;
    }),
    `<text x="${W - right}" y="${top}" text-anchor="end" fill="#2a7">● Pareto front</text><text x="${W - right}" y="${top + 14}" text-anchor="end" fill="#47a">● Shoal</text><text x="${W - right}" y="${top + 28}" text-anchor="end" fill="#c33">■ three.js peers</text>`,
    '</svg>',
  ];
  return parts.join('\n');
}

/** Marks the points no other point beats on both axes. */
export function markPareto<T extends { ratio: number; error: number; pareto?: boolean }>(points: T[]): T[] {
  for (const p of points) p.pareto = !points.some((q) => q !== p && q.ratio <= p.ratio && q.error <= p.error && (q.ratio < p.ratio || q.error < p.error));
  return points;
}
