import { Box3, type Object3D, type Plane, type Scene } from 'three';
import { planeSpan, spriteBounds, worldBounds } from './PassPolicy.js';

const _box = new Box3();

/**
 * Leaves out of one pass what the pass would clip away whole: the objects that lie entirely
 * beyond a plane (Novén 2017: render only what the texture will sample). Their layers are cleared
 * for the pass and restored after — per object, so their children are still considered, and three
 * skips them before any draw call or shader work. Bounds are three's own (instances, batches and
 * skinning included, see worldBounds); an object with frustumCulled = false may draw outside them,
 * so it is always kept, as three's own culling keeps it. Allocates nothing once its lists have grown.
 */
export class SideCull {
  /** How many objects the last hide() left out. */
  count = 0;
  private readonly objects: Object3D[] = [];
  private readonly masks: number[] = [];
  private readonly span = { min: 0, max: 0 };
  private plane: Plane | null = null;
  private keepFront = true;
  private bias = 0;
  private ignores: ((object: Object3D) => boolean) | null = null;
  /** The traversal callback, made once (a closure per frame would allocate). */
  private readonly visit = (object: Object3D): void => {
    if (object.layers.mask === 0 || object.frustumCulled === false || this.ignores?.(object)) return;
    const drawable = object as Object3D & { isMesh?: boolean; isPoints?: boolean; isLine?: boolean; isSprite?: boolean };
    if (drawable.isSprite) spriteBounds(object, _box);
    else if (!(drawable.isMesh || drawable.isPoints || drawable.isLine) || !worldBounds(object, _box)) return;
    planeSpan(_box, this.plane!, this.span);
    const beyond = this.keepFront ? this.span.max < -this.bias : this.span.min > this.bias;
    if (!beyond) return;
    this.objects[this.count] = object;
    this.masks[this.count] = object.layers.mask;
    this.count++;
    object.layers.mask = 0;
  };

  /**
   * Hides, until restore(), the visible objects wholly on the far side of `plane` (unit normal)
   * from the side kept — its front when keepFront — by more than `bias` (the clip plane's own
   * offset: what lies within it is still drawn). `ignores` names objects never to touch.
   */
  hide(scene: Scene, plane: Plane, keepFront: boolean, bias: number, ignores: ((object: Object3D) => boolean) | null = null): number {
    this.restore();
    this.plane = plane;
    this.keepFront = keepFront;
    this.bias = bias;
    this.ignores = ignores;
    try {
      scene.traverseVisible(this.visit);
    } finally {
      this.plane = null;
      this.ignores = null;
    }
    return this.count;
  }

  /** Gives every hidden object its layers back (in reverse, so an object met twice ends as it began). */
  restore(): void {
    for (let i = this.count - 1; i >= 0; i--) {
      this.objects[i]!.layers.mask = this.masks[i]!;
      this.objects[i] = null as unknown as Object3D; // hold no reference to the user's objects between frames
    }
    this.count = 0;
  }
}
