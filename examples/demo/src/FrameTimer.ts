/**
 * Frame time for the readout: CPU time between frames (a smoothed average) and, where the context
 * offers EXT_disjoint_timer_query_webgl2, the GPU time of each frame's rendering. Queries are read
 * back a few frames later (they are asynchronous), and dropped when the GPU reports a disjoint.
 */
export class FrameTimer {
  frameMs = 0;
  gpuMs: number | null = null;
  frames = 0;
  private last = 0;
  private timer: { TIME_ELAPSED_EXT: number; GPU_DISJOINT_EXT: number } | null;
  private readonly pending: WebGLQuery[] = [];
  private active: WebGLQuery | null = null;

  /** `gl`: the WebGL2 context whose GPU time to measure; null (WebGPURenderer): CPU time only. */
  constructor(private readonly gl: WebGL2RenderingContext | null) {
    this.timer = gl ? gl.getExtension('EXT_disjoint_timer_query_webgl2') : null;
  }

  /** After a context loss the queries and the extension object are gone: start again. */
  reset(): void {
    this.pending.length = 0;
    this.active = null;
    this.gpuMs = null;
    this.timer = !this.gl || this.gl.isContextLost() ? null : this.gl.getExtension('EXT_disjoint_timer_query_webgl2');
  }

  get hasGpuTimer(): boolean {
    return this.timer !== null;
  }

  begin(now: number): void {
    if (this.gl?.isContextLost()) return;
    if (this.last > 0) {
      const dt = now - this.last;
      this.frameMs = this.frames < 2 ? dt : this.frameMs * 0.9 + dt * 0.1;
    }
    this.last = now;
    this.frames++;
    if (this.active) this.end(); // a frame that threw before end(): close its query
    if (this.gl && this.timer && this.pending.length < 4) {
      this.active = this.gl.createQuery();
      if (this.active) this.gl.beginQuery(this.timer.TIME_ELAPSED_EXT, this.active);
    }
  }

  end(): void {
    const gl = this.gl;
    if (!gl || gl.isContextLost()) return;
    if (this.timer && this.active) {
      gl.endQuery(this.timer.TIME_ELAPSED_EXT);
      this.pending.push(this.active);
      this.active = null;
    }
    while (this.timer && this.pending.length > 0) {
      const query = this.pending[0]!;
      if (!gl.getQueryParameter(query, gl.QUERY_RESULT_AVAILABLE)) break;
      const disjoint = gl.getParameter(this.timer.GPU_DISJOINT_EXT) as boolean;
      const ns = gl.getQueryParameter(query, gl.QUERY_RESULT) as number;
      if (!disjoint) this.gpuMs = this.gpuMs === null ? ns / 1e6 : this.gpuMs * 0.9 + (ns / 1e6) * 0.1;
      gl.deleteQuery(query);
      this.pending.shift();
    }
  }

  describe(): string {
    const gpu = this.gpuMs === null ? (this.hasGpuTimer ? ' · GPU …' : '') : ` · GPU ${this.gpuMs.toFixed(2)} ms`;
    return `frame ${this.frameMs.toFixed(1)} ms (${(1000 / Math.max(this.frameMs, 1e-3)).toFixed(0)} fps)${gpu}`;
  }
}
