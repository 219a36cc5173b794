import * as THREE from 'three';

/** A small unlit box of one colour: a marker whose image is easy to find. */
export function marker(position: [number, number, number], size: [number, number, number], color = 0xffffff): THREE.Mesh {
  const mesh = new THREE.Mesh(new THREE.BoxGeometry(...size), new THREE.MeshBasicMaterial({ color }));
  mesh.position.set(...position);
  mesh.updateMatrixWorld();
  return mesh;
}

/** Frees the geometries and materials of a scene's meshes (not the WaterSystem's: it has dispose()). */
export function disposeMeshes(scene: THREE.Scene): void {
  scene.traverse((object) => {
    const mesh = object as THREE.Mesh;
    if (!mesh.isMesh || object.userData.shoalWater) return;
    mesh.geometry.dispose();
    (mesh.material as THREE.Material).dispose();
  });
}

/** Where a world point lands on a W×H image seen by `camera`: pixel coordinates, top-down. */
export function projectToPixel(point: THREE.Vector3, camera: THREE.Camera, width: number, height: number, mirrored = false): [number, number] {
  const ndc = point.clone().project(camera);
  const x = mirrored ? -ndc.x : ndc.x;
  return [(x * 0.5 + 0.5) * width, (1 - (ndc.y * 0.5 + 0.5)) * height];
}

/** Centroid (in pixel coordinates, centres at +0.5) and count of the pixels whose RGB passes `test`. */
export function centroidWhere(image: { width: number; height: number; data: ArrayLike<number> }, test: (r: number, g: number, b: number) => boolean): { x: number; y: number; count: number } {
  let sx = 0;
  let sy = 0;
  let count = 0;
  for (let y = 0; y < image.height; y++) {
    for (let x = 0; x < image.width; x++) {
      const i = (y * image.width + x) * 4;
      if (test(image.data[i]!, image.data[i + 1]!, image.data[i + 2]!)) {
        sx += x + 0.5;
        sy += y + 0.5;
        count++;
      }
    }
  }
  return { x: sx / count, y: sy / count, count };
}

/** Centroid and count of pixels brighter than `threshold` in channel sum. */
export function brightCentroid(image: { width: number; height: number; data: ArrayLike<number> }, threshold: number): { x: number; y: number; count: number } {
  return centroidWhere(image, (r, g, b) => r + g + b > threshold);
}

export function pixel(image: { width: number; data: ArrayLike<number> }, x: number, y: number): [number, number, number] {
  const i = (Math.floor(y) * image.width + Math.floor(x)) * 4;
  return [image.data[i]!, image.data[i + 1]!, image.data[i + 2]!];
}
