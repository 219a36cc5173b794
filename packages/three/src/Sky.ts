import { BackSide, BoxGeometry, Color, Mesh, ShaderMaterial, Vector3, type IUniform } from 'three';
import { WATER_DEFAULTS } from '@shoal/shaders';
import { glsl } from './glsl.generated.js';
import { resolveShoalIncludes } from './shaderSource.js';
import { checkKnownKeys, checkOptionsObject } from './options.js';
import { environmentFrom, type WaterEnvironment } from './WaterEnvironment.js';

export interface SkyOptions {
  horizon?: Color | number | string;
  zenith?: Color | number | string;
  /** Direction to the sun (normalised). Share it with the water and terrain through `sky.environment`. */
  sunDirection?: Vector3 | [number, number, number];
  sunColor?: Color | number | string;
  /** A sun and sky to draw instead of making one from the options above (not with them). */
  environment?: WaterEnvironment;
}

export interface SkyUniforms {
  [name: string]: IUniform;
  horizon: IUniform<Color>;
  zenith: IUniform<Color>;
  sunDirection: IUniform<Vector3>;
  sunColor: IUniform<Color>;
}

/** The shared defaults (@shoal/shaders' WATER_DEFAULTS), under the sky's own names. */
export const SKY_DEFAULTS = {
  horizon: WATER_DEFAULTS.skyHorizon,
  zenith: WATER_DEFAULTS.skyZenith,
  sunDirection: WATER_DEFAULTS.sunDirection,
  sunColor: WATER_DEFAULTS.sunColor,
};

const OWNER = 'Sky';

/**
 * An analytic sky (shoal_skyColor) drawn behind everything, from a WaterEnvironment it makes (or is
 * given): pass `sky.environment` to WaterSystem and createTerrain and they share its sun. A
 * WaterSystem with this environment shades reflected sky with the same function and skips its
 * reflection pass when nothing else stands above the water; a water with an environment of its
 * own treats this sky as any other mesh (it renders its reflection).
 */
export class Sky extends Mesh<BoxGeometry, ShaderMaterial> {
  readonly skyUniforms: SkyUniforms;
  readonly environment: WaterEnvironment;

  constructor(options: SkyOptions = {}) {
    const given = checkOptionsObject(OWNER, options);
    checkKnownKeys(OWNER, given, [...Object.keys(SKY_DEFAULTS), 'environment']);
    const environment = environmentFrom(OWNER, given, { sunDirection: 'sunDirection', sunColor: 'sunColor', skyHorizon: 'horizon', skyZenith: 'zenith' });
    // the environment's own objects: a change to it is a change to the sky, with no copy to sync
    const uniforms: SkyUniforms = {
      horizon: { value: environment.skyHorizon },
      zenith: { value: environment.skyZenith },
      sunDirection: { value: environment.sunDirection },
      sunColor: { value: environment.sunColor },
    };
    const material = new ShaderMaterial({
      name: 'ShoalSkyMaterial',
      uniforms,
      vertexShader: resolveShoalIncludes(glsl['sky.vert.glsl']),
      fragmentShader: resolveShoalIncludes(glsl['sky.frag.glsl']),
      side: BackSide,
      depthWrite: false,
    });
    super(new BoxGeometry(2, 2, 2), material);
    this.name = 'ShoalSky';
    this.skyUniforms = uniforms;
    this.environment = environment;
    environment.sky = this;
    this.frustumCulled = false; // it surrounds every camera
    this.renderOrder = -1e6;
  }

  override dispose(): void {
    if (this.environment.sky === this) this.environment.sky = null;
    this.geometry.dispose();
    this.material.dispose();
    this.removeFromParent();
  }
}
