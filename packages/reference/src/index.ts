/**
 * Shoal's float64 oracles: the scalar functions every shader chunk is checked against,
 * written from the equations rather than ported from the GLSL, and the ray tracer of the lake
 * that the benchmark treats as ground truth.
 *
 * @packageDocumentation
 */
export { LakeReference, encodeSRGB, reflectRay, refractRay, type ReferenceImage, type ReferenceScene } from './LakeReference.js';
export { fresnelExact, fresnelTransmittance, schlickCorrected, schlickNaive } from './optics.js';
export { CORRECTED_KERNEL, FBM_SHIFT, LEGACY_KERNEL, SNOISE_GRADIENT_VARIANCE, fbmGrad, fbmGradFiltered, simplexNoiseGrad, type SimplexKernel } from './simplex.js';
export { edgeSafe, gaussian2, normalize, perturbNormal, phong, reflectLight, skyColor, smoothstep, terrainColor, type Vec3 } from './surface.js';
export { SHIFT_X, SHIFT_Y, terrainGradient, terrainHeight, type TerrainParameters } from './terrain.js';
export { waterShade, type WaterShadeInputs } from './waterShade.js';
export { viewFromDepth, waterAbsorbed, waterPathBelow, waterTransmittance } from './absorption.js';
export { FOAM_DRIFT, FOAM_SCALE, shoreFoam } from './shoreFoam.js';
export { CausticMap, type CausticLight, type CausticMapOptions } from './causticMap.js';
export { renderConverged, type ConvergedImage, type ConvergenceOptions, type Residual } from './renderConverged.js';
export { sampleSeed, seededRandom, stratified } from './stratifiedSamples.js';
