import { createLakeScene, createTerrain, Sky, WaterMaterial, WaterSystem } from '@shoal/three';

// Every public constructor rejects bad input with an error that names the option and its range.
type Case = [string, () => unknown, ErrorConstructor, RegExp];
const cases: Case[] = [
  ['WaterSystem size 0', () => new WaterSystem({ size: 0 }), RangeError, /WaterSystem: size must be a finite number in \(0, 10000000\], got 0/],
  ['WaterSystem size -5', () => new WaterSystem({ size: -5 }), RangeError, /size must be .* got -5/],
  ['WaterSystem size NaN', () => new WaterSystem({ size: Number.NaN }), RangeError, /size must be .* got NaN/],
  ['WaterSystem size "200"', () => new WaterSystem({ size: '200' as never }), TypeError, /size must be a finite number .* got string 200/],
  ['WaterSystem level Infinity', () => new WaterSystem({ level: Infinity }), RangeError, /level must be/],
  ['WaterSystem resolutionScale 0', () => new WaterSystem({ resolutionScale: 0 }), RangeError, /resolutionScale must be a finite number in \(0, 1\], got 0/],
  ['WaterSystem resolutionScale 1.5', () => new WaterSystem({ resolutionScale: 1.5 }), RangeError, /resolutionScale must be a finite number in \(0, 1\], got 1.5/],
  ['WaterSystem clipMode', () => new WaterSystem({ clipMode: 'stencil' as never }), RangeError, /clipMode must be one of 'oblique', 'clipPlane', got "stencil"/],
  ['WaterSystem refraction', () => new WaterSystem({ refraction: 2 as never }), TypeError, /refraction must be one of 'separate', 'reuse'/],
  ['WaterSystem clipBias', () => new WaterSystem({ clipBias: -0.1 }), RangeError, /clipBias must be a finite number in \[0, 1000\]/],
  // the setters check as the options do (they used to take any value)
  ['WaterSystem clipBias setter', () => { new WaterSystem().clipBias = Number.NaN; }, RangeError, /clipBias must be a finite number in \[0, 1000\], got NaN/],
  ['WaterSystem clipMode setter', () => { new WaterSystem().clipMode = 'plane' as never; }, RangeError, /clipMode must be one of 'oblique', 'clipPlane'/],
  ['WaterSystem skipEmptyPasses', () => new WaterSystem({ skipEmptyPasses: 'yes' as never }), TypeError, /skipEmptyPasses must be a boolean/],
  ['WaterSystem unknown option', () => new WaterSystem({ sizee: 3 } as never), TypeError, /unknown option 'sizee'/],
  ['WaterSystem options null', () => new WaterSystem(null as never), TypeError, /options must be an object, got null/],
  ['WaterSystem fresnel', () => new WaterSystem({ fresnel: 'approx' as never }), RangeError, /WaterMaterial: fresnel must be one of 'exact', 'schlick'/],
  ['WaterMaterial octaves 0', () => new WaterMaterial({ octaves: 0 }), RangeError, /octaves must be an integer in \[1, 6\], got 0/],
  ['WaterMaterial octaves 2.5', () => new WaterMaterial({ octaves: 2.5 }), RangeError, /octaves must be an integer/],
  ['WaterMaterial rippleStrength', () => new WaterMaterial({ rippleStrength: 0.5 }), RangeError, /rippleStrength must be a finite number in \[0, 0.2\], got 0.5/],
  ['WaterMaterial ior', () => new WaterMaterial({ ior: 0.5 }), RangeError, /ior must be a finite number in \[1, 3\]/],
  ['WaterMaterial waterColor', () => new WaterMaterial({ waterColor: 'blurple' }), RangeError, /waterColor must be a CSS colour/],
  ['WaterMaterial waterColor number', () => new WaterMaterial({ waterColor: 0x1000000 }), RangeError, /waterColor must be a colour \(0x000000–0xffffff/],
  ['WaterMaterial sunDirection zero', () => new WaterMaterial({ sunDirection: [0, 0, 0] }), RangeError, /sunDirection must be a non-zero direction/],
  ['WaterMaterial sunDirection NaN', () => new WaterMaterial({ sunDirection: [0, Number.NaN, 1] }), RangeError, /sunDirection\[1\] must be a finite number/],
  ['WaterMaterial shininess 0', () => new WaterMaterial({ shininess: 0 }), RangeError, /shininess must be a finite number in \(0, 10000\]/],
  ['createTerrain sigma 0', () => createTerrain({ sigma: [0, 20] }), RangeError, /createTerrain: sigma\[0\] must be a finite number in \[0.0001, 1000000\], got 0/],
  ['createTerrain sigma negative', () => createTerrain({ sigma: [20, -1] }), RangeError, /sigma\[1\] must be .* got -1/],
  ['createTerrain sigma shape', () => createTerrain({ sigma: 20 as never }), TypeError, /sigma must be a \[x, y\] pair or a THREE.Vector2/],
  ['createTerrain size 0', () => createTerrain({ size: 0 }), RangeError, /size must be a finite number in \(0, 1000000\]/],
  ['createTerrain segments 0', () => createTerrain({ segments: 0 }), RangeError, /segments must be an integer in \[1, 2048\], got 0/],
  ['createTerrain segments 10.5', () => createTerrain({ segments: 10.5 }), RangeError, /segments must be an integer/],
  ['createTerrain noiseStrength', () => createTerrain({ noiseStrength: -0.1 }), RangeError, /noiseStrength must be a finite number in \[0, 4\]/],
  ['createTerrain seed', () => createTerrain({ seed: Number.POSITIVE_INFINITY }), RangeError, /seed must be a finite number in \[-1000, 1000\], got Infinity/],
  ['createTerrain seed type', () => createTerrain({ seed: null as never }), TypeError, /seed must be a finite number .* got object null/],
  ['createTerrain amplitude', () => createTerrain({ amplitude: Number.NaN }), RangeError, /amplitude must be/],
  ['Sky horizon', () => new Sky({ horizon: {} as never }), TypeError, /Sky: horizon must be a colour/],
  ['createLakeScene preset', () => createLakeScene({ preset: 'stormy' as never }), RangeError, /preset must be one of 'calm', 'rugged'/],
  ['createLakeScene view', () => createLakeScene({ view: 'side' as never }), RangeError, /view must be one of 'default', 'grazing', 'topDown', 'underwater'/],
  ['createLakeScene aspect', () => createLakeScene({ aspect: 0 }), RangeError, /aspect must be a finite number in \(0, 100\]/],
];

it.each(cases)('%s', (_name, make, type, message) => {
  expect(make).toThrow(type);
  expect(make).toThrow(message);
});

it('accepts the documented forms of colours, directions and pairs', () => {
  expect(() => new WaterMaterial({ waterColor: '#224455', sunColor: 'white', skyZenith: 'rgb(10, 20, 30)', sunDirection: [1, 2, 3] }).dispose()).not.toThrow();
  const terrain = createTerrain({ sigma: [10, 12], center: [1, 2], segments: 4 });
  expect(terrain.material.uniforms.sigma.value.toArray()).toEqual([10, 12]);
  terrain.dispose();
});

it('the water surface is two triangles, and only the chosen Fresnel form is compiled in', () => {
  const water = new WaterSystem({ fresnel: 'exact' });
  expect(water.surface.geometry.index!.count).toBe(6);
  expect(water.material.defines).toHaveProperty('SHOAL_FRESNEL_EXACT');
  const schlick = new WaterMaterial({ fresnel: 'schlick' });
  expect(schlick.defines).not.toHaveProperty('SHOAL_FRESNEL_EXACT');
  water.dispose();
  schlick.dispose();
});

describe("quality: 'auto'", () => {
  it('picks the cheapest measured profile within the error budget, the most accurate when none is', async () => {
    const { chooseQualityProfile, QUALITY_PROFILES } = await import('@shoal/three');
    expect(QUALITY_PROFILES.length).toBeGreaterThan(0);
    const cheapest = QUALITY_PROFILES.reduce((a, b) => (b.ratio < a.ratio || (b.ratio === a.ratio && b.error < a.error) ? b : a));
    const accurate = QUALITY_PROFILES.reduce((a, b) => (b.error < a.error ? b : a));
    expect(chooseQualityProfile(100)).toBe(cheapest); // the largest budget: every profile is within it
    expect(chooseQualityProfile(0)).toBe(accurate);
    const profiles = [
      { name: 'fast', error: 0.3, ratio: 1.0, options: { resolutionScale: 0.25 } },
      { name: 'good', error: 0.1, ratio: 1.5, options: { resolutionScale: 1, fresnel: 'exact' as const } },
    ];
    expect(chooseQualityProfile(0.35, profiles).name).toBe('fast');
    expect(chooseQualityProfile(0.2, profiles).name).toBe('good');
    expect(chooseQualityProfile(0.05, profiles).name).toBe('good');
    // of two as cheap, the more accurate, whichever is listed first (a run's promotion can tie them)
    const tied = [{ ...profiles[0]!, name: 'tied, less accurate', error: 0.32 }, ...profiles];
    expect(chooseQualityProfile(0.35, tied).name).toBe('fast');
  });

  it("applies the profile's options, explicit options winning, and validates the budget", () => {
    const auto = new WaterSystem({ quality: 'auto', errorBudget: 0 });
    expect(auto.qualityProfile).not.toBeNull();
    const given = { quality: 'auto' as const, errorBudget: 0, resolutionScale: 0.125 };
    const explicit = new WaterSystem(given);
    expect(explicit.resolutionScale).toBe(0.125);
    expect(given).toEqual({ quality: 'auto', errorBudget: 0, resolutionScale: 0.125 }); // not modified
    expect(new WaterSystem().qualityProfile).toBeNull();
    expect(() => new WaterSystem({ quality: 'auto', errorBudget: 200 })).toThrow(/errorBudget must be a finite number in \[0, 100\], got 200/);
    expect(() => new WaterSystem({ quality: 'best' as never })).toThrow(/quality must be one of 'manual', 'auto'/);
    auto.dispose();
    explicit.dispose();
  });
});
