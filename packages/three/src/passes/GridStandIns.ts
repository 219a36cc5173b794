import { BufferAttribute, BufferGeometry, Material, type Mesh, type Object3D } from 'three';

/** A plane grid of at least this many cells a side gets a stand-in (the rule of Terrain's reflectionSegments 'auto'). */
export const GRID_STAND_IN_MIN_SEGMENTS = 64;
/** The stand-in keeps one row and one column in this many. */
export const GRID_STAND_IN_STEP = 4;

interface PlaneParameters {
  widthSegments: number;
  heightSegments: number;
}

/** What a stand-in was made from: the source's attributes (each object and the version copied) and index. */
interface StandIn {
  geometry: BufferGeometry;
  names: string[];
  attributes: Array<BufferAttribute | { data: { version: number } }>;
  versions: number[];
  index: BufferAttribute | null;
  indexVersion: number;
  /** The kept columns and rows of the source's grid. */
  columns: Int32Array;
  rows: Int32Array;
  /** The GridStandIns generation it belongs to (release() starts a new one). */
  generation: number;
  onDispose: (event: { target: BufferGeometry }) => void;
}

/** An attribute's version: an interleaved attribute's is its buffer's. */
const versionOf = (attribute: BufferAttribute & { data?: { version: number } }): number => (attribute.data ? attribute.data.version : attribute.version);

/** `count + 1` grid lines from 0 to `segments`, the ends included, as evenly as whole lines allow. */
function keptLines(segments: number, count: number): Int32Array {
  return Int32Array.from({ length: count + 1 }, (_, k) => Math.round((k * segments) / count));
}

/** The default onBeforeCompile: a material with its own has shader code of the user's. */
const defaultBeforeCompile = Material.prototype.onBeforeCompile;

/**
 * Whether `material` shades a vertex only by its own attributes, so fewer vertices draw the same
 * surface: three's built-in materials as they come. Not a ShaderMaterial (its code may read the
 * vertex's number or neighbours), one given onBeforeCompile, a node material moving its vertices
 * (positionNode, vertexNode: a GPU-computed heightfield reads by vertex number), nor wireframe or
 * flat shading, whose look is the grid's own lines and facets.
 */
function thinnable(material: Material | Material[]): boolean {
  if (Array.isArray(material)) return material.every(thinnable);
  const m = material as Material & { isShaderMaterial?: boolean; isNodeMaterial?: boolean; positionNode?: unknown; vertexNode?: unknown; geometryNode?: unknown; wireframe?: boolean; flatShading?: boolean };
  if (m.isShaderMaterial || m.onBeforeCompile !== defaultBeforeCompile || m.wireframe || m.flatShading) return false;
  return !(m.isNodeMaterial && (m.positionNode || m.vertexNode || m.geometryNode));
}

/**
 * Coarser copies of users' plane grids for a rippled reflection (issue 13: the mirror draws no
 * more vertices than it shows). A mesh whose geometry is a three PlaneGeometry of at least 64 cells
 * a side — a heightfield as three's examples build one, its vertices moved in JavaScript — under
 * three's built-in materials (thinnable) is drawn by the mirror with every fourth row and column of
 * its own vertices (each attribute copied, so the shape, normals, uvs and colours are the grid's
 * own at the nodes kept), as Shoal's own terrain is (reflectionSegments 'auto'). A grid whose
 * vertices or cells are no longer those its parameters say, with morph targets, groups or a draw
 * range, or a skinned mesh, is left whole. The stand-in follows the source: refilled where an
 * attribute's version moves, made again where an attribute or the index is replaced, added or
 * removed (and dropped if the grid no longer qualifies); freed with the source (its 'dispose'
 * event), by release(), or by dispose(), which also let go of the sources' listeners.
 */
export class GridStandIns {
  private readonly standIns = new WeakMap<BufferGeometry, StandIn>();
  /** The stand-in geometries made in this generation, each with its source held weakly, to free them and let go of their sources. */
  private readonly made = new Map<BufferGeometry, WeakRef<BufferGeometry>>();
  private generation = 0;

  /** The stand-in geometry `object` is drawn with in the mirror, or null: it is not such a grid. */
  standInFor(object: Object3D): BufferGeometry | null {
    const mesh = object as Mesh & { isSkinnedMesh?: boolean };
    if (!mesh.isMesh || mesh.isSkinnedMesh || !thinnable(mesh.material)) return null;
    const source = mesh.geometry;
    const known = this.standIns.get(source);
    if (known && known.generation === this.generation && this.sameMakeUp(source, known)) {
      this.refill(source, known);
      return known.geometry;
    }
    if (known) this.forget(source, known);
    const grid = gridOf(source);
    return grid ? this.make(source, grid).geometry : null;
  }

  /** Frees every stand-in made so far (their GPU buffers, by three's 'dispose' event on each); the next frames make them again. */
  release(): void {
    if (this.made.size === 0) return;
    for (const [geometry, source] of this.made) {
      const alive = source.deref();
      const standIn = alive && this.standIns.get(alive);
      if (alive && standIn) {
        alive.removeEventListener('dispose', standIn.onDispose as never);
        this.standIns.delete(alive);
      }
      geometry.dispose();
    }
    this.made.clear();
    this.generation++;
  }

  dispose(): void {
    this.release();
  }

  /** Whether the source is still the grid the stand-in was made from: the same attribute and index objects, the index unchanged, no groups, morph targets or draw range since. */
  private sameMakeUp(source: BufferGeometry, standIn: StandIn): boolean {
    if ((source.index ?? null) !== standIn.index || (source.index?.version ?? 0) !== standIn.indexVersion) return false;
    if (source.groups.length > 0 || source.drawRange.start !== 0 || source.drawRange.count !== Infinity) return false;
    for (const _ in source.morphAttributes) return false;
    let count = 0;
    for (const name in source.attributes) {
      const i = standIn.names.indexOf(name);
      if (i < 0 || standIn.attributes[i] !== source.attributes[name]) return false;
      count++;
    }
    return count === standIn.names.length;
  }

  private forget(source: BufferGeometry, standIn: StandIn): void {
    source.removeEventListener('dispose', standIn.onDispose as never);
    this.standIns.delete(source);
    if (this.made.delete(standIn.geometry)) standIn.geometry.dispose();
  }

  private make(source: BufferGeometry, grid: PlaneParameters): StandIn {
    const columns = keptLines(grid.widthSegments, Math.ceil(grid.widthSegments / GRID_STAND_IN_STEP));
    const rows = keptLines(grid.heightSegments, Math.ceil(grid.heightSegments / GRID_STAND_IN_STEP));
    const geometry = new BufferGeometry();
    geometry.name = `${source.name || 'grid'}.reflection`;
    const kept = columns.length * rows.length;
    const names: string[] = [];
    const attributes: StandIn['attributes'] = [];
    for (const name in source.attributes) {
      const from = source.attributes[name] as BufferAttribute;
      const ArrayType = (from.array as unknown as { constructor: new (n: number) => ArrayLike<number> }).constructor;
      const to = new BufferAttribute(new ArrayType(kept * from.itemSize) as unknown as Float32Array, from.itemSize, from.normalized);
      to.setUsage(from.usage ?? to.usage);
      geometry.setAttribute(name, to);
      names.push(name);
      attributes.push(from);
    }
    // the same cells and winding as PlaneGeometry's, over the kept lines
    const across = columns.length;
    const index: number[] = [];
    for (let r = 0; r < rows.length - 1; r++) {
      for (let c = 0; c < across - 1; c++) {
        const a = r * across + c;
        const b = (r + 1) * across + c;
        index.push(a, b, a + 1, b, b + 1, a + 1);
      }
    }
    geometry.setIndex(index);
    const standIn: StandIn = {
      geometry,
      names,
      attributes,
      versions: names.map(() => -1),
      index: source.index,
      indexVersion: source.index?.version ?? 0,
      columns,
      rows,
      generation: this.generation,
      // the source is the event's target: the listener holds nothing of it
      onDispose: (event) => this.forget(event.target, standIn),
    };
    source.addEventListener('dispose', standIn.onDispose as never);
    this.standIns.set(source, standIn);
    this.made.set(geometry, new WeakRef(source));
    this.refill(source, standIn);
    return standIn;
  }

  /** Copies the kept nodes of each attribute whose version moved, and the source's bounds (the kept nodes lie within them). */
  private refill(source: BufferGeometry, standIn: StandIn): void {
    const across = (source as BufferGeometry & { parameters: PlaneParameters }).parameters.widthSegments + 1;
    const { geometry, columns, rows } = standIn;
    let moved = false;
    for (let a = 0; a < standIn.names.length; a++) {
      const name = standIn.names[a]!;
      const from = source.attributes[name] as BufferAttribute;
      const version = versionOf(from);
      if (version === standIn.versions[a]) continue;
      const to = geometry.attributes[name] as BufferAttribute;
      let k = 0;
      for (const r of rows) {
        for (const c of columns) {
          const i = r * across + c;
          for (let n = 0; n < from.itemSize; n++) to.setComponent(k, n, from.getComponent(i, n));
          k++;
        }
      }
      to.needsUpdate = true;
      standIn.versions[a] = version;
      moved = true;
    }
    // the bounds every frame (the user may recompute them later): two copies, nothing allocated
    if (moved && !source.boundingBox) source.computeBoundingBox();
    if (moved && !source.boundingSphere) source.computeBoundingSphere();
    if (source.boundingBox) (geometry.boundingBox ??= source.boundingBox.clone()).copy(source.boundingBox);
    if (source.boundingSphere) (geometry.boundingSphere ??= source.boundingSphere.clone()).copy(source.boundingSphere);
  }
}

/** The grid's segments when `geometry` is still the PlaneGeometry its parameters say, big enough to thin; else null. */
function gridOf(geometry: BufferGeometry): PlaneParameters | null {
  const parameters = (geometry as BufferGeometry & { parameters?: Partial<PlaneParameters> }).parameters;
  if (geometry.type !== 'PlaneGeometry' || !parameters) return null;
  const { widthSegments: w, heightSegments: h } = parameters;
  if (!Number.isInteger(w) || !Number.isInteger(h) || w! < GRID_STAND_IN_MIN_SEGMENTS || h! < GRID_STAND_IN_MIN_SEGMENTS) return null;
  const position = geometry.attributes.position;
  if (!position || position.count !== (w! + 1) * (h! + 1) || geometry.index?.count !== w! * h! * 6) return null;
  // every attribute the grid's own per vertex, and on the CPU (a storage attribute is written on the GPU)
  for (const name in geometry.attributes) {
    const attribute = geometry.attributes[name] as BufferAttribute & { isStorageBufferAttribute?: boolean };
    if (attribute.count !== position.count || attribute.isStorageBufferAttribute) return null;
  }
  if (geometry.groups.length > 0 || Object.keys(geometry.morphAttributes).length > 0) return null;
  if (geometry.drawRange.start !== 0 || geometry.drawRange.count !== Infinity) return null;
  // and its cells are still PlaneGeometry's (read once, as the stand-in is made)
  const index = geometry.index!;
  const across = w! + 1;
  for (let r = 0, k = 0; r < h!; r++) {
    for (let c = 0; c < w!; c++, k += 6) {
      const a = r * across + c;
      const b = a + across;
      if (index.getX(k) !== a || index.getX(k + 1) !== b || index.getX(k + 2) !== a + 1 || index.getX(k + 3) !== b || index.getX(k + 4) !== b + 1 || index.getX(k + 5) !== a + 1) return null;
    }
  }
  return { widthSegments: w!, heightSegments: h! };
}
