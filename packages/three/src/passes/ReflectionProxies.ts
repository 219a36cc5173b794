import type { BufferGeometry, Mesh, Object3D, Scene } from 'three';
import type { GridStandIns } from './GridStandIns.js';

/**
 * Swaps, for one pass, each visible object that names a stand-in in
 * `userData.shoalReflectionProxy` (an Object3D, usually its own child with layers.mask = 0) for
 * that stand-in: a coarser copy for what a rippled reflection needs (Shoal's Terrain makes one
 * by default: `reflectionSegments`). The mirror from above the water swaps them; from below it
 * mirrors the bed, which is drawn whole. The object's layers and its receiveShadow and
 * castShadow go to the proxy, and back after. With `grids`, a mesh that names none but is a
 * large plane grid (GridStandIns) is drawn with that grid's coarser copy: its geometry swapped for
 * the pass and put back after. `userData.shoalReflectionProxy = null` keeps an object whole.
 * Allocates nothing once its lists have grown.
 */
export class ReflectionProxies {
  /** How many objects the last swap() replaced. */
  count = 0;
  /** How many meshes the last swap() draws with a grid's stand-in geometry (restore() puts them back). */
  private gridCount = 0;
  /** Coarser copies of users' plane grids, or null: none (WaterSystem's reflectionGrids). */
  grids: GridStandIns | null = null;
  private readonly gridMeshes: Mesh[] = [];
  private readonly gridGeometries: BufferGeometry[] = [];
  private readonly objects: Object3D[] = [];
  private readonly proxies: Object3D[] = [];
  private readonly masks: number[] = [];
  private readonly proxyMasks: number[] = [];
  /** The stand-ins' own receiveShadow and castShadow (bits 1 and 2), put back after. */
  private readonly proxyShadows: number[] = [];
  private readonly visit = (object: Object3D): void => {
    const proxy = object.userData.shoalReflectionProxy as Object3D | null | undefined;
    // null: the object asks to be drawn whole (Shoal's terrain with reflectionSegments null does)
    if (object.layers.mask === 0 || proxy === null) return;
    if (!proxy) {
      // a stand-in swapped in above is drawn as it is
      for (let i = 0; i < this.count; i++) if (this.proxies[i] === object) return;
      const standIn = this.grids?.standInFor(object);
      if (standIn) {
        const mesh = object as Mesh;
        this.gridMeshes[this.gridCount] = mesh;
        this.gridGeometries[this.gridCount] = mesh.geometry;
        this.gridCount++;
        mesh.geometry = standIn;
      }
      return;
    }
    const i = this.count++;
    this.objects[i] = object;
    this.proxies[i] = proxy;
    this.masks[i] = object.layers.mask;
    this.proxyMasks[i] = proxy.layers.mask;
    this.proxyShadows[i] = (proxy.receiveShadow ? 1 : 0) | (proxy.castShadow ? 2 : 0);
    proxy.layers.mask = object.layers.mask;
    object.layers.mask = 0;
    // in the object's shadows, and casting them, as the object itself would in the mirror
    proxy.receiveShadow = object.receiveShadow;
    proxy.castShadow = object.castShadow;
  };

  swap(scene: Scene): number {
    this.restore();
    scene.traverseVisible(this.visit);
    return this.count;
  }

  restore(): void {
    for (let i = this.gridCount - 1; i >= 0; i--) {
      this.gridMeshes[i]!.geometry = this.gridGeometries[i]!;
      this.gridMeshes[i] = null as unknown as Mesh;
      this.gridGeometries[i] = null as unknown as BufferGeometry; // the user's geometry, held no longer than the pass
    }
    this.gridCount = 0;
    for (let i = this.count - 1; i >= 0; i--) {
      this.objects[i]!.layers.mask = this.masks[i]!;
      this.proxies[i]!.layers.mask = this.proxyMasks[i]!;
      this.proxies[i]!.receiveShadow = (this.proxyShadows[i]! & 1) !== 0;
      this.proxies[i]!.castShadow = (this.proxyShadows[i]! & 2) !== 0;
      this.objects[i] = this.proxies[i] = null as unknown as Object3D; // hold no reference to the user's objects between frames
    }
    this.count = 0;
  }
}
