import { Matrix4, type Color, type Object3D } from 'three';
import type { LakeScene } from '@shoal/three';
import type { ReferenceScene, Vec3 } from '@shoal/reference';

const rgb = (c: Color): Vec3 => [c.r, c.g, c.b];

/** Whether the lake's water is drawn: visible, in the lake's scene. */
function drawn(lake: LakeScene): boolean {
  let root: Object3D = lake.water;
  for (let o: Object3D | null = lake.water; o; o = o.parent) {
    if (!o.visible) return false;
    root = o;
  }
  return root === lake.scene;
}

/** The reference's description of a lake scene, read from the very uniforms the GPU renders with. */
export function referenceSceneFromLake(lake: LakeScene): ReferenceScene {
  const t = lake.terrain.material.uniforms;
  const w = lake.water.material.uniforms;
  const s = lake.sky.environment;
  lake.camera.updateMatrixWorld();
  const inverse = new Matrix4().multiplyMatrices(lake.camera.projectionMatrix, lake.camera.matrixWorldInverse).invert();
  return {
    terrain: {
      center: [t.center.value.x, t.center.value.y],
      sigma: [t.sigma.value.x, t.sigma.value.y],
      amplitude: t.amplitude.value,
      base: t.base.value,
      noiseStrength: t.noiseStrength.value,
      noiseScale: t.noiseScale.value,
      seed: t.seed.value,
      size: lake.terrain.size,
      shoreHeight: t.shoreHeight.value,
      shoreBlend: t.shoreBlend.value,
      colorNoiseScale: t.colorNoiseScale.value,
      detailStrength: t.detailStrength.value,
      grass: rgb(t.grassColor.value),
      mud: rgb(t.mudColor.value),
      sand: rgb(t.sandColor.value),
      ambient: rgb(t.ambientColor.value),
    },
    water: {
      size: lake.water.size,
      level: lake.water.level,
      rippleScale: w.rippleScale.value,
      rippleSpeed: w.rippleSpeed.value,
      ripplePeriod: w.ripplePeriod.value,
      normalStrength: w.normalStrength.value,
      ior: w.ior.value,
      waterColor: rgb(w.waterColor.value),
      waterOpacity: w.waterOpacity.value,
      shininess: w.shininess.value,
      specularStrength: w.specularStrength.value,
      time: w.time.value,
      octaves: lake.water.material.octaves,
      // only when set: a scene without it is described as it was
      ...(w.absorption.value.lengthSq() > 0 ? { absorption: w.absorption.value.toArray() as Vec3 } : {}),
      // the terrain's caustics (Terrain.setCaustics), only when on: the bench lights the lake's bed by the lake's own water
      ...(lake.terrain.material.defines.SHOAL_CAUSTICS !== undefined ? { caustics: t.causticsStrength!.value as number } : {}),
      // only when the water is not drawn (taken out of the scene, or hidden): the bed's light judged alone
      ...(drawn(lake) ? {} : { hidden: true }),
    },
    sky: { horizon: rgb(s.skyHorizon), zenith: rgb(s.skyZenith), sun: s.sunDirection.toArray() as Vec3, sunColor: rgb(s.sunColor) },
    camera: { position: lake.camera.position.toArray() as Vec3, inverseViewProjection: inverse.elements.slice() },
  };
}
