import GUI from 'lil-gui';
import { ACESFilmicToneMapping, AgXToneMapping, FogExp2, NeutralToneMapping, NoToneMapping, Vector3, type ToneMapping, type WebGLRenderer } from 'three';
import type { WebGPURenderer } from 'three/webgpu';
import { LAKE_PRESETS, TERRAIN_DEFAULTS, Terrain, WATER_MATERIAL_DEFAULTS, WaterMaterial, WaterSystem, type LakePreset, type LakeScene } from '@shoal/three';
import type { LakeScene as WebGPULakeScene } from '@shoal/three/webgpu';
import type { Sky as WebGPUSky, Terrain as WebGPUTerrain, WaterSystem as WebGPUWaterSystem } from '@shoal/three/webgpu';

/** The lake on either renderer: the same uniforms by the same names. */
export type DemoLake = LakeScene | WebGPULakeScene<WebGPUWaterSystem, WebGPUTerrain, WebGPUSky>;
export type DemoRenderer = WebGLRenderer | WebGPURenderer;

/** Sun placement for the panel, in degrees. */
export interface SunAngles {
  elevation: number;
  azimuth: number;
}

export function sunDirection({ elevation, azimuth }: SunAngles, target = new Vector3()): Vector3 {
  const e = (elevation * Math.PI) / 180;
  const a = (azimuth * Math.PI) / 180;
  return target.set(Math.cos(e) * Math.sin(a), Math.sin(e), -Math.cos(e) * Math.cos(a));
}

/**
 * The lil-gui panel. Controllers bind straight to the materials' uniforms (a uniform's `value` is
 * what the shader reads), so every change shows at the next frame without a recompile — except
 * the Fresnel form, a define, which recompiles once.
 */
const TONE_MAPPINGS: Record<string, ToneMapping> = { none: NoToneMapping, ACES: ACESFilmicToneMapping, AgX: AgXToneMapping, Neutral: NeutralToneMapping };

/**
 * Looks of water by what it absorbs (Beer–Lambert, per world unit and colour channel): clear water
 * loses red first, so the shallows stay bright and the deep turns blue-green; a murky pond loses
 * everything within a unit or two, to its own green-brown. The constant opacity gives way to the
 * law in both, and both meet the shore softly (shorelineWidth, in water depth), with foam.
 */
const WATER_LOOKS = {
  // (replaced by the lake's own starting values when the panel is made)
  default: { waterColor: `#${WATER_MATERIAL_DEFAULTS.waterColor.toString(16).padStart(6, '0')}`, waterOpacity: WATER_MATERIAL_DEFAULTS.waterOpacity, absorption: [0, 0, 0] as readonly number[], shorelineWidth: 0, shoreFoam: 0, caustics: 0 },
  'clear lake': { waterColor: '#0b3d4a', waterOpacity: 0, absorption: [0.45, 0.12, 0.07], shorelineWidth: 0.25, shoreFoam: 0.6, caustics: 1 },
  'murky pond': { waterColor: '#3b4522', waterOpacity: 0, absorption: [1.6, 1.3, 1.9], shorelineWidth: 0.1, shoreFoam: 0.3, caustics: 0.3 },
} as const;
type WaterLook = keyof typeof WATER_LOOKS;

export function createControls(lake: DemoLake, renderer: DemoRenderer): GUI {
  const gui = new GUI({ title: 'Shoal' });
  const terrain = lake.terrain.material.uniforms;
  const water = lake.water.material.uniforms;
  const refreshBounds = (): void => lake.terrain.updateBounds();

  const state = {
    preset: 'calm' as LakePreset,
    waterColor: `#${water.waterColor.value.getHexString()}`,
    sun: { elevation: 33, azimuth: 33 } as SunAngles,
  };

  gui.add(state, 'preset', ['calm', 'rugged']).name('preset').onChange((preset: LakePreset) => {
    const values = { ...TERRAIN_DEFAULTS, ...LAKE_PRESETS[preset] };
    terrain.seed.value = values.seed;
    terrain.noiseStrength.value = values.noiseStrength;
    terrain.amplitude.value = values.amplitude;
    terrain.sigma.value.fromArray(values.sigma as number[]);
    terrain.noiseScale.value = values.noiseScale;
    refreshBounds();
    gui.controllersRecursive().forEach((controller) => controller.updateDisplay());
  });

  const ground = gui.addFolder('Terrain');
  ground.add(terrain.seed, 'value', -100, 100, 1).name('seed');
  ground.add(terrain.noiseStrength, 'value', 0, 2, 0.01).name('noise strength').onChange(refreshBounds);
  ground.add(terrain.amplitude, 'value', -15, 5, 0.1).name('amplitude').onChange(refreshBounds);
  ground.add(terrain.sigma.value, 'x', 2, 60, 0.5).name('spread σx');
  ground.add(terrain.sigma.value, 'y', 2, 60, 0.5).name('spread σz');

  const ripples = gui.addFolder('Water');
  ripples.add(water.rippleScale, 'value', 0.02, 2, 0.01).name('ripple scale');
  ripples.add(water.rippleSpeed, 'value', 0, 3, 0.01).name('ripple speed');
  ripples.add(water.rippleStrength, 'value', 0, 0.06, 0.001).name('ripple strength');
  ripples.add(water.normalStrength, 'value', 0, 1, 0.01).name('normal strength');
  ripples.add(lake.water.material, 'fresnel', ['schlick', 'exact']).name('Fresnel');
  ripples.add(lake.water, 'resolutionScale', 0.125, 1, 0.125).name('target resolution');
  ripples.add(lake.water, 'refraction', ['separate', 'reuse']).name('refraction');
  ripples.addColor(state, 'waterColor').name('water colour').onChange((hex: string) => water.waterColor.value.set(hex));
  ripples.add(water.waterOpacity, 'value', 0, 1, 0.01).name('water opacity');
  // Beer–Lambert absorption, on either renderer's water
  const material = lake.water.material;
  const start = material.absorption;
  const waterLook = { water: 'default' as WaterLook, absorption: { r: start.x, g: start.y, b: start.z }, caustics: 0 };
  const absorb = (): void => {
    material.absorption = [waterLook.absorption.r, waterLook.absorption.g, waterLook.absorption.b];
  };
  ripples.add(waterLook.absorption, 'r', 0, 3, 0.01).name('absorption red').onChange(absorb);
  ripples.add(waterLook.absorption, 'g', 0, 3, 0.01).name('absorption green').onChange(absorb);
  ripples.add(waterLook.absorption, 'b', 0, 3, 0.01).name('absorption blue').onChange(absorb);
  // the water looks, the soft shoreline and the caustics, on either renderer's water and terrain
  const { terrain: bed, water: lit } = lake;
  const looks = { ...WATER_LOOKS, default: { waterColor: state.waterColor, waterOpacity: water.waterOpacity.value, absorption: [start.x, start.y, start.z], shorelineWidth: material.shorelineWidth, shoreFoam: material.shoreFoam, caustics: 0 } };
  // the sun's light on the bed as the ripples focus it (Terrain.setCaustics): off at 0
  const focus = (): void => {
    if (bed instanceof Terrain && lit instanceof WaterSystem) bed.setCaustics(waterLook.caustics > 0 ? lit : null, waterLook.caustics);
    else (bed as WebGPUTerrain).setCaustics(waterLook.caustics > 0 ? (lit as WebGPUWaterSystem) : null, waterLook.caustics);
  };
  ripples.add(waterLook, 'water', Object.keys(WATER_LOOKS)).name('water look').onChange((name: WaterLook) => {
    const values = looks[name];
    state.waterColor = values.waterColor;
    water.waterColor.value.set(values.waterColor);
    water.waterOpacity.value = values.waterOpacity;
    [waterLook.absorption.r, waterLook.absorption.g, waterLook.absorption.b] = values.absorption;
    absorb();
    material.shorelineWidth = values.shorelineWidth;
    material.shoreFoam = values.shoreFoam;
    waterLook.caustics = values.caustics;
    focus();
    gui.controllersRecursive().forEach((controller) => controller.updateDisplay());
  });
  ripples.add(material, 'shorelineWidth', 0, 2, 0.01).name('shoreline width');
  ripples.add(material, 'shoreFoam', 0, 1, 0.01).name('shore foam');
  ripples.add(waterLook, 'caustics', 0, 1, 0.01).name('caustics').onChange(focus);
  // what only the WebGL water has so far (the WebGPU one throws for them)
  if (material instanceof WaterMaterial) {
    ripples.add(material, 'lookups', ['offset', 'traced']).name('lookups');
    ripples.add(material, 'samples', 1, 6, 1).name('samples per axis');
  }

  const light = gui.addFolder('Sun');
  // the sky, the water and the terrain share one environment: one write moves the sun for all three
  const applySun = (): void => {
    sunDirection(state.sun, lake.sky.environment.sunDirection);
  };
  light.add(state.sun, 'elevation', 2, 89, 1).name('elevation °').onChange(applySun);
  light.add(state.sun, 'azimuth', -180, 180, 1).name('azimuth °').onChange(applySun);
  applySun();

  // what a three.js scene around the water often has: fog, a tone-mapped output
  const view = gui.addFolder('View');
  const look = { fog: false, toneMapping: 'none' };
  // the fog fades to the sky's horizon, so far banks melt into it (the sky itself is not fogged)
  const fog = new FogExp2(lake.sky.environment.skyHorizon.getHex(), 0.015);
  view.add(look, 'fog').name('fog').onChange((on: boolean) => {
    fog.color.copy(lake.sky.environment.skyHorizon);
    lake.scene.fog = on ? fog : null;
  });
  view.add(fog, 'density', 0.001, 0.04, 0.001).name('fog density');
  // three recompiles the materials for a new tone mapping by itself
  view.add(look, 'toneMapping', Object.keys(TONE_MAPPINGS)).name('tone mapping').onChange((name: string) => {
    renderer.toneMapping = TONE_MAPPINGS[name]!;
  });
  return gui;
}
