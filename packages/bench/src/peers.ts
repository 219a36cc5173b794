// three.js's own water objects, configured as their examples do, for the side-by-side sweep.
// Their normal maps are image files in the examples; here they are made procedurally (DataTexture)
// from the reference fBm, since the project ships no images.
import { DataTexture, PlaneGeometry, RepeatWrapping, RGBAFormat, UnsignedByteType, Vector2, Vector3, type Object3D } from 'three';
import { Water as Water2 } from 'three/examples/jsm/objects/Water2.js';
import { Water as Water1 } from 'three/examples/jsm/objects/Water.js';
import { fbmGrad } from '@shoal/reference';

/** A tiling-free 256² normal map from fBm gradients (tangent space, +z up, encoded as RGB). */
export function proceduralNormalMap(seed: number, size = 256): DataTexture {
  const data = new Uint8Array(size * size * 4);
  for (let j = 0; j < size; j++) {
    for (let i = 0; i < size; i++) {
      const g = fbmGrad((i / size) * 8, (j / size) * 8, seed, 4, 2, 0.5);
      const n = [-0.25 * g[1], -0.25 * g[2], 1];
      const l = Math.hypot(n[0]!, n[1]!, n[2]!);
      const k = (j * size + i) * 4;
      data[k] = Math.round(((n[0]! / l) * 0.5 + 0.5) * 255);
      data[k + 1] = Math.round(((n[1]! / l) * 0.5 + 0.5) * 255);
      data[k + 2] = Math.round(((n[2]! / l) * 0.5 + 0.5) * 255);
      data[k + 3] = 255;
    }
  }
  const texture = new DataTexture(data, size, size, RGBAFormat, UnsignedByteType);
  texture.wrapS = texture.wrapT = RepeatWrapping;
  texture.needsUpdate = true;
  return texture;
}

/**
 * Frees a peer's material and the render-target textures its uniforms hold. Neither Water2 nor
 * Water has a dispose() of its own; their targets are reachable only through these uniforms (one
 * of the flaws Shoal avoids).
 */
function disposeThroughUniforms(water: Object3D, names: readonly string[]): void {
  const material = (water as unknown as { material: { uniforms: Record<string, { value: { dispose?: () => void } | null }>; dispose(): void } }).material;
  for (const name of names) material.uniforms[name]?.value?.dispose?.();
  material.dispose();
  water.removeFromParent();
}

export interface Peer {
  object: Object3D;
  dispose(): void;
}

/** three's Water2 (Reflector + Refractor, flow-mapped normal maps), as in webgl_water. */
export function createWater2(size: number): Peer {
  const normalMap0 = proceduralNormalMap(1);
  const normalMap1 = proceduralNormalMap(2);
  const geometry = new PlaneGeometry(size, size);
  const water = new Water2(geometry, { color: 0xffffff, scale: 4, flowDirection: new Vector2(1, 1), textureWidth: 512, textureHeight: 512, normalMap0, normalMap1 });
  water.rotation.x = -Math.PI / 2;
  return {
    object: water,
    dispose() {
      geometry.dispose();
      normalMap0.dispose();
      normalMap1.dispose();
      disposeThroughUniforms(water, ['tReflectionMap', 'tRefractionMap']);
    },
  };
}

/** three's Water (reflection only, one scrolling normal map), as in webgl_shaders_ocean. */
export function createWater1(size: number, sunDirection: Vector3): Peer {
  const normals = proceduralNormalMap(3);
  const geometry = new PlaneGeometry(size, size);
  const water = new Water1(geometry, { textureWidth: 512, textureHeight: 512, waterNormals: normals, sunDirection, sunColor: 0xffffff, waterColor: 0x001e0f, distortionScale: 3.7 });
  water.rotation.x = -Math.PI / 2;
  return {
    object: water,
    dispose() {
      geometry.dispose();
      normals.dispose();
      disposeThroughUniforms(water, ['mirrorSampler']);
    },
  };
}
