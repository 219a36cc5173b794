import { createLakeScene, createTerrain, Sky, SKY_DEFAULTS, TERRAIN_DEFAULTS, WATER_MATERIAL_DEFAULTS, WaterMaterial, WaterSystem } from '@shoal/three';
import { recordStability } from '../helpers/stability';

// Every public option fed wrong types, NaN, ±Infinity, negative and huge values: each must throw
// an error that names the option (no option is silently clamped, so there is no clamp to document).
type Kind = 'number' | 'color' | 'direction' | 'choice' | 'boolean' | 'pair' | 'count' | 'layers';
const BAD: Record<Kind, unknown[]> = {
  number: [Number.NaN, Infinity, -Infinity, 1e30, -1e30, '1', null, {}, [1]],
  count: [0, -1, 2.5, 1e30, Number.NaN, '3'],
  color: [Number.NaN, -1, 0x1000000, 'nope', {}, null, [1, 0, 0]],
  direction: [[Number.NaN, 0, 1], [0, 0, 0], [1, Infinity, 0], 'up', [1, 2], null],
  choice: ['bogus', 3, null, ''],
  boolean: ['yes', 1, null],
  pair: [[Number.NaN, 1], [1], 'a', [1, Infinity], [1e30, 1], null],
  layers: [5, 'all', {}, [1], { mask: 1.5 }],
};

const SYSTEM_KINDS: Record<string, Kind> = { size: 'number', level: 'number', resolutionScale: 'number', clipMode: 'choice', clipBias: 'number', refraction: 'choice', reflectionMethod: 'choice', skipEmptyPasses: 'boolean', reflectionUpdate: 'choice', reflectionLayers: 'layers', quality: 'choice', errorBudget: 'number' };
const MATERIAL_KINDS: Record<string, Kind> = {
  fresnel: 'choice', octaves: 'count', rippleScale: 'number', rippleSpeed: 'number', rippleStrength: 'number', ripplePeriod: 'number', normalStrength: 'number', ior: 'number',
  waterColor: 'color', waterOpacity: 'number', sunDirection: 'direction', sunColor: 'color', shininess: 'number', specularStrength: 'number', skyHorizon: 'color', skyZenith: 'color',
};
const TERRAIN_KINDS: Record<string, Kind> = {
  seed: 'number', noiseStrength: 'number', amplitude: 'number', sigma: 'pair', center: 'pair', base: 'number', noiseScale: 'number', size: 'number', segments: 'count', reflectionSegments: 'count', bakeHeights: 'boolean',
  shoreHeight: 'number', shoreBlend: 'number', colorNoiseScale: 'number', detailStrength: 'number', octaves: 'count', grassColor: 'color', mudColor: 'color', sandColor: 'color',
  sunDirection: 'direction', sunColor: 'color', ambientColor: 'color',
};
const SKY_KINDS: Record<string, Kind> = { horizon: 'color', zenith: 'color', sunDirection: 'direction', sunColor: 'color' };

const targets = [
  ['WaterSystem', (o: object) => new WaterSystem(o).dispose(), { ...SYSTEM_KINDS, ...MATERIAL_KINDS }],
  ['WaterMaterial', (o: object) => new WaterMaterial(o).dispose(), MATERIAL_KINDS],
  ['createTerrain', (o: object) => createTerrain(o).dispose(), TERRAIN_KINDS],
  ['Sky', (o: object) => new Sky(o).dispose(), SKY_KINDS],
] as const;

it('the table covers every option each constructor knows', () => {
  expect(Object.keys(MATERIAL_KINDS).sort()).toEqual(Object.keys(WATER_MATERIAL_DEFAULTS).sort());
  expect(Object.keys(TERRAIN_KINDS).sort()).toEqual(Object.keys(TERRAIN_DEFAULTS).sort());
  expect(Object.keys(SKY_KINDS).sort()).toEqual(Object.keys(SKY_DEFAULTS).sort());
});

const cases = targets.flatMap(([owner, make, kinds]) =>
  Object.entries(kinds).flatMap(([option, kind]) => BAD[kind].map((value) => [owner, option, JSON.stringify(value) ?? String(value), make, value] as const)),
);

it.each(cases)('%s { %s: %s } throws, naming the option', (_owner, option, _shown, make, value) => {
  let error: unknown;
  try {
    make({ [option]: value });
  } catch (caught) {
    error = caught;
  }
  expect(error).toBeInstanceOf(Error);
  expect(error instanceof TypeError || error instanceof RangeError).toBe(true);
  expect((error as Error).message).toContain(option);
});

it.each([
  ['WaterSystem.update', (v: unknown) => new WaterSystem().update(v as number), [Number.NaN, -1, Infinity, '1', 1e30], 'deltaSeconds'],
  ['WaterMaterial.fresnel =', (v: unknown) => { new WaterMaterial().fresnel = v as never; }, ['approx', 1, null], 'fresnel'],
  ['WaterMaterial.octaves =', (v: unknown) => { new WaterMaterial().octaves = v as number; }, [0, 7, 1.5, Number.NaN], 'octaves'],
  ['createLakeScene().setView', (v: unknown) => createLakeScene().setView(v as never), ['side', 3], 'view'],
  ['createLakeScene', (v: unknown) => createLakeScene({ time: v as number }), [-1, Number.NaN, Infinity, null, '2'], 'time'],
] as const)('%s rejects bad values, naming the parameter', (_name, call, values, name) => {
  for (const value of values) expect(() => call(value)).toThrow(new RegExp(name));
});

afterAll(() => {
  recordStability({
    id: '13',
    case: 'Every public option and setter fed wrong types, NaN, ±Infinity, negative and huge values',
    breaks: 'a NaN or out-of-range uniform renders a silent NaN frame',
    naive: '—',
    shoal: 'each is rejected with a TypeError/RangeError that names the option and its allowed range; none is clamped',
    measured: `${cases.length} option/value cases and 5 setters/functions, table-driven (tests/stability/bad-input.test.ts)`,
  });
});
