// The underwater view on WebGPURenderer (issue 17; the WebGL pass is passes/UnderwaterPass.ts):
// what an eye under the water meets directly — the bed, the scene's opaque objects, the sky beside
// the water — seen through the water its line of sight crosses (water/path-below.glsl), by the
// law the surface absorbs its own colour by from below.
import { Box3, BufferGeometry, Float32BufferAttribute, Matrix4, Mesh, MeshBasicNodeMaterial, Plane, Sphere, Vector2, Vector4, type Camera } from 'three/webgpu';
import { float, positionGeometry, screenSize, select, uniform, vec2, vec3, vec4, viewport, viewportUV } from 'three/tsl';
import { shoalNodes as n } from './nodes.generated.js';
import type { WaterNodeMaterial } from './WaterNodeMaterial.js';

// three's TSL node types are loose: the graph is built from untyped nodes
// eslint-disable-next-line @typescript-eslint/no-explicit-any
type NodeValue = any;
const _plane = new Plane();

/**
 * One triangle over the view, drawn after the opaque objects and before the surface: the copy of
 * the opaque pass (the water material's own copy node, so three copies once, where this draws,
 * and the surface refracts the same image), each pixel absorbed over the part of its line of sight
 * below the plane. It draws nothing until prepared for a frame (its draw range).
 */
export class UnderwaterView {
  readonly mesh: Mesh;
  private readonly geometry = new BufferGeometry();
  private readonly material = new MeshBasicNodeMaterial();
  private readonly planeView = uniform(new Vector4());
  private readonly projectionInverse = uniform(new Matrix4());
  private readonly orthographic = uniform(0);
  /** A depth sample to NDC z: (1, 0) for WebGPU's [0, 1], (2, −1) for OpenGL's [−1, 1] (the WebGL2 fallback). */
  private readonly ndcFromDepth = uniform(new Vector2(1, 0));

  constructor(water: WaterNodeMaterial) {
    this.geometry.setAttribute('position', new Float32BufferAttribute([-1, -1, 0, 3, -1, 0, -1, 3, 0], 3));
    this.geometry.setDrawRange(0, 0);
    // it stands for no volume in the world: the water's bounds (Box3.setFromObject) leave it out
    this.geometry.boundingBox = new Box3();
    this.geometry.boundingSphere = new Sphere(undefined, -1);
    const u = water.uniforms;
    const material = this.material;
    material.name = 'ShoalUnderwaterNodeMaterial';
    material.depthTest = false;
    material.depthWrite = false;
    material.fog = false;
    // clip space's whole square, at a depth inside WebGPU's [0, 1] and OpenGL's [−1, 1]
    material.vertexNode = vec4((positionGeometry as NodeValue).xy, 0.5, 1);
    // three copies the whole target or drawing buffer: the view's point at its place in it (the
    // copies run down the image; the chunks' coordinates up it)
    const inCopy = (viewport as NodeValue).xy.add((viewportUV as NodeValue).mul((viewport as NodeValue).zw)).div(screenSize);
    const copied = (water.opaqueCopyNode() as NodeValue).sample(inCopy);
    const seen = copied.rgb;
    const depth = (water.opaqueDepthNode() as NodeValue).sample(inCopy).x;
    const up = vec2((viewportUV as NodeValue).x, float(1).sub((viewportUV as NodeValue).y));
    const end = n.shoal_viewFromDepth!(up, depth, this.ndcFromDepth, this.projectionInverse);
    // the line of sight starts at the eye (an orthographic view's at the camera's plane)
    const start = select(this.orthographic.greaterThan(0.5), vec3(end.xy, 0), vec3(0));
    const path = n.shoal_waterPathBelow!(start, end, depth.greaterThanEqual(1), this.planeView);
    // (the copy's alpha kept: a transparent target stays as it was, as on WebGL)
    material.colorNode = vec4(n.shoal_waterAbsorbed!(seen, u.waterColor, n.shoal_waterTransmittance!(u.absorption, path, 0)), copied.a);
    this.mesh = new Mesh(this.geometry, material);
    this.mesh.frustumCulled = false;
    this.mesh.name = 'ShoalWater.underwater';
    // it stands for no geometry in the world: a raycast never meets it
    this.mesh.raycast = () => {};
  }

  /** The next draw absorbs, for `camera`, under the water's world `plane` (the water below it); `zeroToOne`: WebGPU's clip depth. */
  prepare(camera: Camera, plane: Plane, zeroToOne: boolean): void {
    this.projectionInverse.value.copy(camera.projectionMatrix).invert();
    this.orthographic.value = (camera as { isOrthographicCamera?: boolean }).isOrthographicCamera === true ? 1 : 0;
    this.ndcFromDepth.value.set(zeroToOne ? 1 : 2, zeroToOne ? 0 : -1);
    // the plane in the camera's space, formed in double precision
    _plane.copy(plane).applyMatrix4(camera.matrixWorldInverse);
    this.planeView.value.set(_plane.normal.x, _plane.normal.y, _plane.normal.z, _plane.constant);
    this.geometry.setDrawRange(0, 3);
  }

  /** The next draw draws nothing. */
  skip(): void {
    this.geometry.setDrawRange(0, 0);
  }

  dispose(): void {
    this.geometry.dispose();
    this.material.dispose();
  }
}

