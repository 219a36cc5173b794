// The procedural terrain for WebGPURenderer: createTerrain's options, errors and shape (Novén
// 2017, eq 9: a Gaussian whose amplitude and spreads the noise varies), displaced and shaded with
// the TSL generated from the GLSL chunks as glsl/terrain.vert.glsl and terrain.frag.glsl do for
// WebGLRenderer: the grid moved to shoal_terrainHeight, its normal from the height's gradient,
// the fine bump and colour from shoal_fbmGrad, lit by the paper's Phong (eqs 14–15) under the
// shared sun, in three's shadows. A static shape's heights are computed once (TerrainHeightCompute,
// bakeHeights) or per vertex; heightAt and raycasts are the WebGL terrain's (terrainQueries.ts).
import { Box3, LightingModel, Mesh, NodeMaterial, PlaneGeometry, Sphere, Vector3, type Camera, type Intersection, type Raycaster } from 'three/webgpu';
import { cameraPosition, diffuseColor, float, modelNormalMatrix, modelWorldMatrix, normalize, positionGeometry, select, uniform, varying, vec3, vec4 } from 'three/tsl';
import { checkNumber } from '../options.js';
import { resolveTerrainOptions, type TerrainOptions } from '../terrainOptions.js';
import type { TerrainUniforms } from '../TerrainMaterial.js';
import { raycastTerrain, terrainHeightAt } from '../terrainQueries.js';
import { shapeBounds, terrainParameters } from '../terrainSurface.js';
import type { WaterEnvironment } from '../WaterEnvironment.js';
import { shoalNodes, shoalNodesByOctaves } from './nodes.generated.js';
import type { UniformValue } from './WaterNodeMaterial.js';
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

  /** `grid`: the geometry whose heights to compute once (bakeHeights), or null to compute them per vertex. */
  constructor(values: TerrainUniforms, octaves: number, grid: PlaneGeometry | null = null) {
    super();
    this.name = 'ShoalTerrainNodeMaterial';
    const u: Record<string, NodeValue> = {};
    for (const [name, { value }] of Object.entries(values)) if (name !== 'shoalHeights' && name !== 'shoalGridColumns') u[name] = uniform(value as never);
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
    const shade = (mask: NodeValue): NodeValue => {
      const direct = u.sunColor.mul(mask);
      return n.shoal_phong!(normal, normalize(u.sunDirection), toEye, albedo, albedo, vec3(0.03), 24, u.ambientColor, direct, direct);
    };
    // unshadowed where the scene has no lights; in their shadows where it does (SunShadowLighting)
    this.colorNode = shade(float(1));
    this.shade = shade;
    this.lights = true;
    this.fog = true;
  }

  private readonly shade: (mask: NodeValue) => NodeValue;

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
      const material = bake ? new TerrainNodeMaterial(uniforms, octaves) : this.material;
      this.reflectionProxy = new Mesh(new PlaneGeometry(size, size, reflectionSegments, reflectionSegments).rotateX(-Math.PI / 2), material);
      this.reflectionProxy.name = 'ShoalTerrain.reflection';
      this.reflectionProxy.layers.mask = 0;
      this.add(this.reflectionProxy);
      this.userData.shoalReflectionProxy = this.reflectionProxy;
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
   * Caustics are WebGLRenderer's so far (its Terrain.setCaustics): `null` (none) is taken, a water
   * refused with a RangeError; `strength` is checked as there.
   */
  setCaustics(water: object | null, strength = 1): void {
    checkNumber('Terrain.setCaustics', 'strength', strength, { min: 0, max: 1 });
    if (water !== null) throw new RangeError("Terrain.setCaustics: caustics are not on WebGPURenderer yet (WebGLRenderer's Terrain has them): pass null here");
  }

  /** The view the lighting needs from this draw's camera (an orthographic one has one direction). */
  private viewFrom(camera: Camera): void {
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
