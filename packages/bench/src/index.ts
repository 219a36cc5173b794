/**
 * Shoal's speed-against-accuracy benchmark (private).
 *
 * @packageDocumentation
 */
export { LakeReference, encodeSRGB, reflectRay, refractRay, type ReferenceImage, type ReferenceScene } from './reference/LakeReference.js';
export { referenceSceneFromLake } from './referenceScene.js';
export { configurations, runSweep, deviceRecord, type Configuration, type Measurement, type SweepOptions } from './sweep.js';
export { markPareto, speedAccuracySVG, type ChartPoint } from './chart.js';
export { createWater1, createWater2, proceduralNormalMap, type Peer } from './peers.js';
