import { Color, type Camera, type Material, type Renderer, type RenderTarget, type Scene } from 'three/webgpu';
import { waterPasses } from './passDepth.js';

/** The clear colour a pass found, put back after it (a module scratch: passes do not nest). */
const _found = new Color();

/** What a pass hides while it draws: the other waters in its plane. */
export interface PassSurface {
  hideInPlane(scene: Scene): void;
  showInPlane(): void;
}

/**
 * Draws `scene` from `view` into `target` as a water pass (the mirror's or the refraction's): the
 * drawing water (`material`) and the other waters in its plane hidden, the target cleared, and the
 * renderer's target, clear colour and autoClear put back after, with whatever `prepare` changed
 * (by `restore`), however the render ends.
 */
export function drawWaterPass(renderer: Renderer, scene: Scene, view: Camera, target: RenderTarget, material: Material, surface: PassSurface, prepare: () => void, restore: () => void): void {
  const previousTarget = renderer.getRenderTarget();
  const previousAutoClear = renderer.autoClear;
  const clearColor = renderer.getClearColor(_found);
  const clearAlpha = renderer.getClearAlpha();
  material.visible = false;
  surface.hideInPlane(scene);
  try {
    prepare();
    renderer.autoClear = true;
    renderer.setRenderTarget(target);
    waterPasses.enter();
    renderer.render(scene, view);
  } finally {
    waterPasses.leave();
    restore();
    surface.showInPlane();
    renderer.setClearColor(clearColor, clearAlpha);
    renderer.setRenderTarget(previousTarget);
    renderer.autoClear = previousAutoClear;
    material.visible = true;
  }
}
