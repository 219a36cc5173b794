// The views the bench scores every configuration in: a method is judged on all of them, not on
// the one it was tuned on. A view is a camera placement of the lake, with, for the rough-water
// view, look overrides of the water (live uniforms, so every configuration takes them).
import type { LakeScene, LakeView } from '@shoal/three';

export interface BenchView {
  name: string;
  view: LakeView;
  /** Uniform values of the water for this view (rough water), applied over each configuration's. */
  water?: { normalStrength?: number; rippleStrength?: number };
}

export const BENCH_VIEWS: readonly BenchView[] = [
  { name: 'default', view: 'default' },
  { name: 'grazing', view: 'grazing' },
  { name: 'topDown', view: 'topDown' },
  { name: 'underwater', view: 'underwater' },
  // wind: bumps four times as tall, lookups three times as distorted
  { name: 'rough', view: 'default', water: { normalStrength: 0.48, rippleStrength: 0.036 } },
];

/** Puts the lake in the view; returns what undoes the view's water overrides. */
export function enterView(lake: LakeScene, view: BenchView): () => void {
  lake.setView(view.view);
  const uniforms = lake.water.material.uniforms;
  const saved = { normalStrength: uniforms.normalStrength.value, rippleStrength: uniforms.rippleStrength.value };
  if (view.water?.normalStrength !== undefined) uniforms.normalStrength.value = view.water.normalStrength;
  if (view.water?.rippleStrength !== undefined) uniforms.rippleStrength.value = view.water.rippleStrength;
  return () => {
    uniforms.normalStrength.value = saved.normalStrength;
    uniforms.rippleStrength.value = saved.rippleStrength;
  };
}
