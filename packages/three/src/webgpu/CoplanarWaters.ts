// Several WebGPU waters in one plane, as the WebGL path has them (passes/ReflectionShare.ts): no
// water shows in the passes of a water in its plane (each would mirror the other's surface), and
// coplanar waters alike in what their reflection holds share one mirror per render: the first one
// drawn renders it over all their screen regions, the others sample its image.
import { Box3, Frustum, Matrix4, Plane, type Camera, type Object3D, type Renderer, type Scene } from 'three/webgpu';
import { isCoplanar } from '../passes/ReflectionShare.js';
import type { ReflectedSurface } from '../passes/visibleRegion.js';
import type { DrawnMirror } from './MirrorReflectionNode.js';

/** What a water offers the others in its plane. */
export interface CoplanarWater {
  /** Its plane in the world now. */
  worldPlane(): Plane;
  /** What its reflection's image depends on beside the camera and the plane ('' : it shares nothing). */
  shareKey(): string;
  /** Whether it is drawn in `scene`: in it, and visible with every ancestor. */
  drawsIn(scene: Scene): boolean;
  /** Its surface mesh (hidden while another water in its plane draws a pass). */
  readonly surface: Object3D;
  /** Its corners and ripples' reach, for the shared mirror's region. */
  reflectedSurface(): ReflectedSurface;
}

interface Published {
  /** renderer.info.calls right after the mirror drew: another render() since ends the sharing. */
  calls: number;
  camera: number;
  key: string;
  owner: WeakRef<CoplanarWater>;
  plane: Plane;
  drawn: DrawnMirror;
}

const _frustum = new Frustum();
const _viewProjection = new Matrix4();
const _box = new Box3();

/** The live waters, and each renderer's mirrors published in its current render. */
export class CoplanarWaters {
  private readonly members = new Set<WeakRef<CoplanarWater>>();
  private readonly published = new WeakMap<Renderer, Published[]>();
  /** The lists of published mirrors, to withdraw a disposed water's (the map cannot be walked). */
  private readonly lists = new Set<WeakRef<Published[]>>();
  private readonly hidden: Object3D[] = [];

  add(water: CoplanarWater): WeakRef<CoplanarWater> {
    const ref = new WeakRef(water);
    this.members.add(ref);
    return ref;
  }

  /** A disposed water: it neither hides others nor is sampled any more, nor are its targets held here. */
  remove(ref: WeakRef<CoplanarWater>): void {
    this.members.delete(ref);
    for (const listRef of this.lists) {
      const list = listRef.deref();
      if (!list) {
        this.lists.delete(listRef);
        continue;
      }
      for (let i = list.length - 1; i >= 0; i--) if (list[i]!.owner === ref) list.splice(i, 1);
    }
  }

  /** The other waters drawn in `scene` in `water`'s plane (any settings). */
  private *inPlaneOf(water: CoplanarWater, scene: Scene): Generator<CoplanarWater> {
    const plane = water.worldPlane();
    for (const ref of this.members) {
      const other = ref.deref();
      if (!other) {
        this.members.delete(ref);
        continue;
      }
      if (other !== water && other.drawsIn(scene) && isCoplanar(other.worldPlane(), plane)) yield other;
    }
  }

  /** Hides, until show(), every other water in `water`'s plane: none shows in its passes. */
  hide(water: CoplanarWater, scene: Scene): void {
    this.show();
    for (const other of this.inPlaneOf(water, scene)) {
      if (!other.surface.visible) continue;
      other.surface.visible = false;
      this.hidden.push(other.surface);
    }
  }

  show(): void {
    for (const surface of this.hidden) surface.visible = true;
    this.hidden.length = 0;
  }

  /**
   * The surfaces a mirror drawn for `water` covers: its own and those of the waters alike in its
   * plane that `camera` sees (the shared image must hold what each samples).
   */
  servedSurfaces(water: CoplanarWater, scene: Scene, camera: Camera, out: ReflectedSurface[]): ReflectedSurface[] {
    out.length = 0;
    out.push(water.reflectedSurface());
    const key = water.shareKey();
    if (key === '') return out;
    _viewProjection.multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse);
    _frustum.setFromProjectionMatrix(_viewProjection, camera.coordinateSystem);
    for (const other of this.inPlaneOf(water, scene)) {
      if (other.shareKey() !== key) continue;
      const mesh = other.surface as Object3D & { geometry: { boundingBox: Box3 | null; computeBoundingBox(): void } };
      if (!mesh.geometry.boundingBox) mesh.geometry.computeBoundingBox();
      if (_frustum.intersectsBox(_box.copy(mesh.geometry.boundingBox!).applyMatrix4(mesh.matrixWorld))) out.push(other.reflectedSurface());
    }
    return out;
  }

  /** Notes the mirror `owner` just drew for `camera` (its target and depth), for the others in its plane this render. */
  publish(renderer: Renderer, owner: WeakRef<CoplanarWater>, camera: Camera, drawn: DrawnMirror): void {
    const water = owner.deref();
    if (!water || water.shareKey() === '') return;
    let list = this.published.get(renderer);
    if (!list) {
      this.published.set(renderer, (list = []));
      this.lists.add(new WeakRef(list));
    }
    // one entry per owner, rewritten each render (a steady frame allocates nothing); what was
    // published before another render() is never matched (find() compares the call count)
    let entry = list.find((p) => p.owner === owner);
    if (!entry) list.push((entry = { calls: 0, camera: 0, key: '', owner, plane: new Plane(), drawn }));
    entry.calls = renderer.info.calls;
    entry.camera = camera.id;
    entry.key = water.shareKey();
    entry.plane.copy(water.worldPlane());
    entry.drawn = drawn;
  }

  /** The mirror a water alike in `water`'s plane drew for `camera` in this render, or null. */
  find(renderer: Renderer, water: CoplanarWater, camera: Camera): DrawnMirror | null {
    const list = this.published.get(renderer);
    if (!list) return null;
    const key = water.shareKey();
    if (key === '') return null;
    const plane = water.worldPlane();
    for (const p of list) {
      const owner = p.owner.deref();
      if (owner && owner !== water && this.members.has(p.owner) && p.calls === renderer.info.calls && p.camera === camera.id && p.key === key && isCoplanar(p.plane, plane)) return p.drawn;
    }
    return null;
  }
}

/** The WebGPU waters of this copy of Shoal. */
export const coplanarWaters = new CoplanarWaters();
