// reflectionMethod 'screenSpace': the water's reflection found in the opaque pass's image by a
// ray march against its depth (water/screen-space-reflection.glsl), with no second drawing of the
// scene. Checked against the mirror law and the planar pass where the reflected object is on
// screen, for what it cannot see (off screen: the sky), and for the frames it leaves to the
// planar pass.
import * as THREE from 'three';
import { createHeadlessRenderer, type HeadlessRenderer, type RGBA8Image } from '@shoal/testkit';
import { OpaqueCopy, WaterSystem, type WaterSystemOptions } from '@shoal/three';
import { maxDiff } from '../helpers/images';

const W = 128;
const H = 96;
let kit: HeadlessRenderer;
beforeAll(() => {
  kit = createHeadlessRenderer({ width: W, height: H });
});
afterAll(() => {
  view.dispose();
  kit.dispose();
});

const BACKGROUND = new THREE.Color(0.5, 0.6, 0.8);
const FLAT = { rippleStrength: 0, normalStrength: 0 };
// A target of the view's size, as a post-processing chain draws into (headless-gl's emulated
// canvas cannot blit its depth: there the water uses its planar pass, tested below).
const view = new THREE.WebGLRenderTarget(W, H, { depthBuffer: true });

function lookingAt(from: [number, number, number], at: [number, number, number]): THREE.PerspectiveCamera {
  const camera = new THREE.PerspectiveCamera(50, W / H, 0.1, 200);
  camera.position.set(...from);
  camera.lookAt(...at);
  camera.updateMatrixWorld();
  return camera;
}

/** An unlit box (the mirror shows its colour, whatever the light) centred at (x, y, z). */
function box(x: number, y: number, z: number, size = 3, color = 0xd02020): THREE.Mesh<THREE.BoxGeometry, THREE.MeshBasicMaterial> {
  const mesh = new THREE.Mesh(new THREE.BoxGeometry(size, size, size), new THREE.MeshBasicMaterial({ color }));
  mesh.position.set(x, y, z);
  mesh.updateMatrixWorld();
  return mesh;
}

interface Frame {
  image: RGBA8Image;
  frame: WaterSystem['lastFrame'];
  /** Draws of the objects (the main view's, and the mirror's if it drew them). */
  draws: number;
}

interface RenderOptions {
  target?: THREE.WebGLRenderTarget | null;
  renderer?: HeadlessRenderer;
  setup?: (water: WaterSystem, scene: THREE.Scene) => void;
  /** Frames to draw; the last is returned. */
  frames?: number;
}

/** Renders the water and the objects; the objects stay (the caller disposes them). */
function render(options: WaterSystemOptions, camera: THREE.Camera, objects: THREE.Mesh[], how: RenderOptions = {}): Frame {
  const on = how.renderer ?? kit;
  const target = how.target === undefined ? view : how.target;
  const water = new WaterSystem({ size: 60, ...options });
  const scene = new THREE.Scene();
  scene.background = BACKGROUND;
  scene.add(water, ...objects);
  how.setup?.(water, scene);
  let draws = 0;
  for (const o of objects) o.onBeforeRender = () => void draws++;
  for (let k = 0; k < (how.frames ?? 1); k++) {
    draws = 0;
    on.renderer.setRenderTarget(target);
    on.renderer.render(scene, camera);
    on.renderer.setRenderTarget(null);
  }
  const frame = { ...water.lastFrame };
  const image = on.readPixels(target);
  for (const o of objects) o.onBeforeRender = () => {};
  water.dispose();
  return { image, frame, draws };
}

const at = (image: RGBA8Image, x: number, y: number, c: number): number => image.data[(y * image.width + x) * 4 + c]!;

/** Pixels (index y·W + x) where a and b differ by more than `threshold` in some channel. */
function differing(a: RGBA8Image, b: RGBA8Image, threshold: number): number[] {
  const out: number[] = [];
  for (let p = 0; p < a.width * a.height; p++) {
    for (let c = 0; c < 3; c++) {
      if (Math.abs(a.data[p * 4 + c]! - b.data[p * 4 + c]!) > threshold) {
        out.push(p);
        break;
      }
    }
  }
  return out;
}

/** Mean and 95th percentile of the largest channel difference over the given pixels, 0–255. */
function diffOver(a: RGBA8Image, b: RGBA8Image, pixels: number[]): { mean: number; p95: number } {
  const d = pixels.map((p) => Math.max(...[0, 1, 2].map((c) => Math.abs(a.data[p * 4 + c]! - b.data[p * 4 + c]!)))).sort((x, y) => x - y);
  return { mean: d.reduce((s, v) => s + v, 0) / d.length, p95: d[Math.floor(0.95 * (d.length - 1))]! };
}

/** The pixels of a region whose four neighbours are in it too (the region less its outline). */
function interior(region: number[]): number[] {
  const set = new Set(region);
  return region.filter((p) => set.has(p - 1) && set.has(p + 1) && set.has(p - W) && set.has(p + W));
}

/** Screen pixel (x, y from the top) of a world point. */
function pixelOf(camera: THREE.Camera, point: THREE.Vector3): { x: number; y: number } {
  const ndc = point.clone().project(camera);
  return { x: (ndc.x * 0.5 + 0.5) * W, y: (0.5 - ndc.y * 0.5) * H };
}

/** Whether the red box's reflection shows at (x, y): redder than the sky alone there (the Fresnel share is small). */
const reddened = (image: RGBA8Image, sky: RGBA8Image, x: number, y: number): boolean => at(image, x, y, 0) - at(image, x, y, 2) > at(sky, x, y, 0) - at(sky, x, y, 2) + 12;

describe("reflectionMethod 'screenSpace'", () => {
  const camera = lookingAt([0, 3, 14], [0, 0.5, -4]);
  const standing = box(0, 2, -8); // spans y 0.5–3.5, z −9.5 to −6.5: above the water
  afterAll(() => {
    standing.geometry.dispose();
    standing.material.dispose();
  });
  // the reflection as the mirror camera draws it with nothing to reflect: the sky alone
  const withoutObjects = (water: WaterSystem) => water.reflectionLayers.disableAll();

  it('draws the scene once (no mirror pass) and finds, on flat water, what the planar pass draws', () => {
    // the planar pass at the view's resolution, as the screen-space one sees it
    const planar = render({ ...FLAT, resolutionScale: 1 }, camera, [standing]);
    const screen = render({ ...FLAT, reflectionMethod: 'screenSpace' }, camera, [standing]);
    const sky = render({ ...FLAT, resolutionScale: 1 }, camera, [standing], { setup: withoutObjects });
    expect(planar.frame).toMatchObject({ reflection: true, reflectionDrawn: true, screenSpaceReflection: false });
    expect(planar.draws).toBe(2);
    expect(screen.frame).toMatchObject({ reflection: true, reflectionDrawn: false, reflectionDrawCalls: 0, reflectionTexels: 0, screenSpaceReflection: true });
    expect(screen.draws).toBe(1);
    // the box's reflection: where the planar image differs from the sky alone
    const mirrored = differing(planar.image, sky.image, 24);
    expect(mirrored.length).toBeGreaterThan(150);
    // The mirror shows the box's underside, which the view does not see: there (the rows between
    // the mirrored far and near bottom edges) the march can only miss or find the front face.
    const underside = pixelOf(camera, new THREE.Vector3(0, -0.5, -6.5)).y + 1;
    const seen = mirrored.filter((p) => Math.floor(p / W) > underside);
    expect(seen.length).toBeGreaterThan(150);
    const missed = diffOver(sky.image, planar.image, seen);
    expect(missed.mean).toBeGreaterThan(40);
    // Inside the reflection, the same colour; on its outline the march, testing depth at pixel
    // centres, may take a ray that passes less than a pixel beside the box for a hit.
    const inside = interior(seen);
    expect(inside.length).toBeGreaterThan(100);
    const found = diffOver(screen.image, planar.image, inside);
    expect(found.mean).toBeLessThan(1);
    expect(found.p95).toBeLessThanOrEqual(3);
    expect(diffOver(screen.image, planar.image, seen).mean).toBeLessThan(4);
    // and elsewhere the same image
    const rest = [...Array(W * H).keys()].filter((p) => !mirrored.includes(p));
    expect(diffOver(screen.image, planar.image, rest).mean).toBeLessThan(0.5);
  });

  it('puts the reflection where the mirror law does: the mirrored box ends on screen where its mirrored near top edge projects', () => {
    const screen = render({ ...FLAT, reflectionMethod: 'screenSpace' }, camera, [standing]);
    const sky = render(FLAT, camera, [standing], { setup: withoutObjects });
    const x = Math.round(pixelOf(camera, new THREE.Vector3(0, 0, -8)).x);
    // the mirror image of the box's near top edge (y 3.5 → −3.5, z −6.5) is its lowest point on screen
    const predicted = pixelOf(camera, new THREE.Vector3(0, -3.5, -6.5)).y;
    const waterline = Math.ceil(pixelOf(camera, new THREE.Vector3(0, 0, -6.5)).y);
    let lowest = -1;
    for (let y = waterline; y < H; y++) if (reddened(screen.image, sky.image, x, y)) lowest = y;
    expect(lowest).toBeGreaterThan(waterline);
    expect(Math.abs(lowest + 0.5 - predicted)).toBeLessThanOrEqual(1.5);
    // and sideways: across a row of the mirrored front face, its mirrored side edges (x ±1.5)
    const row = Math.round(pixelOf(camera, new THREE.Vector3(0, -2, -6.5)).y);
    const left = pixelOf(camera, new THREE.Vector3(-1.5, -2, -6.5)).x;
    const right = pixelOf(camera, new THREE.Vector3(1.5, -2, -6.5)).x;
    const columns = [...Array(W).keys()].filter((x) => reddened(screen.image, sky.image, x, row));
    expect(Math.abs(columns[0]! + 0.5 - left)).toBeLessThanOrEqual(1.5);
    expect(Math.abs(columns[columns.length - 1]! + 0.5 - right)).toBeLessThanOrEqual(1.5);
  });

  it('with ripples (at the default half-resolution planar target), stays within a few steps of the planar pass inside the reflection', () => {
    const planar = render({}, camera, [standing]);
    const screen = render({ reflectionMethod: 'screenSpace' }, camera, [standing]);
    const sky = render({}, camera, [standing], { setup: withoutObjects });
    const underside = pixelOf(camera, new THREE.Vector3(0, -0.5, -6.5)).y + 1;
    const inside = interior(differing(planar.image, sky.image, 24).filter((p) => Math.floor(p / W) > underside));
    expect(inside.length).toBeGreaterThan(80);
    const found = diffOver(screen.image, planar.image, inside);
    expect(diffOver(sky.image, planar.image, inside).mean).toBeGreaterThan(40);
    expect(found.mean).toBeLessThan(3);
    expect(found.p95).toBeLessThanOrEqual(3);
  });

  it('into an sRGB-encoded target (the copy is an sRGB texture): the same reflection as the planar pass, the same refraction as on the canvas', () => {
    const encoded = new THREE.WebGLRenderTarget(W, H, { depthBuffer: true });
    encoded.texture.colorSpace = THREE.SRGBColorSpace;
    const planar = render({ ...FLAT, resolutionScale: 1 }, camera, [standing], { target: encoded });
    const screen = render({ ...FLAT, reflectionMethod: 'screenSpace' }, camera, [standing], { target: encoded });
    const sky = render({ ...FLAT, resolutionScale: 1 }, camera, [standing], { target: encoded, setup: withoutObjects });
    // and 'reuse' refracts the same copy: as on the canvas, whose copy the shader decodes itself
    // (over a lake bed: where nothing lies below, the copy holds the background)
    const sunk = box(4, -2, -4, 2, 0x2040e0);
    const bed = new THREE.Mesh(new THREE.PlaneGeometry(80, 80).rotateX(-Math.PI / 2), new THREE.MeshBasicMaterial({ color: 0x807050 }));
    bed.position.y = -4;
    bed.updateMatrixWorld();
    const reused = render(FLAT, camera, [sunk, bed], { target: encoded });
    const onCanvas = render(FLAT, camera, [sunk, bed], { target: null });
    expect(reused.frame.reusedOpaque).toBe(true);
    expect(onCanvas.frame.reusedOpaque).toBe(true);
    expect(maxDiff(reused.image, onCanvas.image)).toBeLessThanOrEqual(2);
    for (const mesh of [sunk, bed]) {
      mesh.geometry.dispose();
      (mesh.material as THREE.Material).dispose();
    }
    encoded.dispose();
    expect(screen.frame.screenSpaceReflection).toBe(true);
    const underside = pixelOf(camera, new THREE.Vector3(0, -0.5, -6.5)).y + 1;
    const inside = interior(differing(planar.image, sky.image, 24).filter((p) => Math.floor(p / W) > underside));
    expect(inside.length).toBeGreaterThan(100);
    expect(diffOver(screen.image, planar.image, inside).mean).toBeLessThan(1.5);
  });

  it('reflects the sky where the reflected object is off screen (the planar pass still shows it)', () => {
    // looking down at the water: the box stands above the top of the view, its reflection in it
    const down = lookingAt([0, 2, 14], [0, 0, 4]);
    // bright enough to show through the small Fresnel share of a steep reflection
    const high = box(0, 10, -10, 3);
    high.material.color.setScalar(8);
    expect(pixelOf(down, new THREE.Vector3(0, 8.5, -8.5)).y).toBeLessThan(0);
    const planar = render({}, down, [high]);
    const screen = render({ reflectionMethod: 'screenSpace' }, down, [high]);
    const sky = render({}, down, [high], { setup: withoutObjects });
    const mirrored = differing(planar.image, sky.image, 12);
    expect(mirrored.length).toBeGreaterThan(60);
    expect(diffOver(planar.image, sky.image, mirrored).mean).toBeGreaterThan(40);
    expect(screen.frame.screenSpaceReflection).toBe(true);
    expect(diffOver(screen.image, sky.image, mirrored).mean).toBeLessThan(2);
    high.geometry.dispose();
    high.material.dispose();
  });

  it('the first frame (which allocates the copy) draws what the next draws, and three keeps drawing into the right target', () => {
    const options: WaterSystemOptions = { reflectionMethod: 'screenSpace' };
    // a canvas unlike the view: a copy taken from the wrong framebuffer would show
    const clearCanvas = (): void => {
      kit.renderer.setRenderTarget(null);
      kit.renderer.setClearColor(0x000000);
      kit.renderer.clear();
    };
    clearCanvas();
    const first = render(options, camera, [standing], { frames: 1 });
    clearCanvas();
    const third = render(options, camera, [standing], { frames: 3 });
    expect(first.frame.screenSpaceReflection).toBe(true);
    expect(third.frame.screenSpaceReflection).toBe(true);
    expect(maxDiff(first.image, third.image)).toBe(0);
    // an object drawn after the water (a higher renderOrder) lands in the frame's target, not the canvas
    const late = box(-8, 2, -8, 2, 0x20d020);
    late.renderOrder = 2e6;
    clearCanvas();
    const drawn = render(options, camera, [standing, late]);
    const p = pixelOf(camera, late.position);
    expect(at(drawn.image, Math.round(p.x), Math.round(p.y), 1)).toBeGreaterThan(150);
    expect(at(kit.readPixels(), Math.round(p.x), Math.round(p.y), 1)).toBe(0);
    late.geometry.dispose();
    late.material.dispose();
  });

  describe('views, and what a steady frame costs', () => {
    /** Counts calls to some of the context's methods while `body` runs. */
    function counting<T>(names: string[], body: () => T): { result: T; calls: Record<string, number> } {
      const gl = kit.renderer.getContext() as unknown as Record<string, (...args: unknown[]) => unknown>;
      const calls: Record<string, number> = {};
      const originals = names.map((name) => gl[name]!);
      names.forEach((name, i) => {
        calls[name] = 0;
        gl[name] = (...args: unknown[]) => {
          calls[name]!++;
          return originals[i]!.apply(gl, args);
        };
      });
      try {
        return { result: body(), calls };
      } finally {
        names.forEach((name, i) => (gl[name] = originals[i]!));
      }
    }

    it('each view of a scissored, split target finds its own reflection, as that view drawn alone does', () => {
      const half = lookingAt([0, 3, 14], [0, 0.5, -4]);
      half.aspect = W / 2 / H;
      half.updateProjectionMatrix();
      const water = new WaterSystem({ size: 60, reflectionMethod: 'screenSpace' });
      const scene = new THREE.Scene();
      scene.background = BACKGROUND;
      scene.add(water, standing);
      const split = new THREE.WebGLRenderTarget(W, H, { depthBuffer: true });
      split.scissorTest = true;
      kit.renderer.setRenderTarget(split);
      kit.renderer.setClearColor(0x000000);
      kit.renderer.clear();
      // the left view looks elsewhere: its depth is not the right view's
      const other = lookingAt([10, 6, 10], [-8, 0, -12]);
      other.aspect = W / 2 / H;
      other.updateProjectionMatrix();
      for (const [x, eye] of [[0, other], [W / 2, half]] as const) {
        split.viewport.set(x, 0, W / 2, H);
        split.scissor.set(x, 0, W / 2, H);
        kit.renderer.setRenderTarget(split);
        kit.renderer.render(scene, eye);
        expect(water.lastFrame.screenSpaceReflection).toBe(true);
      }
      kit.renderer.setRenderTarget(null);
      const right = kit.readPixels(split, 'rgba8', { x: W / 2, y: 0, width: W / 2, height: H });
      const alone = new THREE.WebGLRenderTarget(W / 2, H, { depthBuffer: true });
      kit.renderer.setRenderTarget(alone);
      kit.renderer.render(scene, half);
      kit.renderer.setRenderTarget(null);
      expect(maxDiff(right, kit.readPixels(alone))).toBeLessThanOrEqual(1);
      scene.remove(standing);
      water.dispose();
      split.dispose();
      alone.dispose();
    });

    it('a steady frame stalls on no query and allocates nothing: one blit a view where depth can be had, none where it cannot', () => {
      const water = new WaterSystem({ size: 60, reflectionMethod: 'screenSpace' });
      const scene = new THREE.Scene();
      scene.background = BACKGROUND;
      scene.add(water, standing);
      const frame = (target: THREE.WebGLRenderTarget | null) => {
        kit.renderer.setRenderTarget(target);
        kit.renderer.render(scene, camera);
        kit.renderer.setRenderTarget(null);
      };
      const watched = ['getError', 'getFramebufferAttachmentParameter', 'blitFramebuffer', 'createTexture', 'createFramebuffer'];
      for (const target of [view, null]) {
        frame(target); // the first frame learns the framebuffer's layout (or that it has none to give)
        frame(target);
        const { calls } = counting(watched, () => frame(target));
        expect(water.lastFrame.screenSpaceReflection).toBe(target !== null);
        expect(calls).toEqual({ getError: 0, getFramebufferAttachmentParameter: 0, blitFramebuffer: target ? 1 : 0, createTexture: 0, createFramebuffer: 0 });
      }
      scene.remove(standing);
      water.dispose();
    });

    it('allocating the copy, and a frame, leave the canvas viewport and scissor as setViewport and setScissor made them (pixel ratio 1.5)', () => {
      const ratioKit = createHeadlessRenderer({ width: 64, height: 64 });
      try {
        const r = ratioKit.renderer;
        r.setPixelRatio(1.5);
        r.setSize(42, 42, false);
        r.setViewport(1, 1, 41, 41);
        r.setScissor(1, 1, 41, 41);
        r.setScissorTest(true);
        const gl = r.getContext();
        const state = () => ({ viewport: Array.from(gl.getParameter(gl.VIEWPORT) as Int32Array), scissor: Array.from(gl.getParameter(gl.SCISSOR_BOX) as Int32Array), current: r.getCurrentViewport(new THREE.Vector4()).toArray() });
        const before = state();
        // the copy alone: it allocates its target (three binds it to set it up) and tries the canvas's depth
        const copy = new OpaqueCopy();
        copy.copyWithDepth(r, null);
        expect(state()).toEqual(before);
        copy.dispose();
        // a whole frame (here the planar pass follows: headless-gl's canvas has no depth to give)
        const water = new WaterSystem({ size: 60, reflectionMethod: 'screenSpace' });
        const scene = new THREE.Scene();
        scene.background = BACKGROUND;
        scene.add(water, standing);
        r.render(scene, camera);
        expect(water.lastFrame.reflectionDrawn).toBe(true);
        expect(state()).toEqual(before);
        scene.remove(standing);
        water.dispose();
      } finally {
        ratioKit.dispose();
      }
    });
  });

  describe('frames it cannot serve use the planar pass', () => {
    const planarAlso = (frame: Frame): void => expect(frame.frame).toMatchObject({ reflection: true, reflectionDrawn: true, screenSpaceReflection: false });

    it("headless-gl's canvas (its emulated default framebuffer refuses a depth blit): the same image as 'planar'", () => {
      const screen = render({ reflectionMethod: 'screenSpace' }, camera, [standing], { target: null });
      const planar = render({}, camera, [standing], { target: null });
      planarAlso(screen);
      expect(maxDiff(screen.image, planar.image)).toBe(0);
    });

    it('the camera below the water, a multisampled target, a background the shader cannot draw', () => {
      const under = lookingAt([0, -2, 14], [0, -0.5, -4]);
      const sunk = box(0, -3, -8);
      planarAlso(render({ reflectionMethod: 'screenSpace' }, under, [sunk]));
      sunk.geometry.dispose();
      sunk.material.dispose();
      const multisampled = new THREE.WebGLRenderTarget(W, H, { samples: 4 });
      planarAlso(render({ reflectionMethod: 'screenSpace' }, camera, [standing], { target: multisampled }));
      multisampled.dispose();
      const picture = new THREE.DataTexture(new Uint8Array([90, 120, 200, 255]), 1, 1);
      picture.needsUpdate = true;
      planarAlso(render({ reflectionMethod: 'screenSpace' }, camera, [standing], { setup: (_w, scene) => void (scene.background = picture) }));
      picture.dispose();
    });

    it('a logarithmic depth buffer', () => {
      const logKit = createHeadlessRenderer({ width: W, height: H, renderer: { logarithmicDepthBuffer: true } });
      try {
        planarAlso(render({ reflectionMethod: 'screenSpace' }, camera, [standing], { renderer: logKit }));
      } finally {
        logKit.dispose();
      }
    });
  });

  it('is a live property; bad values are refused with the option named', () => {
    const water = new WaterSystem({ reflectionMethod: 'screenSpace' });
    expect(water.reflectionMethod).toBe('screenSpace');
    expect(water.material.defines.SHOAL_SCREEN_SPACE_REFLECTION).toBe('');
    water.reflectionMethod = 'planar';
    expect(water.material.defines.SHOAL_SCREEN_SPACE_REFLECTION).toBeUndefined();
    expect(() => (water.reflectionMethod = 'ssr' as never)).toThrow(/reflectionMethod.*'planar'.*'screenSpace'/);
    expect(water.reflectionMethod).toBe('planar');
    expect(() => new WaterSystem({ reflectionMethod: 'mirror' as never })).toThrow(/reflectionMethod/);
    water.dispose();
  });

  it('frees its copy and the unused mirror target: textures back to the count before the water', () => {
    const before = kit.renderer.info.memory.textures;
    const water = new WaterSystem({ size: 60, reflectionMethod: 'screenSpace' });
    const scene = new THREE.Scene();
    scene.background = BACKGROUND;
    scene.add(water, standing);
    kit.renderer.setRenderTarget(view);
    kit.renderer.render(scene, camera); // the screen-space reflection first …
    water.reflectionMethod = 'planar';
    kit.renderer.render(scene, camera);
    water.reflectionMethod = 'screenSpace';
    kit.renderer.render(scene, camera); // … then the screen again: the mirror's target is freed
    kit.renderer.setRenderTarget(null);
    expect(water.lastFrame.screenSpaceReflection).toBe(true);
    // the copy's colour and depth textures, nothing of the mirror's
    expect(kit.renderer.info.memory.textures).toBe(before + 2);
    water.dispose();
    expect(kit.renderer.info.memory.textures).toBe(before);
  });
});
