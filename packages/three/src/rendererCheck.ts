/** The oldest three whose WebGPURenderer and TSL @shoal/three/webgpu is built and tested on. */
export const WEBGPU_MIN_REVISION = 187;

/** Throws, naming what to use instead, when three is older than the WebGPU path needs. */
export function checkWebGPURevision(revision: string): void {
  const found = Number.parseInt(revision, 10);
  if (!(found >= WEBGPU_MIN_REVISION)) {
    throw new Error(`@shoal/three/webgpu needs three r${WEBGPU_MIN_REVISION} or later (its WebGPURenderer and TSL), found r${revision}: upgrade three, or draw with WebGLRenderer and @shoal/three`);
  }
}

/**
 * Throws when a water is drawn by the other kind of renderer: each WaterSystem is built for one
 * (`wantsWebGPU`: the node water of @shoal/three/webgpu), and the other fails in three's own terms.
 */
export function checkRendererKind(renderer: unknown, wantsWebGPU: boolean): void {
  const isWebGPU = (renderer as { isWebGPURenderer?: boolean }).isWebGPURenderer === true;
  if (isWebGPU === wantsWebGPU) return;
  throw new TypeError(wantsWebGPU
    ? 'WaterSystem from @shoal/three/webgpu is drawn by WebGPURenderer: for WebGLRenderer, import WaterSystem from @shoal/three'
    : 'WaterSystem from @shoal/three is drawn by WebGLRenderer: for WebGPURenderer, import WaterSystem from @shoal/three/webgpu');
}
