// The procedural terrain for WebGPURenderer: createTerrain's options, errors and shape (Novén
// 2017, eq 9: a Gaussian whose amplitude and spreads the noise varies), displaced and shaded with
// the TSL generated from the GLSL chunks as glsl/terrain.vert.glsl and terrain.frag.glsl do for
// WebGLRenderer: the grid moved to shoal_terrainHeight, its normal from the height's gradient,
// the fine bump and colour from shoal_fbmGrad, lit by the paper's Phong (eqs 14–15) under the
// shared sun, in three's shadows. A static shape's heights are computed once (TerrainHeightCompute,
// bakeHeights) or per vertex; heightAt and raycasts are the WebGL terrain's (terrainQueries.ts).
import { Box3, LightingModel, Matrix3, Mesh, NodeMaterial, PlaneGeometry, Plane, Sphere, Vector2, Vector3, type Camera, type Intersection, type Raycaster } from 'three/webgpu';
import { abs, cameraPosition, diffuseColor, float, fwidth, length, max, mix, modelNormalMatrix, modelWorldMatrix, normalize, positionGeometry, select, uniform, varying, vec2, vec3, vec4 } from 'three/tsl';
import { placeSurface } from '../surfacePlane.js';
import { checkNumber } from '../options.js';
import { resolveTerrainOptions, type TerrainOptions } from '../terrainOptions.js';
import type { TerrainUniforms } from '../TerrainMaterial.js';
import { raycastTerrain, terrainHeightAt } from '../terrainQueries.js';
import { shapeBounds, terrainParameters } from '../terrainSurface.js';
import type { WaterEnvironment } from '../WaterEnvironment.js';
import { shoalNodes, shoalNodesByOctaves } from './nodes.generated.js';
import type { UniformValue, WaterNodeMaterial } from './WaterNodeMaterial.js';
import { TerrainHeightCompute } from './TerrainHeightCompute.js';
import { copyKeepingProxy } from '../terrainCopy.js';

type NodeValue = any;
type NodeFunction = (...args: unknown[]) => NodeValue;

/** The terrain's uniforms (TSL uniform nodes; `.value` as WebGL TerrainMaterial's), by the same names. */
type NamedKeys<T> = keyof { [K in keyof T as string extends K ? never : number extends K ? never : K]: T[K] };
export type TerrainNodeUniforms = { [K in Exclude<NamedKeys<TerrainUniforms>, 'shoalHeights' | 'shoalGridColumns'>]: UniformValue<TerrainUniforms[K]['value']> };

/**
 * In three's shadows (receiveShadow): the product of every shadow-casting light's shadow here, as
 * the WebGL terrain's getShadowMask() gives it, then the paper's Phong under the sun with its
 * direct light so masked. The lights' own colours and directions are not used: the terrain is lit
 * by the shared sun (as on WebGL).
 */
class SunShadowLighting extends LightingModel {
  private readonly mask: NodeValue = float(1).toVar('shoalShadowMask');

  constructor(private readonly shade: (mask: NodeValue) => NodeValue) {
    super();
  }

  override direct(input: Parameters<LightingModel['direct']>[0], builder: Parameters<LightingModel['direct']>[1]): void {
    // (a light keeps its shadow node once any receiver was built: only a receiver takes it)
    const shadow = (input.lightNode as unknown as { shadowNode: NodeValue }).shadowNode;
    if (shadow !== null && (builder as unknown as { object: { receiveShadow: boolean } }).object.receiveShadow) this.mask.mulAssign(shadow);
  }

  override finish(builder: Parameters<LightingModel['finish']>[0]): void {
    (builder as unknown as { context: { outgoingLight: NodeValue } }).context.outgoingLight.rgb.assign(this.shade(this.mask));
  }
}

/** The terrain's material for WebGPURenderer: every shape and look value a live uniform. */
export class TerrainNodeMaterial extends NodeMaterial {
  readonly uniforms: TerrainNodeUniforms;

  /** The heights computed once for the grid it draws (bakeHeights), or null: per vertex. */
  readonly heightCompute: TerrainHeightCompute | null;
  /** 1 for an orthographic camera, whose one view direction (towards the viewer) is `viewDirection`; set before each draw. */
  readonly view = { orthographic: uniform(0), viewDirection: uniform(new Vector3(0, 0, 1)) };

  /**
   * `grid`: the geometry whose heights to compute once (bakeHeights), or null to compute them per
   * vertex. `shared`: another material's uniform nodes to use instead of new ones, so a live change
   * reaches both (the reflection's stand-in takes its terrain's).
   */
  constructor(values: TerrainUniforms, octaves: number, grid: PlaneGeometry | null = null, shared: TerrainNodeUniforms | null = null) {
    super();
    this.name = 'ShoalTerrainNodeMaterial';
    const u: Record<string, NodeValue> = shared ? { ...shared } : {};
    if (!shared) for (const [name, { value }] of Object.entries(values)) if (name !== 'shoalHeights' && name !== 'shoalGridColumns') u[name] = uniform(value as never);
    this.uniforms = u as TerrainNodeUniforms;
    const n = shoalNodes as Record<string, NodeFunction>;
    const fbmGrad = (shoalNodesByOctaves as Record<number, Record<string, NodeFunction>>)[octaves]!.shoal_fbmGrad!;

    // vertex: the grid displaced to the height, its normal from the gradient (h = (height, ∂x, ∂z)),
    // computed once for a static shape or here per vertex
    this.heightCompute = grid ? new TerrainHeightCompute(grid, u) : null;
    const h = this.heightCompute ?? n.shoal_terrainHeight!(positionGeometry.xz, u.center, u.sigma, u.amplitude, u.base, u.noiseStrength, u.noiseScale, u.seed);
    const displaced = vec3(positionGeometry.x, positionGeometry.y.add(h.x), positionGeometry.z);
    this.positionNode = displaced;
    const world = (modelWorldMatrix as NodeValue).mul(vec4(displaced, 1));
    const local: NodeValue = varying(displaced);
    const worldPosition: NodeValue = varying(world.xyz);
    // the normal matrix (inverse transpose), so a non-uniformly scaled terrain keeps its normals
    const worldNormal: NodeValue = varying((modelNormalMatrix as NodeValue).mul(vec3(h.y.negate(), 1, h.z.negate())));
    const axisX: NodeValue = varying((modelWorldMatrix as NodeValue).mul(vec4(1, 0, 0, 0)).xyz);
    const axisZ: NodeValue = varying((modelWorldMatrix as NodeValue).mul(vec4(0, 0, 1, 0)).xyz);

    // fragment: colour by height with noise, the fine bump, Phong under the sun
    const detail = fbmGrad(vec3(local.xz.mul(u.colorNoiseScale), u.seed), 2, 0.5);
    const albedo = n.shoal_terrainColor!(worldPosition.y, u.shoreHeight, u.shoreBlend, float(0.45).mul(detail.x), u.grassColor, u.mudColor, u.sandColor);
    const gradient = detail.yz.mul(u.detailStrength.mul(u.colorNoiseScale));
    const bump = axisX.mul(gradient.x).add(axisZ.mul(gradient.y));
    const normal = n.shoal_perturbNormal!(normalize(worldNormal), bump.negate());
    // towards the eye: from the point to the camera, or an orthographic camera's one direction
    const toEye = select(this.view.orthographic.greaterThan(0.5), this.view.viewDirection, normalize((cameraPosition as NodeValue).sub(worldPosition)));
    // the sun's direct light, masked by shadows and (with caustics) focused by the water above
    this.shade = (mask: NodeValue): NodeValue => {
      const direct = u.sunColor.mul(mask).mul(this.causticsLight ?? 1);
      return n.shoal_phong!(normal, normalize(u.sunDirection), toEye, albedo, albedo, vec3(0.03), 24, u.ambientColor, direct, direct);
    };
    this.fromWater = varying(world.xyz.sub(this.caustics.origin));
    // unshadowed where the scene has no lights; in their shadows where it does (SunShadowLighting)
    this.colorNode = this.shade(float(1));
    this.composed.set(null, { light: null, color: this.colorNode });
    this.lights = true;
    this.fog = true;
  }

  private readonly shade: (mask: NodeValue) => NodeValue;

  /**
   * The water whose ripples focus the sun here (Terrain.setCaustics), followed before each draw:
   * its plane's frame (along x, normal, along z) and origin, its square (world offsets to its own
   * coordinates, half its side), its clock and ripples; `strength` from even light (0) to focused (1).
   */
  readonly caustics = {
    planeFrame: uniform(new Matrix3()),
    toSurface: uniform(new Matrix3()),
    origin: uniform(new Vector3()),
    rippleOrigin: uniform(new Vector2()),
    halfSize: uniform(0),
    time: uniform(0),
    rippleScale: uniform(1),
    rippleSpeed: uniform(0),
    ripplePeriod: uniform(1),
    normalStrength: uniform(0),
    ior: uniform(1.333),
    strength: uniform(1),
  };

  /**
   * The water whose ripples focus the sun here (Terrain.setCaustics), or null. On the material, so a
   * terrain and its clones (which share it) follow one water.
   */
  causticsWater: CausticsWater | null = null;

  /** The point's world offset from the water's origin, from the vertex stage (small numbers, as on WebGL). */
  private readonly fromWater: NodeValue;
  /** The caustics' factor on the sun's direct light, or null (none); built for `causticsOctaves`. */
  private causticsLight: NodeValue | null = null;
  private causticsOctaves: number | null = null;
  /** The shading composed for each octave count (null: none), so turning caustics off and on again builds nothing new. */
  private readonly composed = new Map<number | null, { light: NodeValue | null; color: NodeValue }>();

  /**
   * Caustics with the water's octave count (an integer in [1, 6]), or none (null): the shading is
   * composed again, as terrain.frag.glsl's SHOAL_CAUSTICS block computes them
   * (caustics/caustics.glsl): 1 above the plane and outside the water's square, faded towards 1 by
   * `strength`. Terrain.setCaustics calls it; the octaves follow the water's at each draw.
   */
  useCaustics(octaves: number | null): void {
    if (octaves !== null) checkNumber('TerrainNodeMaterial.useCaustics', 'octaves', octaves, { min: 1, max: 6, integer: true });
    if (octaves === this.causticsOctaves) return;
    let composed = this.composed.get(octaves);
    if (!composed) {
      // (the shading without caustics, null, is composed in the constructor)
      this.causticsLight = this.causticsNode(octaves!);
      composed = { light: this.causticsLight, color: this.shade(float(1)) };
      this.composed.set(octaves, composed);
    }
    this.causticsOctaves = octaves;
    this.causticsLight = composed.light;
    this.colorNode = composed.color;
    this.needsUpdate = true;
  }

  private causticsNode(octaves: number): NodeValue {
    const n = shoalNodes as Record<string, NodeFunction>;
    const causticsOf = (shoalNodesByOctaves as Record<number, Record<string, NodeFunction>>)[octaves]!.shoal_caustics!;
    const c: Record<string, NodeValue> = this.caustics;
    // v · M is (v · M's columns): the offset in the plane's frame, and the sun in it
    const inPlane = this.fromWater.mul(c.planeFrame);
    const depth = inPlane.y.negate();
    const onSurface = c.toSurface.mul(this.fromWater);
    const inside = depth.greaterThan(0).and(max(abs(onSurface.x), abs(onSurface.z)).lessThanEqual(c.halfSize));
    const ground = inPlane.xz.add(c.rippleOrigin);
    const clock = n.shoal_rippleClock!(c.time, c.rippleSpeed, c.ripplePeriod);
    const q = ground.mul(c.rippleScale).add(vec2(clock.x, 0));
    const sun = (normalize(this.uniforms.sunDirection as NodeValue) as NodeValue).mul(c.planeFrame);
    const light = causticsOf(q, clock.y, c.normalStrength.mul(c.rippleScale), length(fwidth(ground)).mul(c.rippleScale), depth.mul(c.rippleScale), sun, c.ior);
    return select(inside, mix(float(1), light, c.strength), float(1));
  }

  /** Without lights in the scene, the unshadowed shading (a lit node material would start from black). */
  override setupOutgoingLight() {
    return diffuseColor.rgb;
  }

  /** A model per build (its mask is that program's variable). */
  override setupLightingModel() {
    return new SunShadowLighting(this.shade) as never;
  }

  override dispose(): void {
    this.heightCompute?.dispose();
    super.dispose();
  }
}

/** What the terrain reads of a WebGPU WaterSystem for its caustics (its surface, square and ripples). */
export interface CausticsWater {
  readonly surface: Mesh;
  readonly size: number;
  readonly material: WaterNodeMaterial;
}

/** A WaterSystem of '@shoal/three/webgpu': its material a node material with the ripples' uniforms. */
function isNodeWater(water: unknown): water is CausticsWater {
  const w = water as Partial<CausticsWater> | null;
  return typeof w === 'object' && w !== null && typeof w.size === 'number' && (w.surface as { isMesh?: boolean } | undefined)?.isMesh === true &&
    (w.material as { isNodeMaterial?: boolean } | undefined)?.isNodeMaterial === true && w.material!.uniforms?.rippleScale !== undefined;
}

const _plane = new Plane();
const _eye = new Vector3();

/** The procedural terrain mesh for WebGPURenderer, with bounds that cover every displacement. */
export class Terrain extends Mesh<PlaneGeometry, TerrainNodeMaterial> {
  readonly size: number;
  readonly segments: number;
  /** The sun it is lit by (shared when one was given). */
  readonly environment: WaterEnvironment;
  /** The coarser copy a reflection draws instead (reflectionSegments), or null. */
  readonly reflectionProxy: Mesh<PlaneGeometry, TerrainNodeMaterial> | null = null;

  constructor(options: TerrainOptions = {}) {
    const { uniforms, size, segments, octaves, environment, bake, reflectionSegments } = resolveTerrainOptions(options);
    const grid = new PlaneGeometry(size, size, segments, segments).rotateX(-Math.PI / 2);
    super(grid, new TerrainNodeMaterial(uniforms, octaves, bake ? grid : null));
    this.name = 'ShoalTerrain';
    this.size = size;
    this.segments = segments;
    this.environment = environment;
    if (reflectionSegments !== null) {
      // the same shape on a coarser grid, drawn by nothing but Shoal's mirror (its ReflectionProxies);
      // a material of its own when the fine grid's heights are computed once (they are the fine grid's)
      const material = bake ? new TerrainNodeMaterial(uniforms, octaves, null, this.material.uniforms) : this.material;
      this.reflectionProxy = new Mesh(new PlaneGeometry(size, size, reflectionSegments, reflectionSegments).rotateX(-Math.PI / 2), material);
      this.reflectionProxy.name = 'ShoalTerrain.reflection';
      this.reflectionProxy.layers.mask = 0;
      this.add(this.reflectionProxy);
      this.userData.shoalReflectionProxy = this.reflectionProxy;
    } else {
      // drawn whole by a mirror, not thinned as a user's grid would be (GridStandIns): the baked heights are per vertex of this grid
      this.userData.shoalReflectionProxy = null;
    }
    this.updateBounds();
    this.onBeforeRender = (_renderer, _scene, camera) => this.viewFrom(camera);
    if (this.reflectionProxy) this.reflectionProxy.onBeforeRender = this.onBeforeRender;
  }

  /**
   * A clone draws as its source: the same geometry and material (three's clone shares them), shape,
   * sun and reflection stand-in (copied with the children); not the default terrain its
   * constructor began as.
   */
  override copy(source: this, recursive?: boolean): this {
    const proxy = copyKeepingProxy(this, source, recursive, () => super.copy(source, recursive)) as Mesh<PlaneGeometry, TerrainNodeMaterial> | null;
    const self = this as { size: number; segments: number; environment: WaterEnvironment; reflectionProxy: Mesh<PlaneGeometry, TerrainNodeMaterial> | null };
    self.size = source.size;
    self.segments = source.segments;
    self.environment = source.environment;
    self.reflectionProxy = proxy;
    if (proxy) proxy.onBeforeRender = this.onBeforeRender;
    return this;
  }

  /**
   * Lights the bed under `water` (a WaterSystem of '@shoal/three/webgpu') with caustics, as the
   * WebGL Terrain.setCaustics does: the sun as the water's ripples focus it
   * (caustics/caustics.glsl, through the same generated TSL), `strength` in [0, 1] of the way from
   * even light (0) to that (1), where the bed lies below the water's plane within its square. The
   * ripples are the water's own, followed at each draw (plane, clock, scale, speed, normal
   * strength, octaves and index). `null` turns them off. A clone shares this terrain's material,
   * and with it these caustics and their water. The coarser copy the mirror from above draws
   * (which shows nothing below the plane) has none with baked heights, the default; with
   * bakeHeights false it shares this material, caustics included.
   */
  setCaustics(water: CausticsWater | null, strength = 1): void {
    const owner = 'Terrain.setCaustics';
    if (water !== null && !isNodeWater(water)) {
      const webgl = typeof water === 'object' && (water as { surface?: { material?: { uniforms?: { rippleScale?: unknown } } } }).surface?.material?.uniforms?.rippleScale !== undefined;
      throw new TypeError(`${owner}: water must be a WaterSystem of '@shoal/three/webgpu' (WebGPURenderer's) or null, got ${webgl ? "WebGLRenderer's WaterSystem (import it from '@shoal/three/webgpu')" : water === undefined ? 'undefined' : typeof water}`);
    }
    this.material.caustics.strength.value = checkNumber(owner, 'strength', strength, { min: 0, max: 1 });
    this.material.causticsWater = water;
    this.material.useCaustics(water === null ? null : water.material.octaves);
  }

  /** Before each draw with caustics: the water's plane, square, clock and ripples, as it places itself for this camera. */
  private followCaustics(camera: Camera): void {
    const water = this.material.causticsWater;
    if (!water) return;
    const c = this.material.caustics;
    const w = water.material.uniforms;
    // the ripples' octaves are the water's (its fbm), not the terrain's colour noise's
    this.material.useCaustics(water.material.octaves);
    water.surface.updateWorldMatrix(true, false);
    const world = water.surface.matrixWorld;
    placeSurface(world, camera, w.rippleScale.value, _plane, c.planeFrame.value, _eye, c.rippleOrigin.value);
    c.origin.value.setFromMatrixPosition(world);
    // world offsets → the surface's own (x, z), to keep the caustics within its square
    c.toSurface.value.setFromMatrix4(world).invert();
    c.halfSize.value = water.size / 2;
    c.time.value = w.time.value;
    c.rippleScale.value = w.rippleScale.value;
    c.rippleSpeed.value = w.rippleSpeed.value;
    c.ripplePeriod.value = w.ripplePeriod.value;
    c.normalStrength.value = w.normalStrength.value;
    c.ior.value = w.ior.value;
  }

  /** The view the lighting needs from this draw's camera (an orthographic one has one direction). */
  private viewFrom(camera: Camera): void {
    this.followCaustics(camera);
    const proxy = this.reflectionProxy?.material;
    for (const material of proxy && proxy !== this.material ? [this.material, proxy] : [this.material]) {
      const orthographic = (camera as { isOrthographicCamera?: boolean }).isOrthographicCamera === true;
      material.view.orthographic.value = orthographic ? 1 : 0;
      if (orthographic) material.view.viewDirection.value.setFromMatrixColumn(camera.matrixWorld, 2).normalize();
    }
  }

  /** Sets the geometry's bounds to cover every height the shape can reach (call again after changing amplitude, base or noiseStrength). */
  updateBounds(): void {
    const box = shapeBounds(terrainParameters(this.material.uniforms as unknown as TerrainUniforms), this.size, new Box3());
    for (const geometry of [this.geometry, this.reflectionProxy?.geometry]) {
      if (!geometry) continue;
      geometry.boundingBox = box.clone();
      geometry.boundingSphere = box.getBoundingSphere(new Sphere());
    }
  }

  /** The world height of the surface above the world point (x, z), in float64 (see the WebGL Terrain's heightAt). */
  heightAt(x: number, z: number): number {
    return terrainHeightAt(this, x, z);
  }

  /** Rays meet the displaced surface (see the WebGL Terrain's raycast). */
  override raycast(raycaster: Raycaster, intersects: Intersection[]): void {
    raycastTerrain(this, raycaster, intersects);
  }

  override dispose(): void {
    this.geometry.dispose();
    this.reflectionProxy?.geometry.dispose();
    if (this.reflectionProxy && this.reflectionProxy.material !== this.material) this.reflectionProxy.material.dispose();
    this.material.dispose();
    this.removeFromParent();
  }
}

/** A Terrain for WebGPURenderer (createTerrain's options). */
export function createTerrain(options: TerrainOptions = {}): Terrain {
  return new Terrain(options);
}
