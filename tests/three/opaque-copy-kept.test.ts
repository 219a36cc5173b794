// reflectionUpdate 'onChange' keeps the copy of the opaque pass ('reuse' refraction, the
// screen-space reflection) while nothing it shows changed: a still camera over a still scene
// copies once, the ripples' clock moving on; what it shows changing, or the renderer's settings for
// it, or invalidate(), takes it again. The kept copy must be the current one: the frame equals the
// one 'always' draws.
import * as THREE from 'three';
import { createHeadlessRenderer, type HeadlessRenderer } from '@shoal/testkit';
import { WaterSystem, type WaterSystemOptions } from '@shoal/three';
import { maxDiff } from '../helpers/images';

const SIZE = 64;
let kit: HeadlessRenderer;
beforeAll(() => {
  kit = createHeadlessRenderer({ width: SIZE, height: SIZE });
});
afterAll(() => kit.dispose());

/** A water over a bed, a box above it and one under it (seen through it: in the copy the refraction samples), drawn into a target with a depth the copy can take. */
function setup(options: WaterSystemOptions = {}) {
  const water = new WaterSystem({ size: 30, reflectionUpdate: 'onChange', resolutionScale: 1, ...options });
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0.5, 0.6, 0.8);
  const sun = new THREE.DirectionalLight(0xffffff, 2);
  sun.position.set(3, 10, 4);
  const material = (color: number) => new THREE.MeshStandardMaterial({ color });
  const bed = new THREE.Mesh(new THREE.PlaneGeometry(40, 40).rotateX(-Math.PI / 2), material(0xb09060));
  bed.position.y = -3;
  const above = new THREE.Mesh(new THREE.BoxGeometry(2, 2, 2), material(0xcc3322));
  above.position.set(-3, 2, 0);
  const under = new THREE.Mesh(new THREE.BoxGeometry(3, 1, 3), material(0x22cc44));
  under.position.set(1, -1.5, 1);
  scene.add(new THREE.AmbientLight(0xffffff, 0.4), sun, bed, above, under, water);
  const camera = new THREE.PerspectiveCamera(50, 1, 0.1, 200);
  camera.position.set(0, 7, 14);
  camera.lookAt(0, -1, 0);
  camera.updateMatrixWorld();
  const view = new THREE.WebGLRenderTarget(SIZE, SIZE, { depthBuffer: true });
  // the copies the GL context is asked for (colour: copyTexSubImage2D; with the depth, a blit)
  const gl = kit.renderer.getContext() as WebGL2RenderingContext;
  const originals = { copyTexSubImage2D: gl.copyTexSubImage2D, blitFramebuffer: gl.blitFramebuffer };
  const copyColour = originals.copyTexSubImage2D.bind(gl);
  const blit = originals.blitFramebuffer.bind(gl);
  let copies = 0;
  Object.assign(gl, {
    copyTexSubImage2D: (...args: Parameters<WebGL2RenderingContext['copyTexSubImage2D']>) => { copies++; copyColour(...args); },
    blitFramebuffer: (...args: Parameters<WebGL2RenderingContext['blitFramebuffer']>) => { copies++; blit(...args); },
  });
  /** Renders a frame from `eye`; whether it kept the copy, checked against the copies the context was asked for. */
  const frame = (eye: THREE.Camera = camera): boolean => {
    copies = 0;
    kit.renderer.setRenderTarget(view);
    kit.renderer.render(scene, eye);
    kit.renderer.setRenderTarget(null);
    const kept = water.lastFrame.opaqueCopyKept;
    if (water.lastFrame.reusedOpaque || water.lastFrame.screenSpaceReflection) expect(copies === 0).toBe(kept);
    return kept;
  };
  const image = () => kit.readPixels(view);
  const dispose = () => {
    Object.assign(gl, originals);
    water.dispose();
    for (const mesh of [bed, above, under]) {
      mesh.geometry.dispose();
      mesh.material.dispose();
    }
    view.dispose();
  };
  return { water, scene, camera, view, under, above, frame, image, dispose };
}

describe("reflectionUpdate 'onChange' keeps the opaque pass's copy", () => {
  it("copies the first frame, then not again while nothing changes — the ripples' clock included", () => {
    const { water, frame, dispose } = setup();
    try {
      expect(frame()).toBe(false);
      expect(water.lastFrame.reusedOpaque).toBe(true);
      expect(frame()).toBe(true);
      water.update(0.5);
      expect(frame()).toBe(true);
    } finally {
      dispose();
    }
  });

  it('copies again after a moved object, a moved camera, a renderer setting, invalidate(); every frame without the clear', () => {
    const { water, camera, under, above, frame, dispose } = setup();
    try {
      frame();
      under.position.x += 0.5;
      expect(frame()).toBe(false);
      expect(frame()).toBe(true);
      above.material.color.set(0x2244ff); // a uniform value, no version bump
      expect(frame()).toBe(false);
      camera.position.x += 0.1;
      camera.updateMatrixWorld();
      expect(frame()).toBe(false);
      expect(frame()).toBe(true);
      kit.renderer.toneMappingExposure = 1.5;
      try {
        expect(frame()).toBe(false);
      } finally {
        kit.renderer.toneMappingExposure = 1;
      }
      expect(frame()).toBe(false);
      expect(frame()).toBe(true);
      water.invalidate();
      expect(frame()).toBe(false);
      expect(frame()).toBe(true);
      // a renderer that does not clear holds what earlier renders left: copied every frame, and
      // once the clear is back, copied again (what was copied without it is not kept)
      kit.renderer.autoClear = false;
      try {
        expect(frame()).toBe(false);
        expect(frame()).toBe(false);
      } finally {
        kit.renderer.autoClear = true;
      }
      expect(frame()).toBe(false);
      expect(frame()).toBe(true);
      water.reflectionUpdate = 'always';
      expect(frame()).toBe(false);
      expect(frame()).toBe(false);
    } finally {
      dispose();
    }
  });

  // the plain copy; with absorption, colour and depth; the screen-space reflection, which takes both before the passes
  it.each<[string, WaterSystemOptions, 'reusedOpaque' | 'absorbed' | 'screenSpaceReflection']>([
    ['the colour copy', {}, 'reusedOpaque'],
    ['colour and depth (absorption)', { absorption: [0.4, 0.15, 0.08], waterOpacity: 0 }, 'absorbed'],
    ['colour and depth (screen-space reflection)', { reflectionMethod: 'screenSpace' }, 'screenSpaceReflection'],
  ])("the kept copy is the current one: %s gives the frame 'always' draws", (_name, options, used) => {
    const { water, under, frame, image, dispose } = setup(options);
    try {
      frame();
      under.position.x -= 1.5; // taken again
      frame();
      water.update(0.7);
      expect(frame()).toBe(true);
      expect(water.lastFrame[used]).toBe(true);
      const kept = image();
      water.reflectionUpdate = 'always';
      expect(frame()).toBe(false);
      expect(maxDiff(kept, image())).toBe(0);
      // and the box's move shows: the frame is not the one before it
      under.position.x += 1.5;
      frame();
      expect(maxDiff(kept, image())).toBeGreaterThan(20);
    } finally {
      dispose();
    }
  });

  it("after a frame from a camera under the water, the still camera's is the one 'always' draws", () => {
    // under the absorbing water, looking down at the bed: its underwater view copies the opaque
    // pass into the same copy. (Here its surface is drawn too, so the view's signature differs
    // next frame anyway; where it is not, WaterSystem forgets the kept view whenever the
    // underwater view copies: the next test.)
    const { water, frame, image, dispose } = setup({ absorption: [0.4, 0.15, 0.08], waterOpacity: 0 });
    const below = new THREE.PerspectiveCamera(50, 1, 0.1, 200);
    below.position.set(0, -1, 0);
    below.lookAt(0, -5, 0.5);
    below.updateMatrixWorld();
    try {
      frame();
      expect(frame()).toBe(true);
      kit.renderer.setRenderTarget(null);
      frame(below);
      expect(water.lastFrame.underwater).toBe(true);
      expect(frame()).toBe(false);
      const after = image();
      water.reflectionUpdate = 'always';
      frame();
      expect(maxDiff(after, image())).toBe(0);
    } finally {
      dispose();
    }
  });

  it("after a frame under the water whose surface that camera does not draw, the still camera's is the one 'always' draws after the same frames", () => {
    // a small water (its bounding sphere 2.1 units round its centre) seen from 2.5 units under it,
    // looking straight down: the surface lies wholly behind the near plane and three culls it, so
    // only the underwater view runs that frame, and its copy overwrites the one kept for the still
    // camera. Without forgetting the kept view there, the still camera's next frame keeps that
    // overwritten copy, its own view being unchanged (shown). Compared with 'always' after the
    // same frames: on three 0.163 the frame after one drawn from below differs from the frames
    // before it at two pixels, by 11 levels, with 'always' as well (not the kept copy's doing).
    const below = new THREE.PerspectiveCamera(50, 1, 0.1, 200);
    below.position.set(0.2, -2.5, 0.3);
    below.lookAt(0.2, -6, 0.35);
    below.updateMatrixWorld();
    const afterBelow = (reflectionUpdate: 'onChange' | 'always') => {
      const { water, scene, view, frame, image, dispose } = setup({ size: 3, absorption: [0.4, 0.15, 0.08], waterOpacity: 0, reflectionUpdate });
      let surfaceDrawn = 0;
      const onBefore = water.surface.onBeforeRender;
      water.surface.onBeforeRender = function (...args) {
        surfaceDrawn++;
        onBefore.apply(this, args);
      };
      try {
        frame();
        expect(frame()).toBe(reflectionUpdate === 'onChange');
        surfaceDrawn = 0;
        // (drawn directly: the surface's own figures in lastFrame are its last drawn frame's)
        kit.renderer.setRenderTarget(view);
        kit.renderer.render(scene, below);
        kit.renderer.setRenderTarget(null);
        expect(water.lastFrame.underwater).toBe(true);
        expect(surfaceDrawn).toBe(0);
        expect(frame()).toBe(false);
        return image();
      } finally {
        dispose();
      }
    };
    expect(maxDiff(afterBelow('onChange'), afterBelow('always'))).toBe(0);
  });
});
