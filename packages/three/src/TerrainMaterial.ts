import { Color, ShaderMaterial, UniformsLib, UniformsUtils, Vector2, Vector3, type IUniform, type Texture } from 'three';
import { glsl } from './glsl.generated.js';
import { resolveShoalIncludes } from './shaderSource.js';

export interface TerrainUniforms {
  [name: string]: IUniform;
  center: IUniform<Vector2>;
  sigma: IUniform<Vector2>;
  amplitude: IUniform<number>;
  base: IUniform<number>;
  noiseStrength: IUniform<number>;
  noiseScale: IUniform<number>;
  seed: IUniform<number>;
  shoreHeight: IUniform<number>;
  shoreBlend: IUniform<number>;
  colorNoiseScale: IUniform<number>;
  detailStrength: IUniform<number>;
  grassColor: IUniform<Color>;
  mudColor: IUniform<Color>;
  sandColor: IUniform<Color>;
  sunDirection: IUniform<Vector3>;
  sunColor: IUniform<Color>;
  ambientColor: IUniform<Color>;
  /** With baked heights (createTerrain's bakeHeights): the bake's texture and the grid's vertex columns. */
  shoalHeights: IUniform<Texture | null>;
  shoalGridColumns: IUniform<number>;
}

/**
 * The terrain's material: displacement, colour and light from the @shoal/shaders chunks. Built by
 * createTerrain, which validates the values; every one is a uniform, so a GUI can change the
 * seed or the noise strength live without recompiling.
 */
export class TerrainMaterial extends ShaderMaterial {
  declare uniforms: TerrainUniforms;

  constructor(uniforms: TerrainUniforms, octaves: number) {
    super({
      name: 'ShoalTerrainMaterial',
      // scene.fog's and the lights' uniforms (for their shadows) beside the shape's; shared by a
      // reflection proxy's material: the same values
      uniforms: 'fogColor' in uniforms ? uniforms : Object.assign(uniforms, UniformsUtils.clone(UniformsLib.fog), UniformsUtils.clone(UniformsLib.lights)),
      vertexShader: resolveShoalIncludes(glsl['terrain.vert.glsl']),
      fragmentShader: resolveShoalIncludes(glsl['terrain.frag.glsl']),
      defines: { SHOAL_FBM_OCTAVES: octaves },
      clipping: true,
      // faded by scene.fog as three's own materials are (set .fog = false to opt out)
      fog: true,
      // three's lights, for their shadows only (receiveShadow): the light itself is the shared sun's
      lights: true,
    });
  }
}
