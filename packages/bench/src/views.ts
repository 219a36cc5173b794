// The views the bench scores every configuration in: a method is judged on all of them, not on
// the one it was tuned on. A view is a camera placement of the lake, with, for the rough-water
// view, look overrides of the water (live uniforms, so every configuration takes them).
import type { LakeScene, LakeView } from '@shoal/three';

export interface BenchView {
  name: string;
  view: LakeView;
  /** Uniform values of the water for this view (rough water), applied over each configuration's. */
  water?: { normalStrength?: number; rippleStrength?: number };
  /** A camera of its own in the view's scene (the lake's camera moved), where the named view's will not do. */
  camera?: { position: [number, number, number]; target: [number, number, number] };
}

export const BENCH_VIEWS: readonly BenchView[] = [
  { name: 'default', view: 'default' },
  { name: 'grazing', view: 'grazing' },
  { name: 'topDown', view: 'topDown' },
  { name: 'underwater', view: 'underwater' },
  // wind: bumps four times as tall, lookups three times as distorted
  { name: 'rough', view: 'default', water: { normalStrength: 0.48, rippleStrength: 0.036 } },
];

/**
 * Under the water looking down the lake's bank (issue 17's underwater view): the bed and the bank
 * seen directly through the water, the surface above the view. Not among BENCH_VIEWS (in the
 * lake's own underwater view the surface fills the frame): the absorbing water is judged in it
 * against a reference of its own.
 */
export const BANK_FROM_BELOW: BenchView = { name: 'bank from below', view: 'underwater', camera: { position: [-8, -1, 8], target: [-14, -3, 14] } };

/** Puts the lake in the view; returns what undoes the view's water overrides. */
export function enterView(lake: LakeScene, view: BenchView): () => void {
  lake.setView(view.view);
  if (view.camera) {
    lake.camera.position.set(...view.camera.position);
    lake.camera.lookAt(...view.camera.target);
    lake.camera.updateMatrixWorld();
  }
  const uniforms = lake.water.material.uniforms;
  const saved = { normalStrength: uniforms.normalStrength.value, rippleStrength: uniforms.rippleStrength.value };
  if (view.water?.normalStrength !== undefined) uniforms.normalStrength.value = view.water.normalStrength;
  if (view.water?.rippleStrength !== undefined) uniforms.rippleStrength.value = view.water.rippleStrength;
  return () => {
    uniforms.normalStrength.value = saved.normalStrength;
    uniforms.rippleStrength.value = saved.rippleStrength;
  };
}

/**
 * Close over the clear lake's shallows, looking down at the bed about 2 units under the surface
 * (issue 17's caustics): near enough that a pixel of the bed is a few centimetres, far finer than
 * the pattern the ripples focus, so the metric judges the pattern itself (from the default view a
 * pixel of the bed spans most of it). Not among BENCH_VIEWS: the caustics are judged in it against a
 * reference of their own.
 */
export const CAUSTICS_CLOSE: BenchView = { name: 'caustics close', view: 'default', camera: { position: [6, 2.5, 9.5], target: [6, -2.1, 5.5] } };
