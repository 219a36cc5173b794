import { Color, DoubleSide, Matrix3, Matrix4, ShaderMaterial, UniformsLib, UniformsUtils, Vector2, Vector3, type IUniform, type Texture } from 'three';
import { glsl } from './glsl.generated.js';
import { resolveShoalIncludes } from './shaderSource.js';
import type { WaterEnvironment } from './WaterEnvironment.js';
import { checkChoice, checkNumber } from './options.js';
import { checkAbsorption, LOOKUPS, resolveWaterMaterialOptions, SAMPLES_RANGE, SHORE_FOAM_RANGE, SHORELINE_RANGE, WATER_MATERIAL_OWNER } from './waterMaterialOptions.js';

export type FresnelMode = 'exact' | 'schlick';
/** See WaterMaterialOptions.lookups. */
export type WaterLookups = 'offset' | 'traced';

export interface WaterMaterialOptions {
  /** Exact Fresnel (eqs 2–4) or Schlick (eqs 5–6); only the chosen code is compiled. Default 'exact': as fast on the bench, and Schlick's error at grazing angles is visible (docs/bench). */
  fresnel?: FresnelMode;
  /** Octaves of the ripple normals' noise, 1–6 (compile-time). Default 3. */
  octaves?: number;
  /** Ripples per world unit, > 0. Default 0.35. */
  rippleScale?: number;
  /** Noise-space units per second, ≥ 0. Default 0.4. */
  rippleSpeed?: number;
  /** Seconds after which the ripples repeat exactly (their clock runs round a loop), in (0, 1e6]. Default 3600. */
  ripplePeriod?: number;
  /** Lookup distortion in texture units, in [0, 0.2]. Default 0.012. */
  rippleStrength?: number;
  /** Height of the ripples' bumps in world units (tilts the normals), in [0, 10]. Default 0.12. */
  normalStrength?: number;
  /**
   * How the reflection and refraction are looked up: 'offset' (default), the paper's — the flat
   * mirror's texel moved by the ripple noise (eqs 7–8, rippleStrength); or 'traced' — the facet's
   * own reflected and refracted rays (Snell) followed to the depth their targets hold, so the
   * distortion is the normals' and its size follows the distance (rippleStrength then only sets
   * the margin at the targets' edges); with refraction 'reuse', a reflected ray that meets only
   * sky in the mirror is also marched through the opaque pass's image, which holds what the
   * mirrored eye cannot see (a bank's face a tilted facet looks at); from below, with a
   * perspective camera, the ray leaving through Snell's window is marched to the depth of what
   * stands above the water (the opaque pass's, or the separate refraction's), so a bank standing
   * out of the water meets its own image at the waterline (the paper's lookup takes that ray's
   * direction as if what it meets were far away), with either refraction. With 'separate', whose
   * pass holds nothing of what lies below the water, a ray that passes from in front of a surface
   * to where the pass drew nothing, within 2% of the ray point's view depth of that surface and
   * of the water's plane, is taken to meet it: that is how the bank is met at the line, where the
   * stretch behind its part under the water is too short to step into; the band grows with the
   * distance, so a low object far off (a jetty's underside) can be met by rays passing just
   * under it. Its limits: a ray that stays hidden behind something it does not meet takes the
   * sky along it (what it meets is not in the image); with 'separate' an object's foot at the
   * line can show what lies behind it (measured on a post: rays meeting it 0.05 over the water);
   * a ray whose image runs along an object's edge, or passes behind an object under about three
   * texels across (a rail, a pole), can take that object's colour; a surface seen nearly edge-on
   * can be taken for an edge and its hits shown as sky. 'traced' keeps the reflection's depth and the refraction's
   * (the opaque copy takes the depth with it); a frame that cannot have a depth — a logarithmic
   * or reversed depth buffer, or a canvas whose depth cannot be copied — uses 'offset'
   * (WaterSystem.lastFrame.traced says which). WebGLRenderer only so far.
   */
  lookups?: WaterLookups;
  /**
   * Shading points per pixel along each axis, an integer in [1, 6] (k × k in all; compile-time):
   * the ripples — their normals, glints and the lookups they bend — are shaded at k × k points of
   * the pixel's footprint and averaged, so what is finer than the pixel is integrated instead of
   * only widened by the normal's filter (the view ray and the projective coordinates stay the
   * pixel centre's: on flat water it changes nothing). The cost grows as k². Default 1.
   * WebGLRenderer only so far.
   */
  samples?: number;
  /** Refractive index of the water, in [1, 3]. Default 1.333. */
  ior?: number;
  /**
   * The water's own colour, the light its body scatters back towards the eye: what absorption
   * turns the lost light into (with `absorption`, the scattering colour of L = T·bed + (1 − T)·this,
   * T = exp(−σ·path)), what waterOpacity lays over the refraction, and what a reflected ray that
   * turns back into the water meets. Default 0x1b4a52.
   */
  waterColor?: Color | number | string;
  /** How much of the water colour covers the refracted image, in [0, 1]. Default 0.35. */
  waterOpacity?: number;
  /**
   * Beer–Lambert absorption: the extinction per world unit of the light crossing the water, one
   * number for every channel or [r, g, b], each in [0, 1000]; the light lost becomes waterColor
   * (the water's scattered colour). Multiplies the constant 1 − waterOpacity (set that to 0 for
   * the law alone). Default 0: none. On WebGLRenderer and WebGPURenderer alike. With a
   * WaterSystem on WebGLRenderer, an eye in the water (below its plane, within its square) sees
   * what it meets directly (the bed, the scene's opaque objects, the sky beside the water) through
   * the water too: the underwater pass absorbs each pixel over its line of sight below the plane
   * (WaterSystem.lastFrame.underwater). Seen from below, the surface reflects the water's own
   * side (wholly past the critical angle): where the mirror keeps its depth (Shoal's own mirror,
   * not three's reflector(), nor a logarithmic or reversed depth buffer) what it shows is absorbed
   * over its own distance to the surface; where it shows nothing, or no reflection is sampled at
   * all (skipEmptyPasses with nothing below the plane, a pass policy that skips it, the material
   * without a WaterSystem), the reflected ray runs on through deep water and meets waterColor.
   * Without the mirror's depth it shows what it drew, unabsorbed (the background where nothing).
   */
  absorption?: number | [number, number, number] | Vector3;
  /**
   * The soft shoreline: the water depth, in world units in [0, 1000], over which the water fades
   * in from the shore — where the bed the pixel sees through the surface lies less than this far
   * below it, the water blends (smoothstep) into that bed seen without water, so the water meets
   * the land without a hard line at any distance. The depth is the refraction's (the opaque
   * pass's with 'reuse', the separate pass's own); from below, or a frame with no depth to be
   * had (a logarithmic or reversed depth buffer, headless-gl's canvas), the line stays hard
   * (WaterSystem.lastFrame.softShore says which). A 'separate' refraction at a fraction of the
   * view's size clips away the land above the water, so its texels at the shore hold nothing:
   * there the depth is read at the four texels around the pixel, and one that holds nothing
   * beside a shallow bed counts as land (read as deep water they left a ring a texel wide at the
   * shore; measured on a ramp at half size), as does, at the view's size, the empty texel of a
   * water pixel that won the depth test over land just above the surface, where a bank beside it
   * rises to the surface. Default 0: off. On WebGPURenderer too, with either
   * refraction; with 'reuse' there the copy of the opaque pass's depth is read at the pixel and
   * its four neighbours (docs/webgpu.md).
   */
  shorelineWidth?: number;
  /**
   * Foam along the soft shoreline, its cover at the waterline in [0, 1]: patches from the ripples'
   * own noise, drifting with them, solid at the waterline and thinning out across the
   * shoreline's band (none where shorelineWidth is 0, or the line is hard); a white surface lit by
   * the sun and the sky. Default 0: none.
   */
  shoreFoam?: number;
  sunDirection?: Vector3 | [number, number, number];
  sunColor?: Color | number | string;
  /** Phong exponent α of the glints, > 0. Default 200. */
  shininess?: number;
  /** Specular coefficient k_s, ≥ 0. Default 1. */
  specularStrength?: number;
  skyHorizon?: Color | number | string;
  skyZenith?: Color | number | string;
  /**
   * The shared sun and sky (for example `sky.environment`) instead of sunDirection, sunColor,
   * skyHorizon and skyZenith: the uniforms then hold the environment's own objects.
   */
  environment?: WaterEnvironment;
}

export { WATER_MATERIAL_DEFAULTS } from './waterMaterialOptions.js';

export interface WaterUniforms {
  [name: string]: IUniform;
  reflectionMap: IUniform<Texture | null>;
  refractionMap: IUniform<Texture | null>;
  reflectionTexel: IUniform<Vector2>;
  refractionTexel: IUniform<Vector2>;
  reflectionSource: IUniform<number>;
  refractionSource: IUniform<number>;
  /** 1 where the copy of the opaque pass holds a tone-mapped canvas's colours (undone in the shader). */
  copyToneMapped: IUniform<number>;
  /** For the screen-space reflection: the opaque pass's colour and depth over the view, its texel and the camera's far distance. */
  screenColorMap: IUniform<Texture | null>;
  screenDepthMap: IUniform<Texture | null>;
  /** Beer–Lambert extinction per world unit, per channel; the depth of what the refraction shows, the inverse of the projection that drew it, and 1 where one is bound this frame. */
  absorption: IUniform<Vector3>;
  /** The soft shoreline's width in water depth (world units). */
  shorelineWidth: IUniform<number>;
  /** The shore foam's cover at the waterline. */
  shoreFoam: IUniform<number>;
  /** 1 where the depth behind is a separate pass's at a fraction of the view's size: the absorption and the shoreline read what lies behind at the four texels around the pixel, over those that hold something. */
  behindGathers: IUniform<number>;
  /** 1 where the depth behind is a separate pass's, which clips away the land above the water. */
  behindClipped: IUniform<number>;
  behindDepthMap: IUniform<Texture | null>;
  behindProjectionInverse: IUniform<Matrix4>;
  behindDepthBound: IUniform<number>;
  reflectionDepthMap: IUniform<Texture | null>;
  reflectionUnproject: IUniform<Matrix4>;
  reflectionDirections: IUniform<Matrix4>;
  reflectionDepthBound: IUniform<number>;
  behindIsOpaque: IUniform<number>;
  tracedRayReach: IUniform<number>;
  screenTexel: IUniform<Vector2>;
  screenRayReach: IUniform<number>;
  /** The camera's projection (the fragment stage of a ShaderMaterial is given none): the screen-space march, the traced lookups and, from below, the refracted ray's direction are projected with it. */
  cameraProjection: IUniform<Matrix4>;
  shoalReflectionMatrix: IUniform<Matrix4>;
  /** The plane's world axes (along x, normal, along z) as columns, orthonormal. */
  shoalPlaneFrame: IUniform<Matrix3>;
  rippleOrigin: IUniform<Vector2>;
  eyeOffset: IUniform<Vector3>;
  time: IUniform<number>;
  rippleScale: IUniform<number>;
  rippleSpeed: IUniform<number>;
  rippleStrength: IUniform<number>;
  ripplePeriod: IUniform<number>;
  normalStrength: IUniform<number>;
  ior: IUniform<number>;
  waterColor: IUniform<Color>;
  waterOpacity: IUniform<number>;
  sunDirection: IUniform<Vector3>;
  sunColor: IUniform<Color>;
  shininess: IUniform<number>;
  specularStrength: IUniform<number>;
  skyHorizon: IUniform<Color>;
  skyZenith: IUniform<Color>;
  /** 1: reflect the flat skyFlatColor (a plain background colour) instead of the environment's sky. */
  skyFlat: IUniform<number>;
  skyFlatColor: IUniform<Color>;
}

const OWNER = WATER_MATERIAL_OWNER;

/**
 * The water surface's material, built from the @shoal/shaders chunks. Every look parameter is a
 * uniform (a GUI can bind to `material.uniforms.rippleStrength` directly); only the Fresnel form
 * and the octave count are compile-time, so the code a scene does not use is not compiled.
 */
export class WaterMaterial extends ShaderMaterial {
  declare uniforms: WaterUniforms;
  /** The sun and sky its uniforms hold (shared when one was given). */
  readonly environment: WaterEnvironment;
  private fresnelMode: FresnelMode;
  private octaveCount: number;

  constructor(options: WaterMaterialOptions = {}) {
    const o = resolveWaterMaterialOptions(options);
    const { fresnel, octaves, environment } = o;
    const uniforms: WaterUniforms = {
      reflectionMap: { value: null },
      refractionMap: { value: null },
      reflectionTexel: { value: new Vector2(1 / 512, 1 / 512) },
      refractionTexel: { value: new Vector2(1 / 512, 1 / 512) },
      reflectionSource: { value: 0 },
      refractionSource: { value: 0 },
      copyToneMapped: { value: 0 },
      screenColorMap: { value: null },
      screenDepthMap: { value: null },
      screenTexel: { value: new Vector2(1 / 512, 1 / 512) },
      screenRayReach: { value: 1000 },
      cameraProjection: { value: new Matrix4() },
      shoalReflectionMatrix: { value: new Matrix4() },
      shoalPlaneFrame: { value: new Matrix3() },
      rippleOrigin: { value: new Vector2() },
      eyeOffset: { value: new Vector3(0, 1, 0) },
      time: { value: 0 },
      rippleScale: { value: o.rippleScale },
      rippleSpeed: { value: o.rippleSpeed },
      rippleStrength: { value: o.rippleStrength },
      ripplePeriod: { value: o.ripplePeriod },
      normalStrength: { value: o.normalStrength },
      ior: { value: o.ior },
      waterColor: { value: o.waterColor },
      waterOpacity: { value: o.waterOpacity },
      absorption: { value: o.absorption },
      shorelineWidth: { value: o.shorelineWidth },
      shoreFoam: { value: o.shoreFoam },
      behindGathers: { value: 0 },
      behindClipped: { value: 0 },
      behindDepthMap: { value: null },
      behindProjectionInverse: { value: new Matrix4() },
      behindDepthBound: { value: 0 },
      reflectionDepthMap: { value: null },
      reflectionUnproject: { value: new Matrix4() },
      reflectionDirections: { value: new Matrix4() },
      reflectionDepthBound: { value: 0 },
      behindIsOpaque: { value: 0 },
      tracedRayReach: { value: 1000 },
      sunDirection: { value: environment.sunDirection },
      sunColor: { value: environment.sunColor },
      shininess: { value: o.shininess },
      specularStrength: { value: o.specularStrength },
      skyHorizon: { value: environment.skyHorizon },
      skyZenith: { value: environment.skyZenith },
      skyFlat: { value: 0 },
      skyFlatColor: { value: new Color() },
      // scene.fog's, set by three each draw (material.fog)
      ...UniformsUtils.clone(UniformsLib.fog),
    };
    super({
      name: 'ShoalWaterMaterial',
      uniforms,
      vertexShader: resolveShoalIncludes(glsl['water.vert.glsl']),
      fragmentShader: resolveShoalIncludes(glsl['water.frag.glsl']),
      defines: {
        SHOAL_FBM_OCTAVES: octaves,
        SHOAL_SAMPLES: o.samples,
        ...(fresnel === 'exact' ? { SHOAL_FRESNEL_EXACT: '' } : {}),
        ...(o.absorption.lengthSq() > 0 ? { SHOAL_ABSORPTION: '' } : {}),
        ...(o.shorelineWidth > 0 ? { SHOAL_SHORELINE: '' } : {}),
        ...(o.lookups === 'traced' ? { SHOAL_TRACED_LOOKUPS: '' } : {}),
      },
      clipping: true,
      // faded by scene.fog at the surface's distance, as three's own materials are (set .fog = false to opt out)
      fog: true,
      // seen from below too (the shader knows which side the camera is on)
      side: DoubleSide,
    });
    this.fresnelMode = fresnel;
    this.octaveCount = octaves;
    this.environment = environment;
  }

  /**
   * Beer–Lambert extinction per world unit, per channel (see the option): set a number or
   * [r, g, b]; turning it on or off recompiles the shader once (a define), changing it does not.
   * Reads give a copy (change it by setting it, so the value is checked and the define follows).
   */
  get absorption(): Vector3 {
    return this.uniforms.absorption.value.clone();
  }
  set absorption(value: number | [number, number, number] | Vector3) {
    const sigma = checkAbsorption(OWNER, value);
    this.uniforms.absorption.value.copy(sigma);
    const on = sigma.lengthSq() > 0;
    if (on === (this.defines.SHOAL_ABSORPTION !== undefined)) return;
    if (on) this.defines.SHOAL_ABSORPTION = '';
    else delete this.defines.SHOAL_ABSORPTION;
    this.needsUpdate = true;
  }

  /** Whether the shader absorbs (absorption is not zero). */
  get absorbs(): boolean {
    return this.defines.SHOAL_ABSORPTION !== undefined;
  }

  /**
   * The soft shoreline's width in water depth (see the option); turning it on or off (0)
   * recompiles the shader once (a define), changing it does not.
   */
  get shorelineWidth(): number {
    return this.uniforms.shorelineWidth.value;
  }
  set shorelineWidth(width: number) {
    const next = checkNumber(OWNER, 'shorelineWidth', width, SHORELINE_RANGE);
    this.uniforms.shorelineWidth.value = next;
    if (next > 0 === this.softensShore) return;
    if (next > 0) this.defines.SHOAL_SHORELINE = '';
    else delete this.defines.SHOAL_SHORELINE;
    this.needsUpdate = true;
  }

  /** The foam's cover at the waterline, in [0, 1] (see the option): a uniform, checked when set. */
  get shoreFoam(): number {
    return this.uniforms.shoreFoam.value;
  }
  set shoreFoam(cover: number) {
    this.uniforms.shoreFoam.value = checkNumber(OWNER, 'shoreFoam', cover, SHORE_FOAM_RANGE);
  }

  /** Whether the shader softens the shoreline (shorelineWidth is not zero). */
  get softensShore(): boolean {
    return this.defines.SHOAL_SHORELINE !== undefined;
  }

  /** How the reflection and refraction are looked up (see the option); changing it recompiles the shader once. */
  get lookups(): WaterLookups {
    return this.defines.SHOAL_TRACED_LOOKUPS !== undefined ? 'traced' : 'offset';
  }
  set lookups(mode: WaterLookups) {
    const next = checkChoice(OWNER, 'lookups', mode, LOOKUPS);
    if (next === this.lookups) return;
    if (next === 'traced') this.defines.SHOAL_TRACED_LOOKUPS = '';
    else delete this.defines.SHOAL_TRACED_LOOKUPS;
    this.needsUpdate = true;
  }

  /** Shading points per pixel along each axis, 1–6 (see the option); changing it recompiles the shader once. */
  get samples(): number {
    return this.defines.SHOAL_SAMPLES as number;
  }
  set samples(count: number) {
    const next = checkNumber(OWNER, 'samples', count, SAMPLES_RANGE);
    if (next === this.samples) return;
    this.defines.SHOAL_SAMPLES = next;
    this.needsUpdate = true;
  }

  /** The Fresnel form; changing it recompiles the shader once (it is a define). */
  get fresnel(): FresnelMode {
    return this.fresnelMode;
  }
  set fresnel(mode: FresnelMode) {
    const next = checkChoice(OWNER, 'fresnel', mode, ['exact', 'schlick'] as const);
    if (next === this.fresnelMode) return;
    this.fresnelMode = next;
    if (next === 'exact') this.defines.SHOAL_FRESNEL_EXACT = '';
    else delete this.defines.SHOAL_FRESNEL_EXACT;
    this.needsUpdate = true;
  }

  /**
   * Whether the shader can find the reflection in the opaque pass's image (WaterSystem's
   * reflectionMethod 'screenSpace' turns it on); a define: the planar-only shader never runs any of it.
   */
  get screenSpaceReflection(): boolean {
    return this.defines.SHOAL_SCREEN_SPACE_REFLECTION !== undefined;
  }
  set screenSpaceReflection(on: boolean) {
    if (typeof on !== 'boolean') throw new TypeError(`${OWNER}: screenSpaceReflection must be a boolean, got ${String(on)}`);
    if (on === this.screenSpaceReflection) return;
    if (on) this.defines.SHOAL_SCREEN_SPACE_REFLECTION = '';
    else delete this.defines.SHOAL_SCREEN_SPACE_REFLECTION;
    this.needsUpdate = true;
  }

  /**
   * Which of three's tone mappings the shader undoes on a copy of a tone-mapped canvas (its
   * constant; NoToneMapping: none). WaterSystem sets it from renderer.toneMapping; a define, so it
   * recompiles only when the tone mapping changes, as three's own materials do.
   */
  get inverseToneMapping(): number {
    return (this.defines.SHOAL_INVERSE_TONE_MAPPING as number | undefined) ?? 0;
  }
  set inverseToneMapping(toneMapping: number) {
    if (toneMapping === this.inverseToneMapping) return;
    if (toneMapping === 0) delete this.defines.SHOAL_INVERSE_TONE_MAPPING;
    else this.defines.SHOAL_INVERSE_TONE_MAPPING = toneMapping;
    this.needsUpdate = true;
  }

  /** Octaves of the ripple normals' noise (1–6); changing it recompiles the shader once. */
  get octaves(): number {
    return this.octaveCount;
  }
  set octaves(count: number) {
    const next = checkNumber(OWNER, 'octaves', count, { min: 1, max: 6, integer: true });
    if (next === this.octaveCount) return;
    this.octaveCount = next;
    this.defines.SHOAL_FBM_OCTAVES = next;
    this.needsUpdate = true;
  }
}
