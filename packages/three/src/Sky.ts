import { BackSide, BoxGeometry, Color, Mesh, ShaderChunk, ShaderMaterial, Vector3, type IUniform } from 'three';
import { registerShaderChunks } from '@shoal/shaders';
import { glsl } from './glsl.generated.js';
import { checkColor, checkDirection, checkKnownKeys, checkOptionsObject } from './options.js';

export interface SkyOptions {
  horizon?: Color | number | string;
  zenith?: Color | number | string;
  /** Direction to the sun (normalised). WaterSystems in the same scene take it for their glints. */
  sunDirection?: Vector3 | [number, number, number];
  sunColor?: Color | number | string;
}

export interface SkyUniforms {
  [name: string]: IUniform;
  horizon: IUniform<Color>;
  zenith: IUniform<Color>;
  sunDirection: IUniform<Vector3>;
  sunColor: IUniform<Color>;
}

export const SKY_DEFAULTS = {
  horizon: 0xbcd3e6,
  zenith: 0x3f6fb0,
  sunDirection: [0.45, 0.55, -0.7] as [number, number, number],
  sunColor: 0xfff3dd,
};

const OWNER = 'Sky';

/**
 * An analytic sky (shoal_skyColor) drawn behind everything. A WaterSystem that finds one in its
 * scene shades reflected sky with the same function and skips its reflection pass when nothing
 * else stands above the water.
 */
export class Sky extends Mesh<BoxGeometry, ShaderMaterial> {
  readonly skyUniforms: SkyUniforms;

  constructor(options: SkyOptions = {}) {
    const given = checkOptionsObject(OWNER, options);
    checkKnownKeys(OWNER, given, Object.keys(SKY_DEFAULTS));
    const o = { ...SKY_DEFAULTS, ...given } as typeof SKY_DEFAULTS;
    registerShaderChunks(ShaderChunk as unknown as Record<string, string>);
    const uniforms: SkyUniforms = {
      horizon: { value: checkColor(OWNER, 'horizon', o.horizon) },
      zenith: { value: checkColor(OWNER, 'zenith', o.zenith) },
      sunDirection: { value: checkDirection(OWNER, 'sunDirection', o.sunDirection) },
      sunColor: { value: checkColor(OWNER, 'sunColor', o.sunColor) },
    };
    const material = new ShaderMaterial({
      name: 'ShoalSkyMaterial',
      uniforms,
      vertexShader: glsl['sky.vert.glsl'],
      fragmentShader: glsl['sky.frag.glsl'],
      side: BackSide,
      depthWrite: false,
    });
    super(new BoxGeometry(2, 2, 2), material);
    this.name = 'ShoalSky';
    this.skyUniforms = uniforms;
    this.frustumCulled = false; // it surrounds every camera
    this.renderOrder = -1e6;
    this.userData.shoalSky = true;
  }

  override dispose(): void {
    this.geometry.dispose();
    this.material.dispose();
    this.removeFromParent();
  }
}
