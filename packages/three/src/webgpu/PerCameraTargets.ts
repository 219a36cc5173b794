import { DepthTexture, HalfFloatType, RenderTarget, type Camera } from 'three/webgpu';

/** Frames a camera may go undrawn before its pass gives up its target and camera copy. */
export const KEPT_FRAMES = 60;

interface Entry {
  copy: Camera;
  target: RenderTarget | null;
  used: number;
}

/**
 * A pass's render target and camera copy for each camera it draws for (each keeps its own image:
 * 'onChange' keeps it across frames, and two cameras in one frame each sample their own). A
 * camera not drawn for KEPT_FRAMES frames gives both up, so an app that makes cameras as it goes
 * holds no target, and no camera, per camera it has dropped.
 */
export class PerCameraTargets {
  private readonly entries = new Map<Camera, Entry>();

  /** Called with each target given up, before it is disposed. */
  constructor(private readonly released: (target: RenderTarget) => void = () => {}) {}

  /** The camera's copy (made from it on first use), marked used at `frame`; frees what other cameras left unused since. */
  copyOf(camera: Camera, frame: number): Camera {
    let entry = this.entries.get(camera);
    if (!entry) {
      entry = { copy: camera.clone(), target: null, used: frame };
      this.entries.set(camera, entry);
    }
    entry.used = frame;
    for (const [other, e] of this.entries) {
      if (frame - e.used <= KEPT_FRAMES) continue;
      this.release(e);
      this.entries.delete(other);
    }
    return entry.copy;
  }

  /** The camera's target, or null before one is made. */
  targetOf(camera: Camera): RenderTarget | null {
    return this.entries.get(camera)?.target ?? null;
  }

  /**
   * The camera's half-float target, made at the given size on first use (copyOf first); with
   * `depth`, its depth a texture that can be sampled (and kept one while asked for).
   */
  makeTarget(camera: Camera, width: number, height: number, depth = false): RenderTarget {
    const entry = this.entries.get(camera)!;
    // a target drawn without a depth texture is made anew with one (three binds a target's depth once)
    if (depth && entry.target && !entry.target.depthTexture) {
      this.release(entry);
      entry.target = null;
    }
    entry.target ??= new RenderTarget(width, height, { type: HalfFloatType, ...(depth ? { depthTexture: new DepthTexture(width, height) } : {}) });
    return entry.target;
  }

  /** How many targets are held (for tests). */
  get size(): number {
    let n = 0;
    for (const e of this.entries.values()) if (e.target) n++;
    return n;
  }

  dispose(): void {
    for (const e of this.entries.values()) this.release(e);
    this.entries.clear();
  }

  private release(entry: Entry): void {
    if (!entry.target) return;
    this.released(entry.target);
    entry.target.depthTexture?.dispose();
    entry.target.dispose();
  }
}
