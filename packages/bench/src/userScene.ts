// A scene as a three.js user has one, not Shoal's own lake: three's standard materials, a
// high-polygon terrain crossing the water, objects wholly above and wholly below it, an
// InstancedMesh of trees, lights and a plain background — and a camera that moves along a path.
import {
  AmbientLight, BoxGeometry, Color, ConeGeometry, DirectionalLight, InstancedMesh, Matrix4, Mesh, MeshBasicMaterial, MeshStandardMaterial,
  PerspectiveCamera, PlaneGeometry, Scene, SphereGeometry, TorusKnotGeometry, type BufferGeometry, type Material,
} from 'three';
import { ScenePassPolicy, WaterSystem, type WaterSystemOptions } from '@shoal/three';
import { createWater2, type Peer } from './peers.js';

export type UserWater = 'none' | 'plane' | 'shoal' | 'shoal sky only' | 'Water2';

export interface UserConfiguration {
  name: string;
  water: UserWater;
  options?: WaterSystemOptions;
  /** Shoal's reflection frustum tightened to the visible water (default true). */
  tightFrustum?: boolean;
  /** The camera holds still (the static-camera case) instead of following the path. */
  still?: boolean;
}

export function userConfigurations(): UserConfiguration[] {
  return [
    { name: 'floor (no water)', water: 'none' },
    { name: 'unlit plane', water: 'plane' },
    { name: 'Shoal, sky reflection only', water: 'shoal sky only' },
    { name: 'Shoal default', water: 'shoal' },
    { name: 'Shoal, whole-target reflection', water: 'shoal', tightFrustum: false },
    // the user's 256² terrain drawn whole in the mirror: what thinning it (reflectionGrids 'auto') saves, and changes
    { name: 'Shoal, whole grids in the reflection', water: 'shoal', options: { reflectionGrids: null } },
    { name: 'Shoal, screen-space reflection', water: 'shoal', options: { reflectionMethod: 'screenSpace' } },
    { name: 'three Water2', water: 'Water2' },
    { name: 'floor, still camera', water: 'none', still: true },
    { name: 'Shoal default, still camera', water: 'shoal', still: true },
    { name: "Shoal 'onChange', still camera", water: 'shoal', options: { reflectionUpdate: 'onChange' }, still: true },
  ];
}

export interface UserScene {
  config: UserConfiguration;
  scene: Scene;
  camera: PerspectiveCamera;
  water: WaterSystem | null;
  /** Puts the camera at step `k` of its path (a still camera stays at step 0). */
  place(k: number): void;
  dispose(): void;
}

/** The side of the user's terrain and of the water laid on it. */
export const USER_SCENE_SIZE = 120;

/** Rolling hills that cross the water (y = 0): heights computed once, on the CPU, as a user's terrain is. */
function terrainGeometry(segments: number): PlaneGeometry {
  const geometry = new PlaneGeometry(USER_SCENE_SIZE, USER_SCENE_SIZE, segments, segments).rotateX(-Math.PI / 2);
  const position = geometry.attributes.position!;
  for (let i = 0; i < position.count; i++) {
    const x = position.getX(i);
    const z = position.getZ(i);
    const bowl = 0.0016 * (x * x + z * z) - 5; // a basin: below the water in the middle, banks around
    position.setY(i, bowl + 1.6 * Math.sin(0.21 * x) * Math.cos(0.17 * z) + 0.5 * Math.sin(0.9 * x + 0.4 * z));
  }
  geometry.computeVertexNormals();
  geometry.computeBoundingBox();
  geometry.computeBoundingSphere();
  return geometry;
}

/** The user's scene without any water: its objects, lights and the camera on its path (both renderers draw these). */
export interface UserSceneContents {
  scene: Scene;
  camera: PerspectiveCamera;
  /** Puts the camera at step `k` of its path (or holds it at step 0). */
  place(k: number, still: boolean): void;
  dispose(): void;
}

export function userSceneContents(aspect: number): UserSceneContents {
  const scene = new Scene();
  scene.background = new Color(0x9fb8d0);
  const sun = new DirectionalLight(0xfff3dd, 2.2);
  sun.position.set(30, 50, -20);
  scene.add(new AmbientLight(0x8797a8, 0.6), sun);
  const owned: Array<BufferGeometry | Material> = [];
  const add = (object: Mesh | InstancedMesh): void => {
    owned.push(object.geometry, object.material as Material);
    scene.add(object);
  };
  add(new Mesh(terrainGeometry(256), new MeshStandardMaterial({ color: 0x5d8a3a, roughness: 0.9 })));
  const ball = new Mesh(new SphereGeometry(4, 64, 32), new MeshStandardMaterial({ color: 0xd04a30, roughness: 0.35, metalness: 0.2 }));
  ball.position.set(-10, 6, 4);
  add(ball);
  const knot = new Mesh(new TorusKnotGeometry(4, 1.2, 200, 24), new MeshStandardMaterial({ color: 0xe0c060, roughness: 0.4 }));
  knot.position.set(12, 0.5, -6); // half in the water
  add(knot);
  for (const [x, z] of [[-4, -10], [6, 8], [0, 2]]) {
    const rock = new Mesh(new BoxGeometry(3, 2, 3), new MeshStandardMaterial({ color: 0x6b6460 }));
    rock.position.set(x!, -3.2, z!); // wholly below the water
    add(rock);
  }
  // trees on the banks, one InstancedMesh
  const trees = new InstancedMesh(new ConeGeometry(1.2, 5, 12), new MeshStandardMaterial({ color: 0x2f5a2a }), 240);
  const m = new Matrix4();
  for (let i = 0; i < trees.count; i++) {
    const angle = i * 2.399963;
    const radius = 46 + 10 * ((i * 0.618034) % 1);
    const x = radius * Math.cos(angle);
    const z = radius * Math.sin(angle);
    trees.setMatrixAt(i, m.makeTranslation(x, 0.0016 * radius * radius - 5 + 4.5, z));
  }
  trees.computeBoundingBox();
  trees.computeBoundingSphere();
  add(trees);
  const camera = new PerspectiveCamera(55, aspect, 0.5, 500);
  const place = (k: number, still: boolean): void => {
    // a slow orbit over the lake, rising and falling: every frame differs
    const t = still ? 0 : k;
    const angle = 0.6 + 0.045 * t;
    camera.position.set(52 * Math.cos(angle), 13 + 4 * Math.sin(0.11 * t), 52 * Math.sin(angle));
    camera.lookAt(0, -1, 0);
    camera.updateMatrixWorld();
  };
  place(0, true);
  return {
    scene,
    camera,
    place,
    dispose() {
      for (const resource of owned) resource.dispose();
      trees.dispose();
    },
  };
}

export function buildUserScene(config: UserConfiguration, aspect: number, time: number): UserScene {
  const contents = userSceneContents(aspect);
  const { scene, camera } = contents;
  let water: WaterSystem | null = null;
  let peer: Peer | null = null;
  let plane: Mesh | null = null;
  if (config.water === 'plane') {
    plane = new Mesh(new PlaneGeometry(USER_SCENE_SIZE, USER_SCENE_SIZE).rotateX(-Math.PI / 2), new MeshBasicMaterial({ color: 0x1b4a52 }));
    scene.add(plane);
  }
  if (config.water === 'shoal' || config.water === 'shoal sky only') {
    water = new WaterSystem({ size: USER_SCENE_SIZE, ...(config.options ?? {}) });
    water.reflection.tightFrustum = config.tightFrustum ?? true;
    water.update(time);
    if (config.water === 'shoal sky only') {
      // the water's shading and refraction copy, without a reflection pass: what the pass costs is the difference
      const policy = new ScenePassPolicy();
      water.passPolicy = { decide: (query, decision) => Object.assign(policy.decide(query, decision), { reflection: false }) };
    }
    scene.add(water);
  }
  if (config.water === 'Water2') {
    peer = createWater2(USER_SCENE_SIZE);
    scene.add(peer.object);
  }
  return {
    config,
    scene,
    camera,
    water,
    place: (k) => contents.place(k, config.still === true),
    dispose() {
      water?.dispose();
      peer?.dispose();
      plane?.geometry.dispose();
      (plane?.material as Material | undefined)?.dispose();
      contents.dispose();
    },
  };
}
