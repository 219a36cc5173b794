import { Box3, Color, DoubleSide, BackSide, Matrix3, Matrix4, Mesh, PlaneGeometry, Ray, Sphere, Vector2, Vector3, type Intersection, type Raycaster, type WebGLRenderer } from 'three';
import { terrainGradient, terrainHeight } from '@shoal/reference/terrain';
import { WATER_DEFAULTS } from '@shoal/shaders';
import { checkBoolean, checkColor, checkKnownKeys, checkNumber, checkOptionsObject, checkVector2 } from './options.js';
import { TerrainHeightBake } from './passes/TerrainHeightBake.js';
import { TerrainMaterial, type TerrainUniforms } from './TerrainMaterial.js';
import { firstCrossing, marchStep, shapeBounds, terrainParameters } from './terrainSurface.js';
import { createTerrainShadowMaterials } from './TerrainShadowMaterials.js';
import { environmentFrom, type WaterEnvironment } from './WaterEnvironment.js';

export interface TerrainOptions {
  /** Any number in [-1000, 1000]: picks the noise (the paper's "one number changes the look"). Default 1. */
  seed?: number;
  /** Noise on the Gaussian's amplitude and spreads, in [0, 4] (0: a perfect Gaussian). Default 0.45. */
  noiseStrength?: number;
  /** Gaussian amplitude A in world units, in [-1e4, 1e4]; negative makes a valley. Default -7. */
  amplitude?: number;
  /** Spreads (σx, σz), each in [1e-4, 1e6] world units. Default [26, 20]. */
  sigma?: [number, number] | Vector2;
  /** Centre (x0, z0) of the Gaussian. Default [0, 0]. */
  center?: [number, number] | Vector2;
  /** Height far from the centre. Default 2.5. */
  base?: number;
  /** Noise frequency, features per world unit, > 0. Default 0.035. */
  noiseScale?: number;
  /** Side of the square grid in world units, > 0. Default 160. */
  size?: number;
  /** Grid cells per side, an integer in [1, 2048]. Default 192. */
  segments?: number;
  /**
   * Grid cells per side of a coarser copy that a water's reflection draws instead (a rippled,
   * half-resolution mirror needs less detail), an integer in [1, segments]; null: the reflection
   * draws the terrain itself. Default null.
   */
  reflectionSegments?: number | null;
  /**
   * Compute the heights once, on the GPU, and fetch them per vertex instead of evaluating the noise
   * in every vertex of every pass; baked again when a shape uniform (seed, amplitude, base,
   * noiseStrength, noiseScale, center, sigma) changes. The same float32 heights either way. Needs
   * float render targets (EXT_color_buffer_float); without them the terrain computes per vertex.
   * Default true.
   */
  bakeHeights?: boolean;
  /** Height where mud turns to grass. Default 0.6. */
  shoreHeight?: number;
  /** Half-width of the mud/grass blend, > 0. Default 0.6. */
  shoreBlend?: number;
  /** Frequency of the colour and bump noise, > 0. Default 0.15. */
  colorNoiseScale?: number;
  /** Height of the fine bump in world units, in [0, 10]. Default 0.15. */
  detailStrength?: number;
  /** Octaves of the colour/bump noise, 1–6. Default 3. */
  octaves?: number;
  grassColor?: Color | number | string;
  mudColor?: Color | number | string;
  sandColor?: Color | number | string;
  sunDirection?: Vector3 | [number, number, number];
  sunColor?: Color | number | string;
  /** The shared sun (for example `sky.environment`) instead of sunDirection and sunColor. */
  environment?: WaterEnvironment;
  ambientColor?: Color | number | string;
}

export const TERRAIN_DEFAULTS = {
  seed: 1,
  noiseStrength: 0.45,
  amplitude: -7,
  sigma: [26, 20] as [number, number],
  center: [0, 0] as [number, number],
  base: 2.5,
  noiseScale: 0.035,
  size: 160,
  segments: 192,
  reflectionSegments: null as number | null,
  bakeHeights: true,
  shoreHeight: 0.6,
  shoreBlend: 0.6,
  colorNoiseScale: 0.15,
  detailStrength: 0.15,
  octaves: 3,
  grassColor: 0x4d7a2a,
  mudColor: 0x5a4530,
  sandColor: 0xc2b080,
  sunDirection: WATER_DEFAULTS.sunDirection,
  sunColor: WATER_DEFAULTS.sunColor,
  ambientColor: 0x8797a8,
};

const OWNER = 'createTerrain';

/** The procedural terrain mesh: displaced on the GPU, with bounds that cover every displacement. */
export class Terrain extends Mesh<PlaneGeometry, TerrainMaterial> {
  readonly size: number;
  readonly segments: number;
  /** The sun it is lit by (shared when one was given). */
  readonly environment: WaterEnvironment;
  /** The coarser copy a reflection draws instead (reflectionSegments), or null. */
  readonly reflectionProxy: Mesh<PlaneGeometry, TerrainMaterial> | null = null;
  /** The baked heights (bakeHeights), or null: not asked for, or the renderer cannot render to float targets. */
  heightBake: TerrainHeightBake | null = null;

  constructor(options: TerrainOptions = {}) {
    const given = checkOptionsObject(OWNER, options);
    checkKnownKeys(OWNER, given, [...Object.keys(TERRAIN_DEFAULTS), 'environment']);
    const environment = environmentFrom(OWNER, given, { sunDirection: 'sunDirection', sunColor: 'sunColor' });
    const o = { ...TERRAIN_DEFAULTS, ...given } as typeof TERRAIN_DEFAULTS;
    const size = checkNumber(OWNER, 'size', o.size, { min: 0, minExclusive: true, max: 1e6 });
    const segments = checkNumber(OWNER, 'segments', o.segments, { min: 1, max: 2048, integer: true });
    const uniforms: TerrainUniforms = {
      center: { value: checkVector2(OWNER, 'center', o.center, { min: -1e6, max: 1e6 }) },
      sigma: { value: checkVector2(OWNER, 'sigma', o.sigma, { min: 1e-4, max: 1e6 }) },
      amplitude: { value: checkNumber(OWNER, 'amplitude', o.amplitude, { min: -1e4, max: 1e4 }) },
      base: { value: checkNumber(OWNER, 'base', o.base, { min: -1e4, max: 1e4 }) },
      noiseStrength: { value: checkNumber(OWNER, 'noiseStrength', o.noiseStrength, { min: 0, max: 4 }) },
      noiseScale: { value: checkNumber(OWNER, 'noiseScale', o.noiseScale, { min: 0, minExclusive: true, max: 100 }) },
      seed: { value: checkNumber(OWNER, 'seed', o.seed, { min: -1000, max: 1000 }) },
      shoreHeight: { value: checkNumber(OWNER, 'shoreHeight', o.shoreHeight, { min: -1e4, max: 1e4 }) },
      shoreBlend: { value: checkNumber(OWNER, 'shoreBlend', o.shoreBlend, { min: 0, minExclusive: true, max: 1e4 }) },
      colorNoiseScale: { value: checkNumber(OWNER, 'colorNoiseScale', o.colorNoiseScale, { min: 0, minExclusive: true, max: 100 }) },
      detailStrength: { value: checkNumber(OWNER, 'detailStrength', o.detailStrength, { min: 0, max: 10 }) },
      grassColor: { value: checkColor(OWNER, 'grassColor', o.grassColor) },
      mudColor: { value: checkColor(OWNER, 'mudColor', o.mudColor) },
      sandColor: { value: checkColor(OWNER, 'sandColor', o.sandColor) },
      sunDirection: { value: environment.sunDirection },
      sunColor: { value: environment.sunColor },
      ambientColor: { value: checkColor(OWNER, 'ambientColor', o.ambientColor) },
      shoalHeights: { value: null },
      shoalGridColumns: { value: segments + 1 },
    };
    const octaves = checkNumber(OWNER, 'octaves', o.octaves, { min: 1, max: 6, integer: true });
    super(new PlaneGeometry(size, size, segments, segments).rotateX(-Math.PI / 2), new TerrainMaterial(uniforms, octaves));
    this.name = 'ShoalTerrain';
    this.size = size;
    this.segments = segments;
    this.environment = environment;
    const bake = checkBoolean(OWNER, 'bakeHeights', o.bakeHeights);
    if (o.reflectionSegments !== null && o.reflectionSegments !== undefined) {
      const coarse = checkNumber(OWNER, 'reflectionSegments', o.reflectionSegments, { min: 1, max: segments, integer: true });
      // the same uniforms on a coarser grid, drawn by nothing but a reflection (ReflectionProxies);
      // its own material: a grid of its own computes its heights (the bake's texels are the fine grid's)
      const material = bake ? new TerrainMaterial(uniforms, octaves) : this.material;
      this.reflectionProxy = new Mesh(new PlaneGeometry(size, size, coarse, coarse).rotateX(-Math.PI / 2), material);
      this.reflectionProxy.name = 'ShoalTerrain.reflection';
      this.reflectionProxy.layers.mask = 0;
      this.add(this.reflectionProxy);
      this.userData.shoalReflectionProxy = this.reflectionProxy;
    }
    // shadows of the displaced shape, not of the flat grid
    const shadows = createTerrainShadowMaterials(uniforms);
    this.customDepthMaterial = shadows.depth;
    this.customDistanceMaterial = shadows.distance;
    if (bake) {
      this.heightBake = new TerrainHeightBake(this.geometry, segments + 1, segments + 1, uniforms);
      this.onBeforeRender = (renderer) => this.useBakedHeights(renderer);
    }
    this.updateBounds();
  }

  /** Before each draw: the heights baked for the current shape (once, and again after a change). */
  private useBakedHeights(renderer: WebGLRenderer): void {
    const bake = this.heightBake;
    if (!bake) return;
    if (!bake.supportedBy(renderer) || !bake.serves(this.geometry)) {
      // per-vertex noise from here on, for every renderer (the define is the material's): this one
      // cannot render to a float target of the grid's size, or the geometry is not the baked grid
      this.stopBaking();
      return;
    }
    bake.update(renderer);
    const u = this.material.uniforms;
    if (u.shoalHeights.value !== bake.target.texture) {
      u.shoalHeights.value = bake.target.texture;
      this.fetchBakedHeights(true);
    }
  }

  /** Turns the fetch of baked heights on or off in every program that draws this grid (a define). */
  private fetchBakedHeights(on: boolean): void {
    for (const material of [this.material, this.customDepthMaterial, this.customDistanceMaterial]) {
      if (!material || (material.defines?.SHOAL_TERRAIN_BAKED !== undefined) === on) continue;
      material.defines ??= {};
      if (on) material.defines.SHOAL_TERRAIN_BAKED = '';
      else delete material.defines.SHOAL_TERRAIN_BAKED;
      material.needsUpdate = true;
    }
  }

  private stopBaking(): void {
    this.heightBake?.dispose();
    this.heightBake = null;
    this.fetchBakedHeights(false);
    this.material.uniforms.shoalHeights.value = null;
  }

  /**
   * A clone draws as its source: the same geometry and material (three's clone shares them), so
   * the source's bake, or none; not the default terrain its constructor began as.
   */
  override copy(source: this, recursive?: boolean): this {
    super.copy(source, recursive);
    if (this.heightBake !== source.heightBake) this.heightBake?.dispose();
    this.heightBake = source.heightBake;
    this.customDepthMaterial = source.customDepthMaterial;
    this.customDistanceMaterial = source.customDistanceMaterial;
    const self = this as { size: number; segments: number; environment: WaterEnvironment };
    self.size = source.size;
    self.segments = source.segments;
    self.environment = source.environment;
    return this;
  }

  /**
   * Sets the geometry's bounds to cover every height the shader can produce, so culling and the
   * water's "is anything above me" test stay right: with |n| ≤ 1 the amplitude A(1 + s·n) lies
   * between A(1 − s) and A(1 + s), and the Gaussian factor in [0, 1]. Call again after changing
   * amplitude, base or noiseStrength.
   */
  updateBounds(): void {
    const box = shapeBounds(terrainParameters(this.material.uniforms), this.size, new Box3());
    this.geometry.boundingBox = box;
    this.geometry.boundingSphere = box.getBoundingSphere(new Sphere());
    if (this.reflectionProxy) {
      this.reflectionProxy.geometry.boundingBox = box.clone();
      this.reflectionProxy.geometry.boundingSphere = this.geometry.boundingSphere.clone();
    }
  }

  /**
   * The world height of the surface above the world point (x, z): the function the vertex shader
   * displaces the grid to, in float64 (at the grid's vertices within float32 rounding of what the
   * GPU draws; between them the drawn triangles interpolate it). For placement, physics and
   * raycasts; it follows live shape changes and the terrain's transform (moved, scaled, turned
   * about the vertical). NaN outside the terrain's square. Throws where the terrain is tilted,
   * since its heights are then not vertical.
   */
  heightAt(x: number, z: number): number {
    if (!Number.isFinite(x) || !Number.isFinite(z)) throw new RangeError(`${OWNER}.heightAt: x and z must be finite numbers, got (${String(x)}, ${String(z)})`);
    this.updateWorldMatrix(true, false);
    const m = this.matrixWorld.elements;
    // the local y axis in the world: vertical, or a height is not along it
    const up = _up.set(m[4]!, m[5]!, m[6]!);
    if (Math.hypot(up.x, up.z) > 1e-6 * Math.abs(up.y) || up.y <= 0) {
      throw new RangeError(`${OWNER}.heightAt: the terrain is tilted or upside down (its up axis is (${up.x.toFixed(3)}, ${up.y.toFixed(3)}, ${up.z.toFixed(3)})); heights are defined for a terrain turned only about the vertical`);
    }
    const local = _point.set(x, 0, z).applyMatrix4(_inverse.copy(this.matrixWorld).invert());
    const half = this.size / 2;
    if (Math.abs(local.x) > half || Math.abs(local.z) > half) return NaN;
    local.y = terrainHeight(local.x, local.z, terrainParameters(this.material.uniforms));
    return local.applyMatrix4(this.matrixWorld).y;
  }

  /**
   * Rays meet the displaced surface the terrain draws (the grid itself is flat until the vertex
   * shader moves it): the first crossing of y = h(x, z), found by marching in half-cell steps and
   * bisecting; with the surface's normal and uv. Faces as the material's side says (front: from above).
   */
  override raycast(raycaster: Raycaster, intersects: Intersection[]): void {
    if (this.material.visible === false) return;
    const inverse = _inverse.copy(this.matrixWorld).invert();
    // the local ray keeps the world ray's parameter: t is the world distance along it
    const ray = _ray;
    ray.origin.copy(raycaster.ray.origin).applyMatrix4(inverse);
    ray.direction.copy(raycaster.ray.direction).applyMatrix3(_linear.setFromMatrix4(inverse));
    const shape = terrainParameters(this.material.uniforms);
    // every height the shape has now (the geometry's bounds may predate a live change)
    const box = shapeBounds(shape, this.size, _box);
    const side = this.material.side;
    const hit = firstCrossing(ray, shape, box, raycaster.near, raycaster.far, marchStep(shape, this.size, this.segments), (fromAbove) => side === DoubleSide || fromAbove === (side !== BackSide));
    if (!hit) return;
    const local = ray.at(hit.t, new Vector3());
    const [gx, gz] = terrainGradient(local.x, local.z, shape);
    const normal = new Vector3(-gx, 1, -gz).applyMatrix3(_normalMatrix.getNormalMatrix(this.matrixWorld)).normalize();
    intersects.push({
      distance: hit.t,
      point: local.clone().applyMatrix4(this.matrixWorld),
      object: this,
      face: null,
      normal,
      uv: new Vector2(local.x / this.size + 0.5, 0.5 - local.z / this.size),
    });
  }

  override dispose(): void {
    this.heightBake?.dispose();
    this.heightBake = null;
    this.reflectionProxy?.geometry.dispose();
    if (this.reflectionProxy && this.reflectionProxy.material !== this.material) this.reflectionProxy.material.dispose();
    this.geometry.dispose();
    this.material.dispose();
    this.customDepthMaterial?.dispose();
    this.customDistanceMaterial?.dispose();
    this.removeFromParent();
  }
}

const _up = new Vector3();
const _point = new Vector3();
const _inverse = new Matrix4();
const _normalMatrix = new Matrix3();
const _linear = new Matrix3();
const _ray = new Ray();
const _box = new Box3();

/** The paper's terrain (section 7): a subdivided plane displaced by the noisy Gaussian of eq 9. */
export function createTerrain(options: TerrainOptions = {}): Terrain {
  return new Terrain(options);
}
