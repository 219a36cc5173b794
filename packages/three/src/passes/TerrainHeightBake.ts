import { Camera, FloatType, NearestFilter, Points, RGBAFormat, Scene, ShaderMaterial, Vector2, WebGLRenderTarget, type BufferGeometry, type WebGLRenderer } from 'three';
import { glsl } from '../glsl.generated.js';
import type { TerrainUniforms } from '../TerrainMaterial.js';
import { resolveShoalIncludes } from '../shaderSource.js';
import { RendererState } from './RendererState.js';

/** The uniforms that shape the terrain (its colours and light do not move a vertex). */
const SHAPE = ['center', 'sigma', 'amplitude', 'base', 'noiseStrength', 'noiseScale', 'seed'] as const;

/**
 * A static terrain's heights computed once instead of three noise evaluations per vertex in every
 * pass: the terrain's grid drawn as points into a float target, one texel per vertex (by vertex
 * index), each holding (height, ∂h/∂x, ∂h/∂z) as terrain.vert.glsl would compute it — the same
 * code in a vertex shader, so the terrain then fetches the same float32 values. Baked again
 * whenever a shape uniform or the grid's positions change (compared each frame), by each renderer
 * that draws it, and after a lost context is restored.
 */
export class TerrainHeightBake {
  readonly target: WebGLRenderTarget;
  /** How many times the heights were baked (for tests and debugging). */
  bakes = 0;
  private readonly material: ShaderMaterial;
  private readonly scene = new Scene();
  private readonly camera = new Camera();
  private readonly state = new RendererState();
  private readonly shape: Pick<TerrainUniforms, (typeof SHAPE)[number]>;
  private readonly geometry: BufferGeometry;
  private readonly columns: number;
  private readonly rows: number;
  /**
   * The shape the target holds, per renderer (each has its own copy of the target's texture, as
   * three keeps GPU resources per renderer); NaN before the first bake.
   */
  private readonly bakedFor = new WeakMap<WebGLRenderer, Float64Array>();
  private readonly now = new Float64Array(10);

  /** `columns` × `rows` vertices, in the order of `geometry`'s position attribute (row by row). */
  constructor(geometry: BufferGeometry, columns: number, rows: number, uniforms: TerrainUniforms) {
    this.target = new WebGLRenderTarget(columns, rows, { type: FloatType, format: RGBAFormat, minFilter: NearestFilter, magFilter: NearestFilter, depthBuffer: false, generateMipmaps: false });
    this.target.texture.name = 'ShoalTerrain.heights';
    this.geometry = geometry;
    this.columns = columns;
    this.rows = rows;
    this.shape = { center: uniforms.center, sigma: uniforms.sigma, amplitude: uniforms.amplitude, base: uniforms.base, noiseStrength: uniforms.noiseStrength, noiseScale: uniforms.noiseScale, seed: uniforms.seed };
    this.material = new ShaderMaterial({
      name: 'ShoalTerrainHeightBake',
      // the terrain's own uniform objects: a live change is seen here too
      uniforms: { ...this.shape, shoalGridColumns: { value: columns }, shoalGridTexel: { value: new Vector2(1 / columns, 1 / rows) } },
      vertexShader: resolveShoalIncludes(glsl['terrain-bake.vert.glsl']),
      fragmentShader: glsl['terrain-bake.frag.glsl'],
      depthTest: false,
      depthWrite: false,
    });
    const points = new Points(geometry, this.material);
    points.frustumCulled = false;
    this.scene.add(points);
  }

  /** Whether the renderer can bake this grid: render to a float target, of this size. */
  supportedBy(renderer: WebGLRenderer): boolean {
    return renderer.extensions.has('EXT_color_buffer_float') && renderer.capabilities.maxTextureSize >= Math.max(this.columns, this.rows);
  }

  /** Whether the bake holds this geometry's vertices (not one that replaced the grid, or was rebuilt with other counts). */
  serves(geometry: BufferGeometry): boolean {
    return geometry === this.geometry && geometry.attributes.position?.count === this.columns * this.rows;
  }

  /** Bakes the heights if the shape changed since the last bake (or there was none). */
  update(renderer: WebGLRenderer): void {
    // the target's GPU copy is gone after a context loss (three starts over): bake again
    const fresh = (renderer.properties.get(this.target) as { __webglFramebuffer?: unknown }).__webglFramebuffer === undefined;
    if (!this.changed(renderer) && !fresh) return;
    this.state.enterPasses(renderer);
    try {
      renderer.setRenderTarget(this.target);
      renderer.render(this.scene, this.camera);
    } finally {
      this.state.leavePasses(renderer, this.camera);
    }
    this.bakes++;
  }

  dispose(): void {
    this.target.dispose();
    this.material.dispose();
  }

  /** Whether the shape uniforms differ from the baked ones; records them when they do. */
  private changed(renderer: WebGLRenderer): boolean {
    let baked = this.bakedFor.get(renderer);
    if (!baked) this.bakedFor.set(renderer, (baked = new Float64Array(10).fill(NaN)));
    const s = this.shape;
    const now = this.now;
    now[0] = s.center.value.x;
    now[1] = s.center.value.y;
    now[2] = s.sigma.value.x;
    now[3] = s.sigma.value.y;
    now[4] = s.amplitude.value;
    now[5] = s.base.value;
    now[6] = s.noiseStrength.value;
    now[7] = s.noiseScale.value;
    now[8] = s.seed.value;
    // vertices moved by hand (positions updated with needsUpdate) bake again too
    now[9] = (this.geometry.attributes.position as { version?: number }).version ?? 0;
    let differs = false;
    for (let i = 0; i < now.length; i++) {
      if (baked[i] !== now[i]) {
        differs = true;
        baked[i] = now[i]!;
      }
    }
    return differs;
  }
}
