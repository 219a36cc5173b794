import { BufferAttribute, BufferGeometry, type Mesh, type Object3D } from 'three';

/** A plane grid of at least this many cells a side gets a stand-in (the rule of Terrain's reflectionSegments 'auto'). */
export const GRID_STAND_IN_MIN_SEGMENTS = 64;
/** The stand-in keeps one row and one column in this many. */
export const GRID_STAND_IN_STEP = 4;

interface PlaneParameters {
  widthSegments: number;
  heightSegments: number;
}

interface StandIn {
  geometry: BufferGeometry;
  /** The source's attribute versions (and index's) the stand-in was filled from. */
  versions: number;
  /** The kept columns and rows of the source's grid. */
  columns: Int32Array;
  rows: Int32Array;
  forget: () => void;
}

/** The sum of a geometry's attribute and index versions: any needsUpdate moves it. */
function versionsOf(geometry: BufferGeometry): number {
  let sum = geometry.index?.version ?? 0;
  for (const name in geometry.attributes) {
    // an interleaved attribute's version is its buffer's
    const attribute = geometry.attributes[name] as BufferAttribute & { data?: { version: number } };
    sum += attribute.data ? attribute.data.version : attribute.version;
  }
  return sum;
}

/** `count + 1` grid lines from 0 to `segments`, the ends included, as evenly as whole lines allow. */
function keptLines(segments: number, count: number): Int32Array {
  return Int32Array.from({ length: count + 1 }, (_, k) => Math.round((k * segments) / count));
}

/**
 * Coarser copies of users' plane grids for a rippled reflection (issue 13: the mirror draws no
 * more vertices than it shows). A mesh whose geometry is a three PlaneGeometry of at least 64 cells
 * a side — a heightfield as three's examples build one, its vertices moved however the user
 * likes — is drawn by the mirror with every fourth row and column of its own vertices (each
 * attribute copied, so the shape, normals, uvs and colours are the grid's own at the nodes kept),
 * as Shoal's own terrain is (reflectionSegments 'auto'). A grid whose vertex or index counts no
 * longer match its parameters, with morph targets or groups, or a skinned mesh is left whole. The
 * stand-in follows the source: refilled when any of its attributes is updated (their versions),
 * freed with it (its 'dispose' event) or with this object.
 */
export class GridStandIns {
  private readonly standIns = new WeakMap<BufferGeometry, StandIn>();
  /** Every stand-in made, to free them all on dispose(); each leaves it when its source is freed. */
  private readonly made = new Set<StandIn>();

  /** The stand-in geometry `object` is drawn with in the mirror, or null: it is not such a grid. */
  standInFor(object: Object3D): BufferGeometry | null {
    const mesh = object as Mesh & { isSkinnedMesh?: boolean };
    if (!mesh.isMesh || mesh.isSkinnedMesh) return null;
    const source = mesh.geometry;
    const known = this.standIns.get(source);
    if (known) {
      const versions = versionsOf(source);
      if (known.versions !== versions) this.fill(source, known, versions);
      return known.geometry;
    }
    const grid = gridOf(source);
    if (!grid) return null;
    const standIn = this.make(source, grid);
    return standIn.geometry;
  }

  /** Frees every stand-in made (their GPU buffers: three's 'dispose' event on each). */
  dispose(): void {
    for (const standIn of [...this.made]) standIn.forget();
  }

  private make(source: BufferGeometry, grid: PlaneParameters): StandIn {
    const columns = keptLines(grid.widthSegments, Math.ceil(grid.widthSegments / GRID_STAND_IN_STEP));
    const rows = keptLines(grid.heightSegments, Math.ceil(grid.heightSegments / GRID_STAND_IN_STEP));
    const geometry = new BufferGeometry();
    geometry.name = `${source.name || 'grid'}.reflection`;
    const kept = columns.length * rows.length;
    for (const name in source.attributes) {
      const from = source.attributes[name] as BufferAttribute;
      const ArrayType = (from.array as unknown as { constructor: new (n: number) => ArrayLike<number> }).constructor;
      geometry.setAttribute(name, new BufferAttribute(new ArrayType(kept * from.itemSize) as unknown as Float32Array, from.itemSize, from.normalized));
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
      versions: -1,
      columns,
      rows,
      forget: () => {
        source.removeEventListener('dispose', standIn.forget);
        this.standIns.delete(source);
        this.made.delete(standIn);
        geometry.dispose();
      },
    };
    source.addEventListener('dispose', standIn.forget);
    this.standIns.set(source, standIn);
    this.made.add(standIn);
    this.fill(source, standIn, versionsOf(source));
    return standIn;
  }

  /** Copies the kept nodes' attributes from the source, and its bounds (the kept nodes lie within them). */
  private fill(source: BufferGeometry, standIn: StandIn, versions: number): void {
    const across = (source as BufferGeometry & { parameters: PlaneParameters }).parameters.widthSegments + 1;
    const { geometry, columns, rows } = standIn;
    for (const name in geometry.attributes) {
      const from = source.attributes[name] as BufferAttribute | undefined;
      const to = geometry.attributes[name] as BufferAttribute;
      if (!from) continue;
      let k = 0;
      for (const r of rows) {
        for (const c of columns) {
          const i = r * across + c;
          for (let n = 0; n < from.itemSize; n++) to.setComponent(k, n, from.getComponent(i, n));
          k++;
        }
      }
      to.needsUpdate = true;
    }
    if (!source.boundingBox) source.computeBoundingBox();
    if (!source.boundingSphere) source.computeBoundingSphere();
    geometry.boundingBox = source.boundingBox!.clone();
    geometry.boundingSphere = source.boundingSphere!.clone();
    standIn.versions = versions;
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
  if (geometry.groups.length > 0 || Object.keys(geometry.morphAttributes).length > 0) return null;
  return { widthSegments: w!, heightSegments: h! };
}
