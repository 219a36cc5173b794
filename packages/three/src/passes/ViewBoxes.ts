import { Vector4, type WebGLRenderer } from 'three';

const _now = new Vector4();

/**
 * The viewport and scissor a frame is drawing with, saved before something binds another target
 * and put back after setRenderTarget returns to the frame's: the GL boxes exactly (an
 * ArrayCamera's or XR eye's view, a split screen's), and three's own current viewport, which
 * setRenderTarget(null) floors × pixel ratio where setViewport rounds it.
 */
export class ViewBoxes {
  private readonly glViewport = new Vector4();
  private readonly glScissor = new Vector4();
  private readonly current = new Vector4();
  private readonly viewport = new Vector4();
  private readonly scissor = new Vector4();

  /** Whether the GL boxes were read (a lost context answers null, and draws nothing anyway). */
  private glKnown = false;

  save(renderer: WebGLRenderer): void {
    const gl = renderer.getContext();
    const viewport = gl.getParameter(gl.VIEWPORT) as Int32Array | null;
    const scissor = gl.getParameter(gl.SCISSOR_BOX) as Int32Array | null;
    this.glKnown = viewport !== null && scissor !== null;
    if (viewport && scissor) {
      this.glViewport.fromArray(viewport);
      this.glScissor.fromArray(scissor);
    }
    renderer.getCurrentViewport(this.current);
    renderer.getViewport(this.viewport);
    renderer.getScissor(this.scissor);
  }

  /** After setRenderTarget back to the frame's target (null: the canvas). */
  restore(renderer: WebGLRenderer): void {
    if (renderer.getRenderTarget() === null && !renderer.getCurrentViewport(_now).equals(this.current)) {
      // three's boxes rounded, as setViewport and setScissor made them
      renderer.setViewport(this.viewport);
      renderer.setScissor(this.scissor);
    }
    if (!this.glKnown) return;
    renderer.state.viewport(this.glViewport);
    renderer.state.scissor(this.glScissor);
  }
}
