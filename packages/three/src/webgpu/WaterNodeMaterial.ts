// The water surface's material for WebGPURenderer (WebGPU, or its WebGL2 fallback): the same
// shading as WaterMaterial (Novén 2017; see glsl/water.frag.glsl), composed from the TSL functions
// generated from the GLSL chunks (nodes.generated.ts), never written again by hand. This file is
// only the plumbing water.frag.glsl does for WebGLRenderer: uniforms in, the two lookups, the
// composite out.
import { Color, DepthTexture, DoubleSide, Matrix3, Matrix4, MeshBasicNodeMaterial, Vector2, Vector3, type NodeFrame } from 'three/webgpu';
import { abs, cameraProjectionMatrix, cameraViewMatrix, distance, dot, float, floor, fract, fwidth, length, mat3, max, min, mix, smoothstep, normalize, reflect, refract, screenSize, screenUV, select, uniform, varying, vec2, vec3, vec4, viewport, viewportDepthTexture, viewportTexture, viewportUV, modelWorldMatrix, positionLocal, positionWorld } from 'three/tsl';
import type { WaterEnvironment } from '../WaterEnvironment.js';
import type { FresnelMode, WaterMaterialOptions } from '../WaterMaterial.js';
import { checkChoice, checkNumber } from '../options.js';
import { checkAbsorption, resolveWaterMaterialOptions, SHORE_FOAM_RANGE, SHORELINE_RANGE, WATER_MATERIAL_OWNER } from '../waterMaterialOptions.js';
import { shoalNodes, shoalNodesByOctaves } from './nodes.generated.js';

/** Far away, where shorelineWidth spans fewer pixels, the fade spans this many pixels' change of depth (water.frag.glsl's SHOAL_SHORE_FADE_PIXELS). */
const SHORE_FADE_PIXELS = 8;

/** A TSL uniform: a node whose `.value` is read each frame (the WebGL uniforms' `{ value }`, so a GUI binds either the same way). */
export interface UniformValue<T> {
  value: T;
}

/** The water's uniforms, by the same names as WaterMaterial's where the two share a meaning. */
export interface WaterNodeUniforms {
  time: UniformValue<number>;
  rippleScale: UniformValue<number>;
  rippleSpeed: UniformValue<number>;
  rippleStrength: UniformValue<number>;
  ripplePeriod: UniformValue<number>;
  normalStrength: UniformValue<number>;
  ior: UniformValue<number>;
  waterColor: UniformValue<Color>;
  waterOpacity: UniformValue<number>;
  sunDirection: UniformValue<Vector3>;
  sunColor: UniformValue<Color>;
  shininess: UniformValue<number>;
  specularStrength: UniformValue<number>;
  skyHorizon: UniformValue<Color>;
  skyZenith: UniformValue<Color>;
  /** 1: reflect the flat skyFlatColor (a plain background colour) instead of the environment's sky. */
  skyFlat: UniformValue<number>;
  skyFlatColor: UniformValue<Color>;
  /** The plane's world axes (along x, normal, along z) as columns, orthonormal. */
  shoalPlaneFrame: UniformValue<Matrix3>;
  /** The surface origin in the plane's (x, z), modulo the ripples' period. */
  rippleOrigin: UniformValue<Vector2>;
  /** Camera position − surface origin (world units, formed on the CPU in double precision). */
  eyeOffset: UniformValue<Vector3>;
  /** 1 for an orthographic camera, whose one view direction is `viewDirection`. */
  orthographic: UniformValue<number>;
  viewDirection: UniformValue<Vector3>;
  /** 2: find the reflection in the opaque pass's image (screen space); 1: sample the reflection's texture; 0: reflect the analytic sky. */
  reflectionSource: UniformValue<number>;
  /** For the screen-space reflection: (scale, bias) from a depth sample to NDC z ((1, 0) on WebGPU, (2, −1) on WebGL2), the longest ray (the camera's far distance), one texel of the opaque pass's image. */
  screenNdcFromDepth: UniformValue<Vector2>;
  screenRayReach: UniformValue<number>;
  screenTexel: UniformValue<Vector2>;
  /** 1: refract an image of what lies beyond; 0: nothing behind (deep water, or the sky from below). */
  refractionSource: UniformValue<number>;
  /** 1: that image is the separate pass's this frame (with 'reuse', where the copy of the opaque pass cannot serve); 0: the copy. */
  refractionFromPass: UniformValue<number>;
  /** One texel of the reflection's target and of the drawing buffer, for the edge-safe lookups. */
  reflectionTexel: UniformValue<Vector2>;
  refractionTexel: UniformValue<Vector2>;
  /** Beer–Lambert extinction per world unit, per channel (set it through the material's `absorption`). */
  absorption: UniformValue<Vector3>;
  /** 1: the depth of what the refraction shows is readable this frame (the absorption's path from above). */
  behindDepthBound: UniformValue<number>;
  /** (scale, bias) from a depth sample to NDC z: (1, 0) on WebGPU, (2, −1) on the WebGL2 fallback. */
  behindNdcFromDepth: UniformValue<Vector2>;
  /** The camera's projection, inverted on the CPU each render (an app may write projectionMatrix without its inverse). */
  cameraProjectionInverse: UniformValue<Matrix4>;
  /** The soft shoreline's width in water depth, and its foam's cover (set them through the material). */
  shorelineWidth: UniformValue<number>;
  shoreFoam: UniformValue<number>;
  /** 1 where the refraction is a separate pass at a fraction of the view's size: the absorption and the shoreline read what lies behind at its four texels around the pixel, over those that hold something. */
  behindGathers: UniformValue<number>;
  /** 1 where the refraction is a separate pass (at any size), which clips away the land above the water. */
  behindClipped: UniformValue<number>;
}

/** The separate refraction's image, with the depth of what it drew and the inverse of the projection that drew it. */
export interface RefractionSampler extends ReflectionSampler {
  /** Nodes of the pass's depth and colour at `uv` (the image's coordinates), beside `sample`'s. */
  depthAt(uv: unknown): unknown;
  colorAt(uv: unknown): unknown;
  readonly projectionInverse: unknown;
}

/** Where the water's reflection comes from: a texture node sampled at a uv (three's reflector()), or none. */
export interface ReflectionSampler {
  /** The mirrored image's uv at this fragment (before the ripples' offset). */
  readonly uvNode: unknown;
  /** A texture node of the image at `uv` (`below`: the camera is under the water, a TSL bool). */
  sample(uv: unknown, below: unknown): unknown;
  /**
   * Where the image keeps its depth (Shoal's mirror, for the absorption from below): a node of it
   * at `uv`, the inverse of the projection × view it was drawn with (normalised device
   * coordinates → world), and a uniform that is 1 where this render's image has it.
   */
  depthAt?(uv: unknown): unknown;
  readonly depthUnproject?: unknown;
  readonly depthBound?: unknown;
}

type NodeValue = any;
/** A copy node's texture, as three's ViewportTextureNode holds it. */
type CopiedTexture = { image: { width: number; height: number } };
const _copySize = new Vector2();

/** Whether a copy texture has the size three's copy node would give it in this render (its updateBefore's own measure). */
function copySized(frame: NodeFrame, texture: CopiedTexture): boolean {
  const renderer = (frame as unknown as { renderer: { getRenderTarget(): unknown; getCanvasTarget(): unknown; getDrawingBufferSize(v: Vector2): Vector2 } }).renderer;
  const reference = (renderer.getRenderTarget() ?? renderer.getCanvasTarget()) as { getDrawingBufferSize?(v: Vector2): Vector2; width?: number; height?: number } | null;
  if (reference === null) renderer.getDrawingBufferSize(_copySize);
  else if (reference.getDrawingBufferSize) reference.getDrawingBufferSize(_copySize);
  else _copySize.set(reference.width ?? 0, reference.height ?? 0);
  return texture.image.width === _copySize.x && texture.image.height === _copySize.y;
}

export class WaterNodeMaterial extends MeshBasicNodeMaterial {
  readonly uniforms: WaterNodeUniforms;
  /** The sun and sky its uniforms hold (shared when one was given). */
  readonly environment: WaterEnvironment;
  private fresnelMode: FresnelMode;
  private octaveCount: number;
  private reflectionSampler: ReflectionSampler | null = null;
  /** The separate refraction's image (a RefractionNode), or null. */
  private refractionSampler: RefractionSampler | null = null;
  /** Whether the copy of the opaque pass is refracted where it serves ('reuse'), the sampler's image elsewhere. */
  private refractionReuses = true;
  /** The node that copies the opaque pass, and the textures it was seen to copy into (one per target drawn into). */
  private viewportCopy: { value: { dispose(): void }; defaultFramebuffer?: { dispose(): void } } | null = null;
  /** With the screen-space reflection or absorption: the node that copies the opaque pass's depth. */
  private depthCopy: { value: { dispose(): void }; defaultFramebuffer?: { dispose(): void } } | null = null;
  private screenSpace = false;
  /** Whether the shading absorbs (absorption is not zero): the graph has the path's nodes. */
  private absorbing = false;
  /** Whether the shading softens the shoreline (shorelineWidth is not zero). */
  private softShore = false;
  private readonly copyTextures = new Set<{ dispose(): void }>();

  /**
   * Whether a render may sample the copies of the opaque pass an earlier render took instead of
   * copying again (WaterSystem's, with reflectionUpdate 'onChange': nothing they show changed);
   * null: copied every render.
   */
  keepsOpaqueCopy: ((frame: NodeFrame) => boolean) | null = null;

  /** Bumped by WaterSystem whenever the copies' view changed: a texture copied before then is stale. */
  copyGeneration = 0;
  /** Whether a copy node kept its texture, and whether one copied, in the render being drawn (WaterSystem reads and clears them). */
  opaqueCopyKeptNow = false;
  opaqueCopyTakenNow = false;
  /** The generation each copy texture was last copied in. */
  private readonly copiedIn = new WeakMap<CopiedTexture, number>();

  constructor(options: WaterMaterialOptions = {}) {
    const o = resolveWaterMaterialOptions(options);
    if (o.lookups !== 'offset') throw new RangeError(`${WATER_MATERIAL_OWNER}: lookups '${o.lookups}' is not on WebGPURenderer yet (WebGLRenderer's WaterSystem has it): leave it 'offset' here`);
    if (o.samples !== 1) throw new RangeError(`${WATER_MATERIAL_OWNER}: samples ${o.samples} is not on WebGPURenderer yet (WebGLRenderer's WaterSystem has it): leave it 1 here`);
    super();
    this.name = 'ShoalWaterNodeMaterial';
    this.environment = o.environment;
    this.fresnelMode = o.fresnel;
    this.octaveCount = o.octaves;
    const env = o.environment;
    this.uniforms = {
      time: uniform(0),
      rippleScale: uniform(o.rippleScale),
      rippleSpeed: uniform(o.rippleSpeed),
      rippleStrength: uniform(o.rippleStrength),
      ripplePeriod: uniform(o.ripplePeriod),
      normalStrength: uniform(o.normalStrength),
      ior: uniform(o.ior),
      waterColor: uniform(o.waterColor),
      waterOpacity: uniform(o.waterOpacity),
      sunDirection: uniform(env.sunDirection),
      sunColor: uniform(env.sunColor),
      shininess: uniform(o.shininess),
      specularStrength: uniform(o.specularStrength),
      skyHorizon: uniform(env.skyHorizon),
      skyZenith: uniform(env.skyZenith),
      skyFlat: uniform(0),
      skyFlatColor: uniform(new Color()),
      shoalPlaneFrame: uniform(new Matrix3()),
      rippleOrigin: uniform(new Vector2()),
      eyeOffset: uniform(new Vector3(0, 1, 0)),
      orthographic: uniform(0),
      viewDirection: uniform(new Vector3(0, 0, 1)),
      reflectionSource: uniform(0),
      refractionSource: uniform(1),
      refractionFromPass: uniform(0),
      screenNdcFromDepth: uniform(new Vector2(1, 0)),
      screenRayReach: uniform(1e4),
      screenTexel: uniform(new Vector2(1 / 512, 1 / 512)),
      reflectionTexel: uniform(new Vector2(1 / 512, 1 / 512)),
      refractionTexel: uniform(new Vector2(1 / 512, 1 / 512)),
      absorption: uniform(o.absorption.clone()),
      behindDepthBound: uniform(0),
      behindNdcFromDepth: uniform(new Vector2(1, 0)),
      cameraProjectionInverse: uniform(new Matrix4()),
      shorelineWidth: uniform(o.shorelineWidth),
      shoreFoam: uniform(o.shoreFoam),
      behindGathers: uniform(0),
      behindClipped: uniform(0),
    } as unknown as WaterNodeUniforms;
    this.absorbing = o.absorption.lengthSq() > 0;
    this.softShore = o.shorelineWidth > 0;
    // seen from below too (the shading knows which side the camera is on); faded by scene.fog
    this.side = DoubleSide;
    this.fog = true;
    this.compose();
  }

  /** The Fresnel form (eqs 2–4 or 5–6); changing it rebuilds the shading once. */
  get fresnel(): FresnelMode {
    return this.fresnelMode;
  }
  set fresnel(mode: FresnelMode) {
    const next = checkChoice(WATER_MATERIAL_OWNER, 'fresnel', mode, ['exact', 'schlick'] as const);
    if (next === this.fresnelMode) return;
    this.fresnelMode = next;
    this.compose();
  }

  /** Octaves of the ripple normals' noise (1–6); changing it rebuilds the shading once. */
  get octaves(): number {
    return this.octaveCount;
  }
  set octaves(count: number) {
    const next = checkNumber(WATER_MATERIAL_OWNER, 'octaves', count, { min: 1, max: 6, integer: true });
    if (next === this.octaveCount) return;
    this.octaveCount = next;
    this.compose();
  }

  /**
   * Whether the shading can find the reflection in the opaque pass's image (reflectionMethod
   * 'screenSpace': its colour and depth copied, the flat plane's mirror ray marched against the
   * depth); WaterSystem decides per frame whether it serves (reflectionSource 2). Changing it
   * rebuilds the shading once.
   */
  get screenSpaceReflection(): boolean {
    return this.screenSpace;
  }
  set screenSpaceReflection(on: boolean) {
    if (typeof on !== 'boolean') throw new TypeError(`${WATER_MATERIAL_OWNER}: screenSpaceReflection must be a boolean, got ${String(on)}`);
    if (on === this.screenSpace) return;
    this.screenSpace = on;
    this.compose();
  }

  /**
   * Beer–Lambert extinction per world unit, per channel (see WaterMaterial's option): set a number
   * or [r, g, b]; turning it on or off rebuilds the shading once, changing it does not. The path
   * from above ends at the depth of what the refraction shows (the copy of the opaque pass's, or
   * the separate pass's); from below it is the eye's. Reads give a copy.
   */
  get absorption(): Vector3 {
    return this.uniforms.absorption.value.clone();
  }
  set absorption(value: number | [number, number, number] | Vector3) {
    const sigma = checkAbsorption(WATER_MATERIAL_OWNER, value);
    this.uniforms.absorption.value.copy(sigma);
    const on = sigma.lengthSq() > 0;
    if (on === this.absorbing) return;
    this.absorbing = on;
    this.compose();
  }

  /** Whether the shading absorbs (absorption is not zero). */
  get absorbs(): boolean {
    return this.absorbing;
  }

  /**
   * The soft shoreline's width in water depth (see WaterMaterial's option): where the bed seen
   * straight through the surface lies less than this below it, the water fades into that bed;
   * turning it on or off (0) rebuilds the shading once, changing it does not.
   */
  get shorelineWidth(): number {
    return this.uniforms.shorelineWidth.value;
  }
  set shorelineWidth(width: number) {
    const next = checkNumber(WATER_MATERIAL_OWNER, 'shorelineWidth', width, SHORELINE_RANGE);
    this.uniforms.shorelineWidth.value = next;
    if (next > 0 === this.softShore) return;
    this.softShore = next > 0;
    this.compose();
  }

  /** The foam's cover at the waterline, in [0, 1], along the soft shoreline's band (none while shorelineWidth is 0). */
  get shoreFoam(): number {
    return this.uniforms.shoreFoam.value;
  }
  set shoreFoam(cover: number) {
    this.uniforms.shoreFoam.value = checkNumber(WATER_MATERIAL_OWNER, 'shoreFoam', cover, SHORE_FOAM_RANGE);
  }

  /** Whether the shading softens the shoreline (shorelineWidth is not zero). */
  get softensShore(): boolean {
    return this.softShore;
  }

  /** Samples the reflection from `sampler` (WaterSystem hands over its reflector), or the analytic sky (null). */
  setReflection(sampler: ReflectionSampler | null): void {
    this.reflectionSampler = sampler;
    this.compose();
  }

  /**
   * Refracts the image `sampler` gives (WaterSystem's RefractionNode), and with `reuse` the copy of
   * the opaque pass where `refractionFromPass` is 0; null: the copy alone.
   */
  setRefraction(sampler: RefractionSampler | null, reuse = sampler === null): void {
    this.refractionSampler = sampler;
    this.refractionReuses = reuse;
    this.compose();
  }

  /** The shading, built from the generated functions as water.frag.glsl calls the GLSL ones. */
  private compose(): void {
    const u = this.uniforms as unknown as Record<keyof WaterNodeUniforms, NodeValue>;
    const n = shoalNodes as Record<string, (...args: unknown[]) => NodeValue>;
    const rippleNormal = (shoalNodesByOctaves as Record<number, Record<string, (...args: unknown[]) => NodeValue>>)[this.octaveCount]!.shoal_rippleNormal!;
    // vertex: the plane's own coordinates (small for float32 anywhere) and the view vector
    const offsetWorld = (modelWorldMatrix as NodeValue).mul(vec4(positionLocal, 0)).xyz;
    const frame = u.shoalPlaneFrame;
    const ground: NodeValue = varying(vec2(dot(offsetWorld, frame.mul(vec3(1, 0, 0))), dot(offsetWorld, frame.mul(vec3(0, 0, 1)))).add(u.rippleOrigin));
    const toEyeVarying: NodeValue = varying(u.eyeOffset.sub(offsetWorld));

    const planeNormal = frame.mul(vec3(0, 1, 0));
    const sun = normalize(u.sunDirection);
    const below = dot(u.eyeOffset, planeNormal).lessThan(0);
    const clock = n.shoal_rippleClock!(u.time, u.rippleSpeed, u.ripplePeriod);
    const q = ground.mul(u.rippleScale).add(vec2(clock.x, 0));
    const footprint = length(fwidth(ground)).mul(u.rippleScale);
    const ripple = rippleNormal(q, clock.y, u.normalStrength.mul(u.rippleScale), footprint);
    const normal = frame.mul(ripple.xyz);
    const toEye = select(u.orthographic.greaterThan(0.5), u.viewDirection, normalize(toEyeVarying as NodeValue));
    const facing = n.shoal_faceViewer!(select(below, normal.negate(), normal), toEye, 1e-3);
    const rippleOffset = n.shoal_rippleOffsetAt!(q, clock.y, u.rippleStrength.mul(n.shoal_octaveWeight!(footprint)));
    // the lookups' coordinates (screenUV, render targets) run down the image here, up in OpenGL's:
    // the offset's y is turned so the ripples move the images as the WebGL water's do
    const offset = vec2(rippleOffset.x, rippleOffset.y.negate());
    const margin = max(u.rippleStrength, 1e-4);
    // the environment's sky, or a plain background colour (water.frag.glsl's shoal_waterSky)
    const skyAlong = (dir: NodeValue): NodeValue => select(u.skyFlat.greaterThan(0.5), u.skyFlatColor, n.shoal_skyColor!(dir, sun, u.skyHorizon, u.skyZenith, u.sunColor));

    // What lies beyond the surface: the opaque pass's image (three copies the target being drawn, per
    // water). Built before the reflection, so three copies the image before the reflector draws: its
    // WebGL2 backend (r187) would otherwise copy from the reflector's framebuffer, still bound.
    // (one copy node for the material's life, for 'reuse' and the screen-space reflection; and of
    // its depth, for the screen-space reflection and the absorption's path)
    const opaqueCopy = (): NodeValue => this.opaqueCopyNode();
    const opaqueDepth = (): NodeValue => this.opaqueDepthNode();
    // three copies the whole target or drawing buffer: a point of the view (a split screen's part)
    // is looked up at its place in it
    const inCopy = (uv: NodeValue): NodeValue => (viewport as NodeValue).xy.add(uv.mul((viewport as NodeValue).zw)).div(screenSize);
    // the chunks look up in OpenGL's image coordinates (up the image): the copies' run down
    const down = (uv: NodeValue): NodeValue => vec2(uv.x, float(1).sub(uv.y));
    const view = cameraViewMatrix as NodeValue;
    const viewRotation = mat3(view.element(0).xyz, view.element(1).xyz, view.element(2).xyz);
    // From below, Snell's window (water.frag.glsl): the ray leaving the water is looked up along
    // its direction (water/direction-uv.glsl), the sky taken along it where the view does not hold it
    const leaving = refract(toEye.negate(), facing, u.ior);
    const fromBelow = below.and(u.orthographic.lessThan(0.5));
    const along = n.shoal_directionUV!(leaving, viewRotation, cameraProjectionMatrix);
    const refractedUV = (straight: NodeValue): NodeValue => select(fromBelow, down(along.xy), n.shoal_edgeSafeUV!(straight, offset, u.refractionTexel, margin));
    let seen: NodeValue = null;
    const sampler = this.refractionSampler;
    const fromPass = (): NodeValue => (sampler!.sample(refractedUV(sampler!.uvNode), below) as NodeValue).rgb;
    if (this.refractionReuses || !sampler) {
      const reused = opaqueCopy();
      reused.uvNode = inCopy(refractedUV(viewportUV));
      // (the copy first in the graph: three copies before the pass's render binds a target of its own)
      seen = sampler ? select(u.refractionFromPass.lessThan(0.5), reused.rgb, fromPass()) : reused.rgb;
    } else {
      seen = fromPass();
    }
    const refracting = u.refractionSource.greaterThan(0.5);
    // (from below, nothing rendered: the sky along the refracted ray; past the critical angle the reflectance is 1)
    const nothingBehind = select(below, skyAlong(leaving), u.waterColor);
    const outOfView = fromBelow.and(along.z.lessThan(0.5)).and(dot(leaving, leaving).greaterThan(0));
    let behind = select(refracting, select(outOfView, skyAlong(leaving), seen), nothingBehind);
    let transmittance = select(refracting, float(1).sub(u.waterOpacity), select(below, float(1), float(0)));
    // this point in view space (the camera at the origin)
    const surfaceView: NodeValue = (viewRotation as NodeValue).mul(toEyeVarying.negate());
    // the view-space point a depth holds at uv (the view's, down the image), through the projection that drew it
    const pointAt = (uv: NodeValue, depth: NodeValue, projectionInverse: NodeValue): NodeValue => n.shoal_viewFromDepth!(down(uv), depth, u.behindNdcFromDepth, projectionInverse);
    // The water depth under this pixel from the copy of the opaque pass's depth, for the soft
    // shoreline: the mean of the pixel's and of each opposite pair of its four neighbours whose two
    // both lie near its own (within the shoreline's width, or a pixel and a half of the surface: a
    // bank up to 45°), so a ramp's mean stays its centre's and a silhouette's far side is left out;
    // a pair reaching past the view's edge is left out too (a split screen's seam). The copy is the opaque pass's depth buffer, read out on
    // SwiftShader up to ±0.03 off in water depth at 40 units (the separate pass's float depth,
    // ±0.01): read at one pixel, the fade stepped by that much (WebGL's copy reads one pixel).
    const copiedWaterDepth = (underPlane: (depth: NodeValue, point: NodeValue) => NodeValue): NodeValue => {
      const texel = vec2(1, 1).div((viewport as NodeValue).zw);
      const at = (uv: NodeValue): NodeValue => {
        const depth = opaqueDepth().sample(inCopy(uv)).x;
        return underPlane(depth, pointAt(uv, depth, u.cameraProjectionInverse));
      };
      const centre = at(viewportUV);
      const near = max(u.shorelineWidth, length(fwidth(ground)).mul(1.5));
      let sum: NodeValue = centre;
      let count: NodeValue = float(1);
      for (const step of [vec2(1, 0), vec2(0, 1)]) {
        const offset = texel.mul(step);
        const [up, down] = [(viewportUV as NodeValue).add(offset), (viewportUV as NodeValue).sub(offset)];
        const inView = dot(step, up).lessThan(1).and(dot(step, down).greaterThan(0));
        const a = at(up);
        const b = at(down);
        const both = inView.and(abs(a.sub(centre)).lessThan(near)).and(abs(b.sub(centre)).lessThan(near));
        sum = sum.add(select(both, a.add(b), float(0)));
        count = count.add(select(both, float(2), float(0)));
      }
      return sum.div(count);
    };
    // Where the refraction shows the copy this frame (else the separate pass's image): 'reuse' with a pass for the frames the copy cannot serve
    const fromCopy = (copy: NodeValue, pass: () => NodeValue): NodeValue => (this.refractionReuses || !sampler ? (sampler ? select(u.refractionFromPass.lessThan(0.5), copy, pass()) : copy) : pass());
    if (this.absorbing) {
      // From above, Beer–Lambert over the light's path in water (water.frag.glsl): from the point
      // the refraction shows (its depth, through the projection that drew it) to this point of the
      // surface; what lies nearer than the surface (a ripple's lookup landing on an object in
      // front) has none. The depth is the copy's where the copy is refracted, else the pass's.
      const copied = (): NodeValue => {
        const uv = refractedUV(viewportUV);
        return pointAt(uv, opaqueDepth().sample(inCopy(uv)).x, u.cameraProjectionInverse);
      };
      // the pass's target may be a fraction of the view's size: its point is filtered as the
      // colour is (water.frag.glsl's shoal_filteredBehindView: the four depth texels around it,
      // their points weighted bilinearly; the nearest texel's lies beside the pixel's), and with
      // behindGathers over those that hold one (at the shore the others hold nothing but the far
      // plane), the colour too, from the same reads
      let passRead: { point: NodeValue; colour: NodeValue } | null = null;
      const pass = (): { point: NodeValue; colour: NodeValue } => {
        if (passRead) return passRead;
        const uv = refractedUV(sampler!.uvNode);
        const texel = u.refractionTexel;
        const grid = uv.div(texel).sub(0.5);
        const f: NodeValue = fract(grid);
        const base = floor(grid).add(0.5).mul(texel);
        let point: NodeValue = vec4(0);
        let colour: NodeValue = vec4(0);
        for (const [cx, cy] of [[0, 0], [1, 0], [0, 1], [1, 1]] as const) {
          const at = base.add(texel.mul(vec2(cx, cy)));
          const depth = (sampler!.depthAt(at) as NodeValue).x;
          const bilinear = (cx ? f.x : float(1).sub(f.x)).mul(cy ? f.y : float(1).sub(f.y));
          const holds = depth.lessThan(1);
          // (with behindGathers, the texels that hold something only; the far plane's point is never weighed by 0: it may be infinite)
          point = point.add(select(holds.or(u.behindGathers.lessThan(0.5)), vec4(pointAt(at, depth, sampler!.projectionInverse), 1).mul(bilinear), vec4(0)));
          colour = colour.add(select(holds, vec4((sampler!.colorAt(at) as NodeValue).rgb, 1).mul(bilinear), vec4(0)));
        }
        const none = point.w.lessThan(1e-3);
        passRead = {
          point: select(none, pointAt(uv, (sampler!.depthAt(uv) as NodeValue).x, sampler!.projectionInverse), point.xyz.div(max(point.w, 1e-3))),
          colour: select(none.or(u.behindGathers.lessThan(0.5)), behind, colour.rgb.div(max(colour.w, 1e-3))),
        };
        return passRead;
      };
      const behindView = fromCopy(this.refractionReuses || !sampler ? copied() : null, () => pass().point);
      const path = select(length(behindView).lessThan(length(surfaceView)), float(0), distance(surfaceView, behindView));
      const absorbs = refracting.and(below.not()).and(u.behindDepthBound.greaterThan(0.5));
      if (sampler) behind = select(absorbs.and(u.behindGathers.greaterThan(0.5)), pass().colour, behind);
      behind = select(absorbs, n.shoal_waterAbsorbed!(behind, u.waterColor, n.shoal_waterTransmittance!(u.absorption, path, u.waterOpacity)), behind);
      transmittance = select(absorbs, float(1), transmittance);
    }
    // The soft shoreline's water depth and bare colour straight behind the surface (no ripple
    // offset): the copy's where the copy is refracted this frame, else the separate pass's
    let shore: { waterDepth: NodeValue; bare: NodeValue } | null = null;
    if (this.softShore) {
      const copied = this.refractionReuses || !sampler;
      // how deep under the plane a view-space point lies (every point of the plane has one offset along its normal)
      const up = (viewRotation as NodeValue).mul(planeNormal);
      const underPlane = (depth: NodeValue, point: NodeValue): NodeValue => select(depth.greaterThanEqual(1), float(1e20), dot(surfaceView.sub(point), up));
      // A separate pass at a fraction of the view's size clips away the land above the water, so
      // its texels at the shore hold nothing (read as deep water, a ring a texel wide stayed hard):
      // there the four texels around the pixel are read (water.frag.glsl's shoal_shoreDepths), and
      // one that holds nothing beside a bed within the fade's band (and, where the pixels around
      // see beds, within a texel and a half's change of depth) counts as land, at depth 0; the
      // bed's colour is taken over the texels that hold one. At the view's size the pass is read
      // at one texel, and its neighbours where that one holds nothing (below).
      let passRead: { waterDepth: NodeValue; bare: NodeValue } | null = null;
      const pass = (): { waterDepth: NodeValue; bare: NodeValue } => {
        if (passRead) return passRead;
        const uv = sampler!.uvNode as NodeValue;
        const centre = (sampler!.depthAt(uv) as NodeValue).x;
        const single = { waterDepth: underPlane(centre, pointAt(uv, centre, sampler!.projectionInverse)), bare: (sampler!.colorAt(uv) as NodeValue).rgb };
        const texel = u.refractionTexel;
        const grid = uv.div(texel).sub(0.5);
        const f: NodeValue = fract(grid);
        const base = floor(grid).add(0.5).mul(texel);
        let held: NodeValue = float(0);
        let heldDepths: NodeValue = float(0);
        let withLand: NodeValue = float(0);
        let shallowest: NodeValue = float(1e20);
        let colour: NodeValue = vec3(0);
        for (const [cx, cy] of [[0, 0], [1, 0], [0, 1], [1, 1]] as const) {
          const at = base.add(texel.mul(vec2(cx, cy)));
          const depth = (sampler!.depthAt(at) as NodeValue).x;
          const holds = depth.lessThan(1);
          const weight = (cx ? f.x : float(1).sub(f.x)).mul(cy ? f.y : float(1).sub(f.y));
          const water = select(holds, dot(surfaceView.sub(pointAt(at, depth, sampler!.projectionInverse)), up), float(0));
          const heldWeight = select(holds, weight, float(0));
          held = held.add(heldWeight);
          heldDepths = heldDepths.add(heldWeight.mul(water));
          withLand = withLand.add(weight.mul(water));
          shallowest = select(holds, min(shallowest, water), shallowest);
          colour = colour.add((sampler!.colorAt(at) as NodeValue).rgb.mul(heldWeight));
        }
        const none = held.lessThan(1e-3);
        const heldDepth = select(none, float(1e20), heldDepths.div(max(held, 1e-3)));
        const texelsPerPixel: NodeValue = fwidth(uv).div(texel);
        const perTexel = fwidth(heldDepth).div(max(max(texelsPerPixel.x, texelsPerPixel.y), 1e-6));
        const band = max(u.shorelineWidth, length(fwidth(ground)).mul(SHORE_FADE_PIXELS));
        const land = shallowest.lessThan(min(perTexel.mul(1.5), band));
        // At the view's size, a texel that holds nothing under a water pixel is land just above the
        // surface the water won the depth test over, or nothing (water.frag.glsl's
        // shoal_landBeside): where a bank beside it rises to the surface (the next texel's bed
        // within the band, the one after at least half as deep again) it is that land, at depth 0,
        // in that bed's colour
        const texelWater = (at: NodeValue): NodeValue => {
          const depth = (sampler!.depthAt(at) as NodeValue).x;
          return select(depth.lessThan(1), dot(surfaceView.sub(pointAt(at, depth, sampler!.projectionInverse)), up), float(1e20));
        };
        let beside: NodeValue = band;
        let besideColour: NodeValue = single.bare;
        for (const along of [vec2(-1, 0), vec2(1, 0), vec2(0, -1), vec2(0, 1)]) {
          const at = uv.add(texel.mul(along));
          const next = texelWater(at);
          const after = texelWater(uv.add(texel.mul(along).mul(2)));
          const rises = next.lessThan(beside).and(after.lessThan(1e19)).and(after.greaterThanEqual(next.mul(1.5)));
          besideColour = select(rises, (sampler!.colorAt(at) as NodeValue).rgb, besideColour);
          beside = select(rises, next, beside);
        }
        const landBeside = u.behindClipped.greaterThan(0.5).and(single.waterDepth.greaterThan(1e19)).and(beside.lessThan(band));
        const gathers = u.behindGathers.greaterThan(0.5);
        passRead = {
          waterDepth: select(gathers, select(land, withLand, heldDepth), select(landBeside, float(0), single.waterDepth)),
          bare: select(gathers, select(none, single.bare, colour.div(max(held, 1e-3))), select(landBeside, besideColour, single.bare)),
        };
        return passRead;
      };
      const waterDepth = fromCopy(copied ? copiedWaterDepth(underPlane) : null, () => pass().waterDepth);
      const bare = fromCopy(copied ? opaqueCopy().sample(inCopy(viewportUV)).rgb : null, () => pass().bare);
      shore = { waterDepth, bare };
    }
    const sky = skyAlong(n.shoal_waterReflectedRay!(facing, toEye, planeNormal, below));
    // no mirror drawn from below (nothing on the water's side of the plane): with absorption every
    // reflected ray runs on through deep water, as the drawn mirror gives where it shows nothing
    const unmirrored: NodeValue = this.absorbing ? select(below, u.waterColor, sky) : sky;
    let reflected: NodeValue = unmirrored;
    if (this.reflectionSampler) {
      const sampler = this.reflectionSampler;
      const mirrorUV = n.shoal_edgeSafeUV!(sampler.uvNode, offset, u.reflectionTexel, margin);
      const mirrored = sampler.sample(mirrorUV, below) as NodeValue;
      let fromMirror: NodeValue = mirrored.rgb;
      if (this.absorbing && sampler.depthAt) {
        // From below (water.frag.glsl): what the mirror shows crossed the water to the surface over
        // its own distance (its depth, unprojected); where it shows nothing, deep water for ever
        const depth = (sampler.depthAt(mirrorUV) as NodeValue).x;
        const met = n.shoal_viewFromDepth!(down(mirrorUV), depth, u.behindNdcFromDepth, sampler.depthUnproject);
        const absorbed = n.shoal_waterAbsorbed!(fromMirror, u.waterColor, n.shoal_waterTransmittance!(u.absorption, distance(met, positionWorld), 0));
        fromMirror = select(below.and((sampler.depthBound as NodeValue).greaterThan(0.5)), select(depth.lessThan(1), absorbed, u.waterColor), fromMirror);
      }
      reflected = select(u.reflectionSource.greaterThan(0.5), fromMirror, unmirrored);
    }
    if (this.screenSpace) {
      const depth = opaqueDepth();
      const depthMap = { sample: (uv: NodeValue) => depth.sample(inCopy(down(uv))) };
      const found = n.shoal_screenSpaceReflection!(toEyeVarying.negate(), reflect(toEye.negate(), planeNormal), viewRotation, cameraProjectionMatrix, depthMap, u.screenNdcFromDepth, 1, u.screenRayReach, 0.05);
      const onScreen = opaqueCopy().sample(inCopy(n.shoal_edgeSafeUV!(down(found.xy), offset, u.screenTexel, margin))).rgb;
      reflected = select(u.reflectionSource.greaterThan(1.5), select(found.z.greaterThan(0), mix(sky, onScreen, found.z), sky), reflected);
    }
    const exact = this.fresnelMode === 'exact';
    let shaded = n.shoal_waterShade!(facing, toEye, planeNormal, below, u.ior, exact, reflected, behind, transmittance, u.waterColor, sun, u.sunColor, u.specularStrength, u.shininess, ripple.w);
    if (this.absorbing) {
      // from below, all the surface shows reaches the eye through the water between them (an
      // orthographic camera's eye is its plane: the distance is along its axis)
      const eyePath = select(u.orthographic.greaterThan(0.5), surfaceView.z.negate(), length(surfaceView));
      shaded = select(below, n.shoal_waterAbsorbed!(shaded, u.waterColor, n.shoal_waterTransmittance!(u.absorption, eyePath, 0)), shaded);
    }
    if (shore) {
      const { waterDepth, bare } = shore;
      // The soft shoreline (water.frag.glsl): where the bed seen straight behind the surface (no
      // ripple offset) lies less than shorelineWidth below it, the water fades into that bed seen
      // without it; far away over at least eight pixels' change of depth (capped at the pixel's own
      // size on the surface, a 45° bank). From below the line stays hard.
      const perPixel = min(fwidth(waterDepth), length(fwidth(ground)));
      const fade = smoothstep(0, max(u.shorelineWidth, perPixel.mul(SHORE_FADE_PIXELS)), waterDepth);
      let soft: NodeValue = mix(bare, shaded, fade);
      // foam in patches across the band (water/shore-foam.glsl), a white surface lit by the sun and the sky
      const foamLit = u.sunColor.mul(max(dot(planeNormal, sun), 0)).add(skyAlong(planeNormal).mul(0.5)).mul(0.85);
      soft = select(u.shoreFoam.greaterThan(0), mix(soft, foamLit, n.shoal_shoreFoam!(q, clock.y, float(1).sub(fade), footprint, u.shoreFoam)), soft);
      shaded = select(refracting.and(below.not()).and(u.behindDepthBound.greaterThan(0.5)), soft, shaded);
    }
    this.colorNode = shaded;
    this.needsUpdate = true;
  }

  /**
   * Frees the material and the copies of the opaque pass its refraction made: three's
   * ViewportTextureNode (r187) has no dispose of its own and keeps its textures (the default one
   * and one per render target drawn into) out of reach, so the ones seen in use are disposed here.
   */
  override dispose(): void {
    for (const node of [this.viewportCopy, this.depthCopy]) {
      node?.defaultFramebuffer?.dispose();
      node?.value.dispose();
    }
    for (const texture of this.copyTextures) texture.dispose();
    this.viewportCopy = this.depthCopy = null;
    this.copyTextures.clear();
    super.dispose();
  }

  /**
   * The node that copies the opaque pass (made once, for the material's life: a new one per
   * rebuild would keep a texture each): the 'reuse' refraction, the screen-space reflection and
   * the underwater view sample it, so three copies once where the first of them draws.
   */
  opaqueCopyNode(): NodeValue {
    return (this.viewportCopy ??= this.gatedCopy(viewportTexture(screenUV) as NodeValue));
  }

  /** And of its depth: a depth texture of its own (three shares one among all such nodes otherwise), freed with the material. */
  opaqueDepthNode(): NodeValue {
    return (this.depthCopy ??= this.gatedCopy((viewportDepthTexture as (...args: unknown[]) => NodeValue)(screenUV, null, new DepthTexture(1, 1)) as NodeValue));
  }

  /**
   * A copy node that copies (three does it before the first draw that samples it, once per
   * render) only where its texture for this render's target cannot be kept: keepsOpaqueCopy says
   * the view is unchanged, this texture was copied since it last changed (a generation per view
   * change; a target or canvas never copied has none), and it has the size the copy would have.
   * Its clones (each `.sample()` makes one, sharing the textures) are gated alike. (three runs
   * one updateBefore per texture per render, keyed by the texture, so which node of a texture
   * copies depends on the graph's order: with absorption, the depth sampled through clones only,
   * none copied on a kept frame with or without this, measured; it keeps any order right.)
   */
  private gatedCopy(node: NodeValue): NodeValue {
    const copying = node as unknown as { updateBefore(frame: NodeFrame): unknown; clone(): NodeValue; value: CopiedTexture };
    const copy = copying.updateBefore.bind(copying);
    const cloneOf = copying.clone.bind(copying);
    copying.updateBefore = (frame: NodeFrame): unknown => {
      const texture = copying.value; // this render's target's (three's updateReference ran first)
      if (this.keepsOpaqueCopy?.(frame) === true && this.copiedIn.get(texture) === this.copyGeneration && copySized(frame, texture)) {
        this.opaqueCopyKeptNow = true;
        return undefined;
      }
      const done = copy(frame);
      this.copiedIn.set(copying.value, this.copyGeneration);
      this.opaqueCopyTakenNow = true;
      return done;
    };
    copying.clone = (): NodeValue => this.gatedCopy(cloneOf());
    return node;
  }


  /** Notes the textures the copies of the opaque pass drew into this frame (WaterSystem calls it after each draw), for dispose(). */
  noteCopies(): void {
    if (this.viewportCopy) this.copyTextures.add(this.viewportCopy.value);
    if (this.depthCopy) this.copyTextures.add(this.depthCopy.value);
  }
}
