// Height and ray queries against the displaced terrain, on the CPU in float64 (@shoal/reference's
// terrain, the function the vertex shader displaces the grid to): one implementation for both
// renderers' terrains, which hold the shape in uniforms of the same names.
import { Box3, DoubleSide, BackSide, Matrix3, Matrix4, Ray, Vector2, Vector3, type Intersection, type Object3D, type Raycaster, type Side } from 'three';
import { terrainGradient, terrainHeight } from '@shoal/reference/terrain';
import type { TerrainUniforms } from './TerrainMaterial.js';
import { firstCrossing, marchStep, shapeBounds, terrainParameters } from './terrainSurface.js';

const OWNER = 'createTerrain';

/** What a query needs of a terrain: its transform, grid, and the shape uniforms' values. */
export interface QueryableTerrain extends Object3D {
  readonly size: number;
  readonly segments: number;
  material: { uniforms: object; side: Side; visible: boolean };
}

const shapeOf = (terrain: QueryableTerrain) => terrainParameters(terrain.material.uniforms as TerrainUniforms);

/** The world height of the surface above the world point (x, z); see Terrain.heightAt. */
export function terrainHeightAt(terrain: QueryableTerrain, x: number, z: number): number {
  if (!Number.isFinite(x) || !Number.isFinite(z)) throw new RangeError(`${OWNER}.heightAt: x and z must be finite numbers, got (${String(x)}, ${String(z)})`);
  terrain.updateWorldMatrix(true, false);
  const m = terrain.matrixWorld.elements;
  // the local y axis in the world: vertical, or a height is not along it
  const up = _up.set(m[4]!, m[5]!, m[6]!);
  if (Math.hypot(up.x, up.z) > 1e-6 * Math.abs(up.y) || up.y <= 0) {
    throw new RangeError(`${OWNER}.heightAt: the terrain is tilted or upside down (its up axis is (${up.x.toFixed(3)}, ${up.y.toFixed(3)}, ${up.z.toFixed(3)})); heights are defined for a terrain turned only about the vertical`);
  }
  const local = _point.set(x, 0, z).applyMatrix4(_inverse.copy(terrain.matrixWorld).invert());
  const half = terrain.size / 2;
  if (Math.abs(local.x) > half || Math.abs(local.z) > half) return NaN;
  local.y = terrainHeight(local.x, local.z, shapeOf(terrain));
  return local.applyMatrix4(terrain.matrixWorld).y;
}

/** The ray's first crossing of the displaced surface, pushed to `intersects`; see Terrain.raycast. */
export function raycastTerrain(terrain: QueryableTerrain, raycaster: Raycaster, intersects: Intersection[]): void {
  if (terrain.material.visible === false) return;
  const inverse = _inverse.copy(terrain.matrixWorld).invert();
  // the local ray keeps the world ray's parameter: t is the world distance along it
  const ray = _ray;
  ray.origin.copy(raycaster.ray.origin).applyMatrix4(inverse);
  ray.direction.copy(raycaster.ray.direction).applyMatrix3(_linear.setFromMatrix4(inverse));
  const shape = shapeOf(terrain);
  // every height the shape has now (the geometry's bounds may predate a live change)
  const box = shapeBounds(shape, terrain.size, _box);
  const side = terrain.material.side;
  const hit = firstCrossing(ray, shape, box, raycaster.near, raycaster.far, marchStep(shape, terrain.size, terrain.segments), (fromAbove) => side === DoubleSide || fromAbove === (side !== BackSide));
  if (!hit) return;
  const local = ray.at(hit.t, new Vector3());
  const [gx, gz] = terrainGradient(local.x, local.z, shape);
  const normal = new Vector3(-gx, 1, -gz).applyMatrix3(_normalMatrix.getNormalMatrix(terrain.matrixWorld)).normalize();
  intersects.push({
    distance: hit.t,
    point: local.clone().applyMatrix4(terrain.matrixWorld),
    object: terrain,
    face: null,
    normal,
    uv: new Vector2(local.x / terrain.size + 0.5, 0.5 - local.z / terrain.size),
  });
}

const _up = new Vector3();
const _point = new Vector3();
const _inverse = new Matrix4();
const _normalMatrix = new Matrix3();
const _linear = new Matrix3();
const _ray = new Ray();
const _box = new Box3();
