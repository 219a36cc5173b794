/**
 * Shoal's speed-against-accuracy benchmark (private).
 *
 * @packageDocumentation
 */
export { referenceSceneFromLake } from './referenceScene.js';
export { roundOrder } from './roundOrder.js';
export { runSweep, deviceRecord, meanScore, type Measurement, type SweepOptions } from './sweep.js';
export { build, configurations, type Built, type Configuration } from './scenes.js';
export { markPareto, speedAccuracySVG, type ChartPoint } from './chart.js';
export { createWater1, createWater2, proceduralNormalMap, type Peer } from './peers.js';
export { profilesFromResults, profilesModule, promote, type PromotedProfile } from './promote.js';
export { ImageScorer, type ImageScore, type RegionScore } from './metrics/ImageScorer.js';
export { deltaE2000, labOf } from './metrics/colourDifference.js';
export { DEFAULT_RUNG, LADDER, type Rung } from './ladder.js';
export { BENCH_VIEWS, enterView, type BenchView } from './views.js';
