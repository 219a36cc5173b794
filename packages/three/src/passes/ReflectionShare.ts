// Coplanar waters share one reflection per renderer, camera and frame: the mirror image of the
// scene in a plane is the same whichever water in that plane samples it. The first of them drawn
// in a frame renders the mirror over the union of their screen regions and publishes it; the
// others sample its target through their own lookup matrices and draw no pass of their own.
import { Plane, type Camera, type Scene, type WebGLRenderer } from 'three';
import type { ReflectedSurface, ReflectionPass } from './ReflectionPass.js';

/** What a water brings to a shared reflection (WaterSystem implements it). */
export interface ReflectionSharer {
  /** Its plane in the world as its world matrix has it now (unit normal, front = its surface's +y). */
  worldPlane(target: Plane): Plane;
  /** What two waters must have alike to sample one target: its size, clipping, layers and update policy. */
  shareKey(): string;
  /** Whether it is drawn in `scene`: in it, and visible with every ancestor. */
  drawsIn(scene: Scene): boolean;
  /** Its surface, where `camera` sees it in `scene` this frame; null where it does not. */
  sharedSurface(scene: Scene, camera: Camera): ReflectedSurface | null;
  /** Shows or hides its surface mesh (a coplanar water's passes hide it: it lies in their plane). */
  showSurface(visible: boolean): void;
}

interface Published {
  frame: number;
  camera: Camera;
  plane: Plane;
  key: string;
  pass: ReflectionPass;
  owner: ReflectionSharer;
}

const _plane = new Plane();

/** The same plane, facing the same way (to float rounding of world matrices). */
export function isCoplanar(a: Plane, b: Plane): boolean {
  return a.normal.dot(b.normal) > 1 - 1e-9 && Math.abs(a.constant - b.constant) <= 1e-6 * Math.max(1, Math.abs(a.constant));
}

/**
 * Where `renderer` is in its frames: three counts every render() call, the passes' own included,
 * so a reflection published after its owner's passes is this frame's while the count stands
 * (carry() moves it past other waters' passes; any other render() in between ends the sharing).
 */
function frameOf(renderer: WebGLRenderer): number {
  return renderer.info.render.frame;
}

/** The registry of live waters and of this frame's published reflections. */
export class ReflectionShare {
  private readonly members = new Set<WeakRef<ReflectionSharer>>();
  private readonly published = new WeakMap<WebGLRenderer, Published[]>();
  /** Disposed owners: what they published this frame is not sampled (older frames never are). */
  private readonly retired = new WeakSet<ReflectionSharer>();

  join(member: ReflectionSharer): void {
    this.members.add(new WeakRef(member));
  }

  leave(member: ReflectionSharer): void {
    for (const ref of this.members) if (ref.deref() === member || ref.deref() === undefined) this.members.delete(ref);
  }

  /**
   * The other live waters drawn in `scene` in `owner`'s plane (same orientation): `coplanar` gets
   * every one, since a water lying in the plane must not show in its passes; `surfaces` gets `own` and the surfaces of
   * those alike in `shareKey` that `camera` sees in `scene`, which a reflection drawn by `owner` serves.
   */
  coplanarWith(owner: ReflectionSharer, own: ReflectedSurface, plane: Plane, scene: Scene, camera: Camera, coplanar: ReflectionSharer[], surfaces: ReflectedSurface[]): void {
    coplanar.length = 0;
    surfaces.length = 0;
    surfaces.push(own);
    const key = owner.shareKey();
    for (const ref of this.members) {
      const member = ref.deref();
      if (member === undefined) {
        this.members.delete(ref);
        continue;
      }
      if (member === owner || !isCoplanar(member.worldPlane(_plane), plane) || !member.drawsIn(scene)) continue;
      coplanar.push(member);
      if (member.shareKey() !== key) continue;
      const surface = member.sharedSurface(scene, camera);
      if (surface) surfaces.push(surface);
    }
  }

  /** Records that `pass` holds this frame's reflection in `plane` for `camera` (call after the owner's passes). */
  publish(renderer: WebGLRenderer, camera: Camera, plane: Plane, owner: ReflectionSharer, pass: ReflectionPass): void {
    const frame = frameOf(renderer);
    let list = this.published.get(renderer);
    if (!list) this.published.set(renderer, (list = []));
    // one entry per owner, rewritten each frame (a steady frame allocates nothing); entries of
    // earlier frames are never matched
    let entry = list.find((p) => p.owner === owner);
    if (!entry) list.push((entry = { frame, camera, plane: new Plane(), key: '', pass, owner }));
    entry.frame = frame;
    entry.camera = camera;
    entry.plane.copy(plane);
    entry.key = owner.shareKey();
    entry.pass = pass;
  }

  /** A reflection another water drew this frame, for this camera in this plane, that `member` may sample; or null. */
  find(renderer: WebGLRenderer, camera: Camera, plane: Plane, member: ReflectionSharer): ReflectionPass | null {
    const frame = frameOf(renderer);
    const list = this.published.get(renderer);
    if (!list) return null;
    const key = member.shareKey();
    for (const p of list) {
      if (p.frame === frame && p.camera === camera && p.owner !== member && p.key === key && !this.retired.has(p.owner) && isCoplanar(p.plane, plane)) return p.pass;
    }
    return null;
  }

  /** Another water's passes ran render() from count `before` to `after`: what was current stays current. */
  carry(renderer: WebGLRenderer, before: number, after: number): void {
    const list = this.published.get(renderer);
    if (!list || before === after) return;
    for (const p of list) if (p.frame === before) p.frame = after;
  }

  /** Leaves the registry and withdraws what `owner` published (it is being disposed). */
  withdraw(owner: ReflectionSharer): void {
    this.leave(owner);
    this.retired.add(owner);
  }
}

/** The one registry every WaterSystem of this copy of Shoal shares. */
export const reflectionShare = new ReflectionShare();
