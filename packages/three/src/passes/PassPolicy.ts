import { Box3, Color, Frustum, Matrix4, Quaternion, Vector3, type BufferGeometry, type Camera, type Material, type Object3D, type Plane, type Scene } from 'three';

/** What a frame shows of the water, for deciding which passes it needs. */
export interface PassQuery {
  scene: Scene;
  camera: Camera;
  /** The water plane (unit normal, front side = the surface's local +y). */
  plane: Plane;
  cameraInFront: boolean;
  /** The water surface's world bounds. */
  surfaceBounds: Box3;
  /** Objects the passes never need to draw for their own sake (the water surfaces, the analytic sky). */
  ignores(object: Object3D): boolean;
  /** Whether the sky can be shaded analytically where nothing is rendered (a Shoal sky, or a plain background). */
  skyIsAnalytic: boolean;
  /**
   * Whether the frame may use the copy of the opaque pass ('reuse' refraction, 'screenSpace'
   * reflection): only then do transparent objects matter (PassDecision.transparentNear/Beyond).
   */
  opaqueCopyInUse?: boolean;
}

export interface PassDecision {
  /** Whether the water is in view at all; when not, nothing runs and its resources are kept for the next frame. */
  inView: boolean;
  /** The mirrored view of the camera's side. */
  reflection: boolean;
  /** The view beyond the surface (a separate pass or the copy of the opaque pass). */
  refraction: boolean;
  /**
   * A transparent object lies on the camera's side (near) or beyond the surface (beyond). The copy
   * of the opaque pass is taken before three draws transparent objects, so it lacks them: a
   * reflection found in it ('screenSpace') or a refraction reusing it ('reuse') would not show
   * them, and the planar or the separate pass is drawn instead for that frame. Unset: none.
   */
  transparentNear?: boolean;
  transparentBeyond?: boolean;
}

/** Decides, each frame, which of the water's passes the frame needs. Replace it on a WaterSystem (`water.passPolicy`) to decide otherwise. */
export interface PassPolicy {
  decide(query: PassQuery, decision: PassDecision): PassDecision;
}

const _frustum = new Frustum();
const _viewProjection = new Matrix4();
const _box = new Box3();
const _centre = new Vector3();
const _extent = new Vector3();
const _rotation = new Quaternion();

/**
 * An object's world bounds through three's own helpers: instances, batches and skinning included.
 * Like three's own culling, a bounds computed once is kept: after moving instances or posing a
 * skeleton far from where it was, call the object's computeBoundingBox().
 */
export function worldBounds(object: Object3D, target: Box3): Box3 | null {
  // InstancedMesh, BatchedMesh and SkinnedMesh keep bounds of their own (over instances, batches,
  // the posed skeleton); other objects have their geometry's.
  const own = object as Object3D & { boundingBox?: Box3 | null; computeBoundingBox?: () => void; geometry?: BufferGeometry };
  if (typeof own.computeBoundingBox === 'function' && 'boundingBox' in own) {
    if (own.boundingBox === null) own.computeBoundingBox();
    if (own.boundingBox) return target.copy(own.boundingBox).applyMatrix4(object.matrixWorld);
  }
  const geometry = own.geometry;
  if (!geometry) return null;
  if (!geometry.boundingBox) geometry.computeBoundingBox();
  return target.copy(geometry.boundingBox!).applyMatrix4(object.matrixWorld);
}

/**
 * A sprite turns to face each camera: its bounds are the box around every way it can turn (a
 * sphere of its quad's half-diagonal at its world scale, around its world position).
 */
export function spriteBounds(object: Object3D, target: Box3): Box3 {
  object.matrixWorld.decompose(_centre, _rotation, _extent);
  const reach = Math.SQRT1_2 * Math.max(Math.abs(_extent.x), Math.abs(_extent.y));
  return target.setFromCenterAndSize(_centre, _extent.setScalar(2 * reach));
}

/** The range of signed distances of a box's points to a plane: [min, max] written to out. */
export function planeSpan(box: Box3, plane: Plane, out: { min: number; max: number }): void {
  box.getCenter(_centre);
  box.getSize(_extent).multiplyScalar(0.5);
  const n = plane.normal;
  const middle = plane.distanceToPoint(_centre);
  const reach = Math.abs(n.x) * _extent.x + Math.abs(n.y) * _extent.y + Math.abs(n.z) * _extent.z;
  out.min = middle - reach;
  out.max = middle + reach;
}

/**
 * The default policy ("no pass the frame does not use"): nothing when the water is outside the
 * view frustum; the reflection when something stands on the camera's side of the plane, or when
 * the sky there cannot be shaded analytically; the refraction when something lies beyond it.
 * One traversal of the visible scene per frame, allocating nothing.
 */
export class ScenePassPolicy implements PassPolicy {
  /** false: both passes every frame the water is in view. */
  skipEmptyPasses = true;
  private front = false;
  private back = false;
  private frontTransparent = false;
  private backTransparent = false;
  /** This frame looks for transparent objects (the query's opaqueCopyInUse). */
  private transparency = false;
  private query: PassQuery | null = null;
  private readonly span = { min: 0, max: 0 };
  /** The traversal callback, made once (a closure per frame would allocate). */
  private readonly visit = (object: Object3D): void => {
    const query = this.query!;
    const sidesKnown = this.front && this.back;
    if ((sidesKnown && (!this.transparency || (this.frontTransparent && this.backTransparent))) || query.ignores(object)) return;
    const drawable = object as Object3D & { isMesh?: boolean; isPoints?: boolean; isLine?: boolean; isSprite?: boolean; material?: Material | Material[] };
    // a transparent object the camera draws: on its layers (its frustum is tested below)
    const transparent = this.transparency && isTransparent(drawable.material) && object.layers.test(query.camera.layers);
    // with both sides known, only a transparent object can tell more: the others' bounds are not needed
    if (sidesKnown && !transparent) return;
    if (drawable.isSprite) spriteBounds(object, _box);
    else if (!(drawable.isMesh || drawable.isPoints || drawable.isLine) || !worldBounds(object, _box)) return;
    planeSpan(_box, query.plane, this.span);
    const seen = transparent && _frustum.intersectsBox(_box);
    if (this.span.max > 0) {
      this.front = true;
      this.frontTransparent ||= seen;
    }
    if (this.span.min < 0) {
      this.back = true;
      this.backTransparent ||= seen;
    }
  };

  decide(query: PassQuery, decision: PassDecision): PassDecision {
    const camera = query.camera;
    _viewProjection.multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse);
    decision.inView = _frustum.setFromProjectionMatrix(_viewProjection).intersectsBox(query.surfaceBounds);
    if (!decision.inView) {
      decision.reflection = decision.refraction = false;
      return decision;
    }
    this.front = this.back = this.frontTransparent = this.backTransparent = false;
    this.transparency = query.opaqueCopyInUse === true;
    // with every pass drawn anyway, the walk is needed only to find transparent objects
    if (this.skipEmptyPasses || this.transparency) {
      this.query = query;
      try {
        query.scene.traverseVisible(this.visit);
      } finally {
        this.query = null;
      }
    }
    decision.transparentNear = query.cameraInFront ? this.frontTransparent : this.backTransparent;
    decision.transparentBeyond = query.cameraInFront ? this.backTransparent : this.frontTransparent;
    if (!this.skipEmptyPasses) {
      decision.reflection = decision.refraction = true;
      return decision;
    }
    const near = query.cameraInFront ? this.front : this.back;
    const far = query.cameraInFront ? this.back : this.front;
    // A sky that cannot be shaded analytically is rendered: on the camera's side by the reflection,
    // and, seen from below, beyond the surface by the refraction.
    decision.reflection = near || !query.skyIsAnalytic;
    decision.refraction = far || (!query.cameraInFront && !query.skyIsAnalytic);
    return decision;
  }
}

/** Whether a material draws after the opaque objects: in three's transparent or transmissive list. */
function drawsLate(m: Material): boolean {
  return m.visible && (m.transparent || ((m as Material & { transmission?: number }).transmission ?? 0) > 0);
}

/** Whether an object draws after the opaque objects (any of its materials). */
function isTransparent(material: Material | Material[] | undefined): boolean {
  if (!material) return false;
  if (!Array.isArray(material)) return drawsLate(material);
  for (const m of material) if (drawsLate(m)) return true;
  return false;
}

/** Whether a background can be shaded analytically: none, or a plain colour. */
export function isAnalyticBackground(background: Scene['background']): boolean {
  return background === null || (background as Color).isColor === true;
}
