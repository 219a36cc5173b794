// The default test scene of the foundation: a Gaussian valley (eq 9 with noise), grass/mud/sand,
// and a flat procedural water plane — all from @shoal/shaders chunks through three's ShaderChunk.
// Used by `npm run render` until the lake scene with reflection and refraction replaces it.
import { readFileSync } from 'node:fs';
import * as THREE from 'three';
import { registerShaderChunks } from '@shoal/shaders';

const here = new URL('.', import.meta.url);
const shader = (name) => readFileSync(new URL(name, here), 'utf8');

export function createTestScene({ time = 0, seed = 1 } = {}) {
  registerShaderChunks(THREE.ShaderChunk);
  const sun = new THREE.Vector3(0.4, 0.6, -0.5).normalize();
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0.55, 0.7, 0.9);

  const terrainGeometry = new THREE.PlaneGeometry(160, 160, 192, 192);
  const terrainMaterial = new THREE.ShaderMaterial({
    vertexShader: shader('terrain.vert.glsl'),
    fragmentShader: shader('terrain.frag.glsl'),
    uniforms: {
      uGaussian: { value: new THREE.Vector4(0, 0, 26, 20) },
      uShape: { value: new THREE.Vector4(-7, 2.5, 0.45, 0.035) },
      uSeed: { value: seed },
      uSunDirection: { value: sun },
      uShoreHeight: { value: 0.6 },
    },
  });
  const terrain = new THREE.Mesh(terrainGeometry, terrainMaterial);
  terrain.frustumCulled = false; // displaced in the vertex shader: the flat bounds are wrong

  const waterGeometry = new THREE.PlaneGeometry(160, 160).rotateX(-Math.PI / 2);
  const waterMaterial = new THREE.ShaderMaterial({
    vertexShader: shader('water.vert.glsl'),
    fragmentShader: shader('water.frag.glsl'),
    uniforms: { uSunDirection: { value: sun }, uTime: { value: time } },
  });
  const water = new THREE.Mesh(waterGeometry, waterMaterial);
  scene.add(terrain, water);

  const camera = new THREE.PerspectiveCamera(50, 1, 0.5, 1000);
  camera.position.set(-62, 22, 58);
  camera.lookAt(0, -1, 0);

  return {
    scene,
    camera,
    dispose() {
      for (const object of [terrainGeometry, terrainMaterial, waterGeometry, waterMaterial]) object.dispose();
    },
  };
}
