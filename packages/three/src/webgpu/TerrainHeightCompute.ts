// A static terrain's heights computed once on WebGPURenderer (createTerrain's bakeHeights), as
// the WebGL terrain bakes them into a float target (passes/TerrainHeightBake.ts): a compute pass
// evaluates shoal_terrainHeight (Novén 2017, eq 9, and its gradient) once per grid vertex into a
// storage buffer, and again only when a shape uniform changes; the vertex stage then reads its
// vertex's (height, ∂x, ∂z) instead of making the noise evaluations in every pass that draws it.
import { Node, NodeUpdateType, StorageBufferAttribute, type BufferGeometry, type NodeBuilder, type NodeFrame, type Renderer } from 'three/webgpu';
import { Fn, instanceIndex, storage, vec4, vertexIndex } from 'three/tsl';
import { shoalNodes } from './nodes.generated.js';

type NodeValue = any;
/** The uniforms the heights depend on: when one changes, the compute runs again. */
const SHAPE = ['center', 'sigma', 'amplitude', 'base', 'noiseStrength', 'noiseScale', 'seed'] as const;

/** Runs the compute before a render that draws the terrain, when the shape changed since it last ran. */
class HeightComputePass extends Node {
  constructor(private readonly owner: TerrainHeightCompute) {
    super('void');
    this.updateBeforeType = NodeUpdateType.RENDER;
  }

  override updateBefore(frame: NodeFrame): boolean | undefined {
    this.owner.refresh((frame as unknown as { renderer: Renderer }).renderer);
    return undefined;
  }
}

/** The terrain's baked heights: `node` is this vertex's (height, ∂x, ∂z) as a TSL vec3. */
export class TerrainHeightCompute extends Node {
  /** How many times the compute has run (once, then once per shape change). */
  runs = 0;
  private readonly pass = new HeightComputePass(this);
  private readonly heights: NodeValue;
  private readonly kernel: NodeValue;
  private readonly buffers: StorageBufferAttribute[];
  /** The shape's values the heights were computed for ('' until the first run). */
  private computedFor = '';

  constructor(geometry: BufferGeometry, private readonly uniforms: Record<string, { value: unknown }>) {
    super('vec3');
    const position = geometry.getAttribute('position');
    const count = position.count;
    // each vertex's (x, z) exactly as the grid stores them, so the heights equal the per-vertex ones
    const ground = new Float32Array(count * 4);
    for (let i = 0; i < count; i++) {
      ground[i * 4] = position.getX(i);
      ground[i * 4 + 1] = position.getZ(i);
    }
    const groundBuffer = new StorageBufferAttribute(ground, 4);
    const heightBuffer = new StorageBufferAttribute(count, 4);
    this.buffers = [groundBuffer, heightBuffer];
    const groundNode = storage(groundBuffer, 'vec4', count).toReadOnly() as NodeValue;
    this.heights = storage(heightBuffer, 'vec4', count) as NodeValue;
    const u = uniforms as Record<string, NodeValue>;
    const height = (shoalNodes as Record<string, (...args: unknown[]) => NodeValue>).shoal_terrainHeight!;
    this.kernel = Fn(() => {
      const xz = groundNode.element(instanceIndex).xy;
      this.heights.element(instanceIndex).assign(vec4(height(xz, u.center, u.sigma, u.amplitude, u.base, u.noiseStrength, u.noiseScale, u.seed), 0));
    })().compute(count);
  }

  /** Computes the heights if the shape changed since they were last computed. */
  refresh(renderer: Renderer): void {
    const key = SHAPE.map((name) => {
      const value = this.uniforms[name]!.value as number | { toArray(): number[] };
      return typeof value === 'number' ? value : value.toArray().join(',');
    }).join('|');
    if (key === this.computedFor) return;
    this.computedFor = key;
    renderer.compute(this.kernel);
    this.runs++;
  }

  override setup(builder: NodeBuilder) {
    this.pass.build(builder);
    return this.heights.element(vertexIndex).xyz;
  }

  override dispose(): void {
    this.pass.dispose();
    this.kernel.dispose?.();
    for (const buffer of this.buffers) (buffer as unknown as { dispatchEvent?(e: { type: string }): void }).dispatchEvent?.({ type: 'dispose' });
    super.dispose();
  }
}
