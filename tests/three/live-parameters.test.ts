import { compareImages, createHeadlessRenderer, type HeadlessRenderer } from '@shoal/testkit';
import { createLakeScene } from '@shoal/three';
import { terrainHeight, type TerrainParameters } from '@shoal/reference';

let kit: HeadlessRenderer;
beforeAll(() => {
  kit = createHeadlessRenderer({ width: 128, height: 128 });
});
afterAll(() => kit.dispose());

describe('one number changes the look, live (uniforms, no recompilation)', () => {
  it.each([
    ['terrain seed', (lake: ReturnType<typeof createLakeScene>) => (lake.terrain.material.uniforms.seed.value = 2)],
    ['terrain noise strength', (lake: ReturnType<typeof createLakeScene>) => (lake.terrain.material.uniforms.noiseStrength.value = 1.4)],
    // (the distortion fades with the ripples where a pixel cannot resolve them: a strong one shows at 128²)
    ['ripple strength', (lake: ReturnType<typeof createLakeScene>) => (lake.water.material.uniforms.rippleStrength.value = 0.1)],
    ['ripple scale', (lake: ReturnType<typeof createLakeScene>) => (lake.water.material.uniforms.rippleScale.value = 1.2)],
    ['water colour', (lake: ReturnType<typeof createLakeScene>) => lake.water.material.uniforms.waterColor.value.set(0x802020)],
  ])('%s', (name, change) => {
    // the terrain shows whole in the default view; ripples in the grazing one, over near water whose
    // ripples span many pixels (far ripples fade out by design); the water's own colour where little
    // is reflected: looking down
    const view = name.startsWith('terrain') ? 'default' : name === 'water colour' ? 'topDown' : 'grazing';
    const lake = createLakeScene({ time: 1, view });
    kit.renderer.render(lake.scene, lake.camera);
    const before = kit.readPixels();
    const programs = kit.renderer.info.programs!.length;
    change(lake);
    kit.renderer.render(lake.scene, lake.camera);
    const after = kit.readPixels();
    expect(kit.renderer.info.programs!.length).toBe(programs);
    expect(compareImages(before, after, { threshold: 0.05 }).ratio).toBeGreaterThan(0.01);
    lake.dispose();
  });

  it('the water clock animates the ripples', () => {
    const lake = createLakeScene({ time: 1, view: 'grazing' });
    kit.renderer.render(lake.scene, lake.camera);
    const before = kit.readPixels();
    lake.water.update(0.5);
    kit.renderer.render(lake.scene, lake.camera);
    expect(compareImages(before, kit.readPixels(), { threshold: 0.05 }).mismatched).toBeGreaterThan(50);
    lake.dispose();
  });
});

describe('terrain bounds', () => {
  it('cover every displaced height, so culling and pass skipping see the real terrain', () => {

    const lake = createLakeScene({ preset: 'rugged' });
    const box = lake.terrain.geometry.boundingBox!;
    const u = lake.terrain.material.uniforms;
    // h = base + A(1 + s·n)·G with |n| ≤ 1, G ∈ [0, 1]: rugged has A = −8, s = 1.4, so the
    // amplitude spans [−19.2, 3.2] — the noise can lift a valley above its rim
    expect(u.amplitude.value).toBe(-8);
    expect(u.noiseStrength.value).toBe(1.4);
    expect(box.min.y).toBeCloseTo(u.base.value - 19.2, 9);
    expect(box.max.y).toBeCloseTo(u.base.value + 3.2, 9);
    // and the float64 height of the same parameters, sampled every unit, stays inside them
    const t: TerrainParameters = {
      center: u.center.value.toArray(),
      sigma: u.sigma.value.toArray(),
      amplitude: u.amplitude.value,
      base: u.base.value,
      noiseStrength: u.noiseStrength.value,
      noiseScale: u.noiseScale.value,
      seed: u.seed.value,
    };
    let low = Infinity;
    let high = -Infinity;
    for (let x = -80; x <= 80; x++) {
      for (let z = -80; z <= 80; z++) {
        const h = terrainHeight(x, z, t);
        low = Math.min(low, h);
        high = Math.max(high, h);
      }
    }
    expect(low).toBeGreaterThanOrEqual(box.min.y);
    expect(high).toBeLessThanOrEqual(box.max.y);
    expect(high).toBeGreaterThan(u.base.value); // the case the old, too-tight bound missed
    lake.dispose();
  });
});
