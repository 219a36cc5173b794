import { Vector4, type WebGLRenderer } from 'three';

const _now = new Vector4();

/**
 * The viewport and scissor a frame is drawing with, saved before something binds another target
 * and put back after setRenderTarget returns to the frame's: three's current viewport (which is
 * the GL one, an ArrayCamera's or XR eye's view included) and, where the scissor test is on, the GL
 * scissor box — and three's own boxes, which setRenderTarget(null) floors × pixel ratio where
 * setViewport and setScissor round them. Queries GL only for a scissored frame.
 */
export class ViewBoxes {
  private readonly current = new Vector4();
  private readonly glScissor = new Vector4();
  /** Whether the scissor box was read (the test is on, and the context not lost). */
  private scissorKnown = false;
  private readonly viewport = new Vector4();
  private readonly scissor = new Vector4();

  save(renderer: WebGLRenderer): void {
    renderer.getCurrentViewport(this.current);
    renderer.getViewport(this.viewport);
    renderer.getScissor(this.scissor);
    const target = renderer.getRenderTarget();
    this.scissorKnown = false;
    if (target ? target.scissorTest : renderer.getScissorTest()) {
      const gl = renderer.getContext();
      // null while the context is lost (which draws nothing anyway)
      const box = gl.getParameter(gl.SCISSOR_BOX) as Int32Array | null;
      if (box) {
        this.glScissor.fromArray(box);
        this.scissorKnown = true;
      }
    }
  }

  /** After setRenderTarget back to the frame's target (null: the canvas). */
  restore(renderer: WebGLRenderer): void {
    if (renderer.getRenderTarget() === null && !renderer.getCurrentViewport(_now).equals(this.current)) {
      // three's boxes rounded, as setViewport and setScissor made them
      renderer.setViewport(this.viewport);
      renderer.setScissor(this.scissor);
    }
    renderer.state.viewport(this.current);
    if (this.scissorKnown) renderer.state.scissor(this.glScissor);
  }
}
