// The user-like scene's results as Markdown: the table, the breakdown, the goals.
import type { BrowserUserSweep } from './browserSweep.js';
import type { PlanarDifference, UserSweep } from './userSweep.js';
import type { WebGPUUserSweep } from './webgpuSweep.js';

export function userSceneMarkdown(sweep: UserSweep, device: Record<string, unknown>, chromium: BrowserUserSweep | null, webgpu: WebGPUUserSweep | null = null): string {
  const b = sweep.breakdown;
  const share = (ms: number): string => `${ms.toFixed(2)} ms (${((100 * ms) / Math.max(b.total, 1e-9)).toFixed(0)}%)`;
  return [
    "## A user's scene (three's standard materials, a moving camera)",
    '',
    `Not Shoal's lake: a 256²-segment \`MeshStandardMaterial\` terrain crossing the water, a sphere and a torus knot (half in the water), rocks wholly below it, 240 instanced trees, a directional and an ambient light, a plain background; the camera orbits and rises, so every frame differs (packages/bench/src/userScene.ts). ${sweep.size}², medians of ${sweep.rounds} interleaved rounds, ${String(device.backend)} (${String(device.glRenderer)}); ratios to the same scene without water and the same camera.`,
    '',
    '| configuration | ms | × floor | reflection from | reflection draw calls |',
    '|---|---|---|---|---|',
    ...sweep.results.map((r) => `| ${r.name} | ${r.medianMs.toFixed(2)} | ${r.ratioToFloor.toFixed(2)}× | ${r.reflectionSource ?? '—'} | ${r.reflectionDrawCalls ?? '—'} |`),
    '',
    `Where Shoal's default frame goes beyond the floor (${b.total.toFixed(2)} ms), by measured differences (headless-gl has no timer queries): the water plane's own draw ${share(b.waterPlane)}, the water's shading with the opaque copy ${share(b.shadingAndCopy)}, the reflection pass ${share(b.reflection)}. (The plane's share can be negative: an opaque plane hides the lake bed, whose shading is then skipped.)`,
    '',
    ...Object.values(sweep.goals).map((g) => `- ${g.goal}: ${g.value.toFixed(2)}, ${g.met ? 'met' : 'not met'}.`),
    '',
    differenceLine(sweep.differenceFromPlanar),
    '',
    ...(chromium
      ? [
          `### The same scene in Chromium: ${chromium.renderer}`,
          '',
          `CPU time per frame (the page waits for each frame)${chromium.timerQueries ? ' and GPU time from EXT_disjoint_timer_query_webgl2' : ''}; ratios to the floor of the same camera, never mixed with headless-gl's.`,
          '',
          '| configuration | CPU ms | × floor | GPU ms | GPU × floor | reflection from |',
          '|---|---|---|---|---|---|',
          ...chromium.results.map((r) => `| ${r.name} | ${r.cpuMedianMs.toFixed(2)} | ${r.ratioToFloor.toFixed(2)}× | ${r.gpuMedianMs === null ? '—' : r.gpuMedianMs.toFixed(2)} | ${r.gpuRatioToFloor === null ? '—' : `${r.gpuRatioToFloor.toFixed(2)}×`} | ${r.reflectionSource ?? '—'} |`),
          '',
          differenceLine(chromium.differenceFromPlanar),
          '',
          ...chromiumBreakdown(chromium),
        ]
      : ['(No Chromium run of this scene: Chromium was not available.)', '']),
    ...(webgpu ? webgpuSection(webgpu) : ['(No WebGPU run of this scene: Chromium had no WebGPU adapter.)', '']),
  ].join('\n');
}

/** How far the frames without a mirror pass are from Shoal default's. */
function differenceLine(d: PlanarDifference): string {
  const pair = (x: { frame: number; water: number }) => `${x.frame.toFixed(2)} over the frame, ${x.water.toFixed(2)} over the water`;
  return `Difference from Shoal default's frame (the planar pass, the paper's method; mean CIEDE2000, one camera; not an error against the truth, which this scene has no reference for): screen-space reflection ${pair(d.screenSpace)}; no reflection pass at all (sky only) ${pair(d.skyOnly)}; the terrain's grid drawn whole in the mirror (reflectionGrids null; the default draws a quarter of its rows and columns there) ${pair(d.wholeGrids)}.`;
}

/** Shoal default's GPU time beyond the floor in Chromium, split by the same differences (GPU timer queries per frame). */
function chromiumBreakdown(chromium: BrowserUserSweep): string[] {
  const gpu = (name: string): number | null => chromium.results.find((r) => r.name === name)?.gpuMedianMs ?? null;
  const [floor, plane, skyOnly, shoal] = ['floor (no water)', 'unlit plane', 'Shoal, sky reflection only', 'Shoal default'].map(gpu);
  if (floor == null || plane == null || skyOnly == null || shoal == null) return [];
  const total = shoal - floor;
  const share = (ms: number): string => `${ms.toFixed(2)} ms (${((100 * ms) / Math.max(total, 1e-9)).toFixed(0)}%)`;
  return [`GPU time of Shoal's default beyond the floor (${total.toFixed(2)} ms), by the same differences: the water plane ${share(plane - floor)}, shading with the opaque copy ${share(skyOnly - plane)}, the reflection pass ${share(shoal - skyOnly)}.`, ''];
}

/** The same scene on WebGPURenderer, beside three's TSL waters. */
function webgpuSection(webgpu: WebGPUUserSweep): string[] {
  return [
    `### The same scene on WebGPURenderer: ${webgpu.renderer}`,
    '',
    "@shoal/three/webgpu's water (Shoal's mirror, three's reflector() in its place, and the screen-space reflection) beside three's own TSL waters WaterMesh and Water2Mesh, on the same scene, camera path and standard materials. CPU time per frame, each frame waited for (three r187's timestamp query times the frame's last render pass only, so it is shown but not charted); ratios to this page's floor of the same camera.",
    '',
    '| configuration | CPU ms | × floor | last pass GPU ms | reflection from |',
    '|---|---|---|---|---|',
    ...webgpu.results.map((r) => `| ${r.name} | ${r.cpuMedianMs.toFixed(2)} | ${r.ratioToFloor.toFixed(2)}× | ${r.gpuMedianMs === null ? '—' : r.gpuMedianMs.toFixed(2)} | ${r.reflectionSource ?? '—'} |`),
    '',
    ...Object.values(webgpu.goals).map((g) => `- ${g.goal}: ${g.value.toFixed(2)}, ${g.met ? 'met' : 'not met'}.`),
    '',
  ];
}
