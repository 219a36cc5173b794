// Whether a water pass is drawing on WebGPURenderer (a mirror or a separate refraction): a water
// drawn inside one draws with what it has, as on WebGL (passes/passGuard.ts), instead of running
// its own passes for that pass's camera (which would nest once per water, and more with each).
let depth = 0;

export const waterPasses = {
  enter(): void {
    depth++;
  },
  leave(): void {
    depth--;
  },
  /** Inside a water pass now. */
  inside(): boolean {
    return depth > 0;
  },
};
