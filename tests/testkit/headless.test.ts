import { execFileSync } from 'node:child_process';
import * as THREE from 'three';
import { createHeadlessRenderer, HeadlessRenderer, NoDisplayError } from '@shoal/testkit';

describe('createHeadlessRenderer', () => {
  let kit: HeadlessRenderer;
  beforeAll(() => {
    kit = createHeadlessRenderer({ width: 32, height: 16 });
  });
  afterAll(() => kit.dispose());

  it('reports WebGL2 capabilities, float render targets included', () => {
    const caps = kit.capabilities();
    expect(caps.maxTextureSize).toBeGreaterThanOrEqual(4096);
    expect(caps.floatRenderTargets).toBe(true);
    expect(caps.halfFloatRenderTargets).toBe(true);
    expect(caps.extensions).toContain('EXT_color_buffer_float');
    expect(typeof caps.renderer).toBe('string');
  });

  // A scene whose top half is red and bottom half blue: reads must come back top-down.
  function halves(): { scene: THREE.Scene; dispose: () => void } {
    const scene = new THREE.Scene();
    const top = new THREE.Mesh(new THREE.PlaneGeometry(2, 1), new THREE.MeshBasicMaterial({ color: 0xff0000 }));
    top.position.y = 0.5;
    const bottom = new THREE.Mesh(new THREE.PlaneGeometry(2, 1), new THREE.MeshBasicMaterial({ color: 0x0000ff }));
    bottom.position.y = -0.5;
    scene.add(top, bottom);
    return {
      scene,
      dispose: () => {
        for (const mesh of [top, bottom]) {
          mesh.geometry.dispose();
          (mesh.material as THREE.Material).dispose();
        }
      },
    };
  }

  it('reads the canvas top-down as RGBA8, sized by the kit', () => {
    const { scene, dispose } = halves();
    kit.renderer.render(scene, new THREE.Camera());
    const image = kit.readPixels();
    expect(image.width).toBe(32);
    expect(image.height).toBe(16);
    expect(image.data.length).toBe(32 * 16 * 4);
    expect(Array.from(image.data.slice(0, 4))).toEqual([255, 0, 0, 255]);
    const last = (16 * 32 - 1) * 4;
    expect(Array.from(image.data.slice(last, last + 4))).toEqual([0, 0, 255, 255]);
    dispose();
  });

  it.each([
    ['8-bit', THREE.UnsignedByteType],
    ['half-float', THREE.HalfFloatType],
    ['float', THREE.FloatType],
  ] as const)('reads a %s render target top-down, as rgba8 and float32, and sub-rectangles', (_name, type) => {
    const { scene, dispose } = halves();
    const target = new THREE.WebGLRenderTarget(8, 6, { type });
    kit.renderer.setRenderTarget(target);
    kit.renderer.render(scene, new THREE.Camera());
    kit.renderer.setRenderTarget(null);
    const bytes = kit.readPixels(target);
    const floats = kit.readPixels(target, 'float32');
    expect(Array.from(bytes.data.slice(0, 4))).toEqual([255, 0, 0, 255]);
    expect(Array.from(floats.data.slice(-4))).toEqual([0, 0, 1, 1]);
    // the rect's y counts from the top, like the image
    const bottomRow = kit.readPixels(target, 'rgba8', { x: 2, y: 5, width: 3, height: 1 });
    expect(bottomRow.width).toBe(3);
    expect(Array.from(bottomRow.data.slice(0, 4))).toEqual([0, 0, 255, 255]);
    expect(() => kit.readPixels(target, 'rgba8', { x: 0, y: 0, width: 9 })).toThrow(/width must be an integer in \[1, 8\]/);
    expect(() => kit.readPixels(target, 'rgba8', { x: 8 })).toThrow(/x must be an integer in \[0, 7\]/);
    target.dispose();
    dispose();
  });

  it('refuses a target it cannot read, where three would leave the buffer at zeros', () => {
    // a format other than RGBA (three logs and reads nothing)
    const rgb = new THREE.WebGLRenderTarget(4, 4, { type: THREE.FloatType, format: THREE.RGBFormat });
    expect(() => kit.readPixels(rgb, 'float32')).toThrow(`readPixels: render targets of texture format ${THREE.RGBFormat} are not supported (use RGBAFormat)`);
    rgb.dispose();
    // one never drawn to (three has no framebuffer for it)
    const fresh = new THREE.WebGLRenderTarget(4, 4);
    expect(() => kit.readPixels(fresh)).toThrow(/never drawn to/);
    fresh.dispose();
    // one whose framebuffer is incomplete: a second attachment RGB32F, not colour-renderable in WebGL2
    const incomplete = new THREE.WebGLRenderTarget(4, 4, { type: THREE.FloatType, count: 2 });
    incomplete.textures[1]!.format = THREE.RGBFormat;
    kit.renderer.setRenderTarget(incomplete);
    kit.renderer.render(new THREE.Scene(), new THREE.Camera());
    kit.renderer.setRenderTarget(null);
    expect(() => kit.readPixels(incomplete, 'float32')).toThrow(/framebuffer is incomplete \(status 0x8cd6\)/);
    incomplete.dispose();
  });

  it('follows setSize with the drawing buffer', () => {
    const other = createHeadlessRenderer({ width: 4, height: 4 });
    other.setSize(20, 10);
    expect(other.readPixels().data.length).toBe(20 * 10 * 4);
    expect(() => other.setSize(0, 10)).toThrow(RangeError);
    other.dispose();
    expect(() => other.readPixels()).toThrow(/after dispose/);
    expect(() => other.dispose()).not.toThrow();
  });

  it.each([
    [{ width: 0, height: 4 }, /width must be an integer in \[1, 16384\], got 0/],
    [{ width: 4, height: -2 }, /height must be an integer in \[1, 16384\], got -2/],
    [{ width: 4.5, height: 4 }, /width must be an integer/],
    [{ width: Number.NaN, height: 4 }, /width must be an integer.*got NaN/],
    [{ width: 20000, height: 4 }, /width must be an integer in \[1, 16384\], got 20000/],
    [{ width: '8', height: 4 }, /width must be an integer/],
  ])('rejects bad sizes with a RangeError naming the parameter (%o)', (options, message) => {
    expect(() => createHeadlessRenderer(options as never)).toThrow(RangeError);
    expect(() => createHeadlessRenderer(options as never)).toThrow(message);
  });

  it('rejects a missing options object with a TypeError', () => {
    expect(() => createHeadlessRenderer(undefined as never)).toThrow(TypeError);
  });
});

describe('without an X display', () => {
  it('throws NoDisplayError that says how to run, not a null dereference', () => {
    const script = `
      import('${process.cwd()}/packages/testkit/dist/index.js').then(({ createHeadlessRenderer }) => {
        try { createHeadlessRenderer({ width: 4, height: 4 }); console.log('created'); }
        catch (error) { console.log(error.name + ': ' + error.message); }
      });`;
    const env = { ...process.env };
    delete env.DISPLAY;
    const output = execFileSync(process.execPath, ['-e', script], { env, encoding: 'utf8' });
    expect(output).toContain('NoDisplayError');
    expect(output).toContain('xvfb-run -a');
    expect(new NoDisplayError('x').message).toContain('apt-get install xvfb');
  });
});
