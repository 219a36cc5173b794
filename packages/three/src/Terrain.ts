import { Box3, Matrix3, Mesh, PlaneGeometry, Plane, Sphere, Vector2, Vector3, type Camera, type Intersection, type Raycaster, type WebGLRenderer } from 'three';
import { checkNumber } from './options.js';
import { placeSurface } from './surfacePlane.js';
import type { WaterSystem } from './WaterSystem.js';
import { TerrainHeightBake } from './passes/TerrainHeightBake.js';
import { TerrainMaterial } from './TerrainMaterial.js';
import { copyKeepingProxy } from './terrainCopy.js';
import { shapeBounds, terrainParameters } from './terrainSurface.js';
import { raycastTerrain, terrainHeightAt } from './terrainQueries.js';
import { createTerrainShadowMaterials } from './TerrainShadowMaterials.js';
import type { WaterEnvironment } from './WaterEnvironment.js';
import { resolveTerrainOptions, type TerrainOptions } from './terrainOptions.js';
export { TERRAIN_DEFAULTS, resolveTerrainOptions, type TerrainOptions } from './terrainOptions.js';


const _plane = new Plane();
const _eye = new Vector3();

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
  /** The water whose ripples focus the sun on this terrain (setCaustics), or null. */
  private causticsWater: WaterSystem | null = null;

  constructor(options: TerrainOptions = {}) {
    const { uniforms, size, segments, octaves, environment, bake, reflectionSegments } = resolveTerrainOptions(options);
    super(new PlaneGeometry(size, size, segments, segments).rotateX(-Math.PI / 2), new TerrainMaterial(uniforms, octaves));
    this.name = 'ShoalTerrain';
    this.size = size;
    this.segments = segments;
    this.environment = environment;
    if (reflectionSegments !== null) {
      const coarse = reflectionSegments;
      // the same uniforms on a coarser grid, drawn by nothing but a reflection (ReflectionProxies);
      // its own material: a grid of its own computes its heights (the bake's texels are the fine grid's)
      const material = bake ? new TerrainMaterial(uniforms, octaves) : this.material;
      this.reflectionProxy = new Mesh(new PlaneGeometry(size, size, coarse, coarse).rotateX(-Math.PI / 2), material);
      this.reflectionProxy.name = 'ShoalTerrain.reflection';
      this.reflectionProxy.layers.mask = 0;
      this.add(this.reflectionProxy);
      this.userData.shoalReflectionProxy = this.reflectionProxy;
    } else {
      // drawn whole by a mirror, not thinned as a user's grid would be (GridStandIns): the baked heights are per vertex of this grid
      this.userData.shoalReflectionProxy = null;
    }
    // shadows of the displaced shape, not of the flat grid
    const shadows = createTerrainShadowMaterials(uniforms);
    this.customDepthMaterial = shadows.depth;
    this.customDistanceMaterial = shadows.distance;
    if (bake) this.heightBake = new TerrainHeightBake(this.geometry, segments + 1, segments + 1, uniforms);
    this.onBeforeRender = (renderer, _scene, camera) => {
      this.useBakedHeights(renderer);
      this.followCaustics(camera);
    };
    this.updateBounds();
  }

  /**
   * Lights the bed under `water` with caustics: the sun's light as its ripples focus it
   * (caustics/caustics.glsl), `strength` in [0, 1] of the way from even light (0) to that (1), where
   * the bed lies below the water's plane within its square. The ripples are the water's own,
   * followed at each draw (its plane, clock, scale, speed, normal strength, octaves and index); the
   * sun is the terrain's. Each pixel of bed under the water evaluates the ripples' normal five
   * times (docs/bench, "Caustics", gives the cost). `null` turns them off. A clone shares this
   * terrain's material, and with it these caustics. The coarser copy a reflection draws
   * (reflectionSegments) is drawn by the mirror from above only, which shows nothing below the
   * plane (the mirror from below draws the terrain itself, caustics and all): with baked heights,
   * the default, it has none; with bakeHeights false it shares this material, caustics included.
   */
  setCaustics(water: WaterSystem | null, strength = 1): void {
    const owner = 'Terrain.setCaustics';
    if (water !== null && !(typeof water === 'object' && water.surface?.material?.uniforms?.rippleScale && !(water.surface.material as { isNodeMaterial?: boolean }).isNodeMaterial)) {
      const webgpu = typeof water === 'object' && (water as { surface?: { material?: { isNodeMaterial?: boolean } } }).surface?.material?.isNodeMaterial === true;
      throw new TypeError(`${owner}: water must be a WaterSystem of '@shoal/three' (WebGLRenderer's) or null, got ${webgpu ? "WebGPURenderer's WaterSystem (its terrain is @shoal/three/webgpu's)" : water === undefined ? 'undefined' : typeof water}`);
    }
    const u = this.material.uniforms;
    (u.causticsStrength ??= { value: 1 }).value = checkNumber(owner, 'strength', strength, { min: 0, max: 1 });
    u.causticsOrigin ??= { value: new Vector3() };
    u.causticsPlaneFrame ??= { value: new Matrix3() };
    u.causticsToSurface ??= { value: new Matrix3() };
    u.causticsRippleOrigin ??= { value: new Vector2() };
    for (const name of ['causticsHalfSize', 'causticsTime', 'causticsRippleScale', 'causticsRippleSpeed', 'causticsRipplePeriod', 'causticsNormalStrength', 'causticsIor']) u[name] ??= { value: 0 };
    this.causticsWater = water;
    const on = water !== null;
    if ((this.material.defines.SHOAL_CAUSTICS !== undefined) !== on) {
      if (on) this.material.defines.SHOAL_CAUSTICS = '';
      else delete this.material.defines.SHOAL_CAUSTICS;
      this.material.needsUpdate = true;
    }
  }

  /** Before each draw with caustics: the water's plane, square, clock and ripples, as that water places itself for this camera. */
  private followCaustics(camera: Camera): void {
    const water = this.causticsWater;
    if (!water) return;
    const u = this.material.uniforms;
    const w = water.surface.material.uniforms;
    // the ripples' octaves are the water's (its fbm), not the terrain's colour noise's
    const octaves = water.material.octaves;
    if (this.material.defines.SHOAL_FBM_FILTERED_OCTAVES !== octaves) {
      this.material.defines.SHOAL_FBM_FILTERED_OCTAVES = octaves;
      this.material.needsUpdate = true;
    }
    water.surface.updateWorldMatrix(true, false);
    const world = water.surface.matrixWorld;
    placeSurface(world, camera, w.rippleScale.value, _plane, u.causticsPlaneFrame!.value as Matrix3, _eye, u.causticsRippleOrigin!.value as Vector2);
    (u.causticsOrigin!.value as Vector3).setFromMatrixPosition(world);
    // world offsets → the surface's own (x, z), to keep the caustics within its square
    (u.causticsToSurface!.value as Matrix3).setFromMatrix4(world).invert();
    u.causticsHalfSize!.value = water.size / 2;
    u.causticsTime!.value = w.time.value;
    u.causticsRippleScale!.value = w.rippleScale.value;
    u.causticsRippleSpeed!.value = w.rippleSpeed.value;
    u.causticsRipplePeriod!.value = w.ripplePeriod.value;
    u.causticsNormalStrength!.value = w.normalStrength.value;
    u.causticsIor!.value = w.ior.value;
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
   * the source's bake, or none, and its reflection stand-in (copied with the children); not the
   * default terrain its constructor began as.
   */
  override copy(source: this, recursive?: boolean): this {
    const proxy = copyKeepingProxy(this, source, recursive, () => super.copy(source, recursive));
    (this as { reflectionProxy: Mesh<PlaneGeometry, TerrainMaterial> | null }).reflectionProxy = proxy as Mesh<PlaneGeometry, TerrainMaterial> | null;
    if (this.heightBake !== source.heightBake) this.heightBake?.dispose();
    this.heightBake = source.heightBake;
    this.customDepthMaterial = source.customDepthMaterial;
    this.customDistanceMaterial = source.customDistanceMaterial;
    this.causticsWater = source.causticsWater;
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
    return terrainHeightAt(this, x, z);
  }

  /**
   * Rays meet the displaced surface the terrain draws (the grid itself is flat until the vertex
   * shader moves it): the first crossing of y = h(x, z), found by marching in half-cell steps and
   * bisecting; with the surface's normal and uv. Faces as the material's side says (front: from above).
   */
  override raycast(raycaster: Raycaster, intersects: Intersection[]): void {
    raycastTerrain(this, raycaster, intersects);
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

/** The paper's terrain (section 7): a subdivided plane displaced by the noisy Gaussian of eq 9. */
export function createTerrain(options: TerrainOptions = {}): Terrain {
  return new Terrain(options);
}
