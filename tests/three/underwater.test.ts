// What the eye under the water meets directly (issue 17): not through the surface, but through
// the water all the same. An unlit wall crossing the plane, a plain background and a small water
// square are seen from 2 units below the plane; each pixel that does not see the surface is
// expected to be mix(water colour, what it shows, exp(−σ·L)) for the length L of its line of
// sight below the plane: the whole way to the wall beneath it, up to the plane for the wall above
// it and for the sky beside the square, for ever for the sky below the horizon. L is traced here
// in float64 from the scene's geometry (independently of the pass's chunk), as the float64
// reference's LakeReference.tracePrimary absorbs.
import * as THREE from 'three';
import { createHeadlessRenderer, type HeadlessRenderer } from '@shoal/testkit';
import { WaterSystem } from '@shoal/three';
import { floatFrame } from '../helpers/images';

const W = 64;
const SIGMA = [0.1, 0.2, 0.4] as const; // per world unit
const WALL_Z = -10;
const WALL = { x: 6, bottom: -30, top: 6 }; // half-width and height span of the wall
const SIZE = 6; // the water square's side, around (0, 0, WATER_Z): the eye is in it
const WATER_Z = 6;
const WALL_COLOUR = [0.8, 0.5, 0.2] as const; // linear
const SKY_COLOUR = [0.2, 0.4, 0.9] as const;

let kit: HeadlessRenderer;
beforeAll(() => {
  kit = createHeadlessRenderer({ width: W, height: W });
});
afterAll(() => kit.dispose());

function makeCamera(y = -2): THREE.PerspectiveCamera {
  const camera = new THREE.PerspectiveCamera(60, 1, 0.1, 200);
  camera.position.set(0, y, 6);
  camera.lookAt(0, y + 1.5, WALL_Z);
  camera.updateMatrixWorld();
  return camera;
}

/** A frame of the scene into a linear float target (the pass's output unencoded), with what the water's last frame did. */
function frame(options: { absorption?: number | readonly number[]; water?: boolean; refraction?: 'reuse' | 'separate'; camera?: THREE.PerspectiveCamera } = {}) {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color().setRGB(...SKY_COLOUR, THREE.LinearSRGBColorSpace);
  const wall = new THREE.Mesh(new THREE.PlaneGeometry(2 * WALL.x, WALL.top - WALL.bottom), new THREE.MeshBasicMaterial({ color: new THREE.Color().setRGB(...WALL_COLOUR, THREE.LinearSRGBColorSpace) }));
  wall.position.set(0, (WALL.top + WALL.bottom) / 2, WALL_Z);
  scene.add(wall);
  const water = options.water === false ? null : new WaterSystem({ size: SIZE, rippleStrength: 0, normalStrength: 0, specularStrength: 0, waterColor: 0x10304a, refraction: options.refraction ?? 'reuse', absorption: (options.absorption ?? [...SIGMA]) as never });
  if (water) {
    water.position.z = WATER_Z;
    scene.add(water);
  }
  const camera = options.camera ?? makeCamera();
  const image = { data: floatFrame(kit, scene, camera, 2) };
  const lastFrame = water ? { ...water.lastFrame } : null;
  const scatter = water ? water.material.uniforms.waterColor.value.toArray() as number[] : [0, 0, 0];
  water?.dispose();
  wall.geometry.dispose();
  wall.material.dispose();
  return { image, lastFrame, scatter, camera };
}

type Seen = { kind: 'surface' } | { kind: 'wall' | 'sky'; path: number; clipped: boolean; edge: boolean };

/** What the pixel (column, row from the top) sees along its centre's ray, and how far that ray runs below the plane. */
function trace(camera: THREE.PerspectiveCamera, column: number, row: number): Seen {
  const eye = camera.position.clone();
  const through = new THREE.Vector3(((column + 0.5) / W) * 2 - 1, 1 - ((row + 0.5) / W) * 2, 0.5).unproject(camera);
  const dir = through.sub(eye).normalize();
  const tWall = (WALL_Z - eye.z) / dir.z;
  const hit = eye.clone().addScaledVector(dir, tWall);
  const onWall = tWall > 0 && Math.abs(hit.x) <= WALL.x && hit.y >= WALL.bottom && hit.y <= WALL.top;
  const tPlane = -eye.y / dir.y > 0 ? -eye.y / dir.y : Infinity;
  const crossing = eye.clone().addScaledVector(dir, tPlane);
  if (tPlane < (onWall ? tWall : Infinity) && Math.abs(crossing.x) <= SIZE / 2 && Math.abs(crossing.z - WATER_Z) <= SIZE / 2) return { kind: 'surface' };
  // within a pixel's angle (≈ 1/W of the view) of the wall's or the square's edges: left out
  const margin = (2 / W) * Math.max(tWall, 1);
  const nearWallEdge = Math.abs(Math.abs(hit.x) - WALL.x) < margin || Math.abs(hit.y - WALL.bottom) < margin || Math.abs(hit.y - WALL.top) < margin;
  const nearSquare = Number.isFinite(tPlane) && Math.max(Math.abs(crossing.x), Math.abs(crossing.z - WATER_Z)) < SIZE / 2 + (2 / W) * tPlane * 2;
  const end = onWall ? tWall : Infinity;
  return { kind: onWall ? 'wall' : 'sky', path: Math.min(end, tPlane), clipped: tPlane < end, edge: nearWallEdge || nearSquare };
}

describe('what the eye under the water meets directly is seen through the water (WebGL)', () => {
  it.each(['reuse', 'separate'] as const)('each pixel beside the surface is exp(−σ·L) of what it shows over its path L below the plane (%s refraction)', (refraction) => {
    const { image, lastFrame, scatter, camera } = frame({ refraction });
    expect(lastFrame).toMatchObject({ underwater: true });
    const counts = { wall: 0, clipped: 0, sky: 0, endless: 0, surface: 0 };
    let worst = 0;
    for (let row = 0; row < W; row++) {
      for (let column = 0; column < W; column++) {
        const seen = trace(camera, column, row);
        if (seen.kind === 'surface') {
          counts.surface++;
          continue;
        }
        if (seen.edge) continue;
        const colour = seen.kind === 'wall' ? WALL_COLOUR : SKY_COLOUR;
        if (seen.kind === 'wall') counts[seen.clipped ? 'clipped' : 'wall']++;
        else counts[seen.path === Infinity ? 'endless' : 'sky']++;
        const k = (row * W + column) * 4;
        for (let c = 0; c < 3; c++) {
          const t = Math.exp(-SIGMA[c]! * seen.path);
          const expected = scatter[c]! + (colour[c]! - scatter[c]!) * t;
          worst = Math.max(worst, Math.abs(image.data[k + c]! - expected));
        }
      }
    }
    // every kind of line of sight is in the view
    expect(counts.surface).toBeGreaterThan(50);
    expect(counts.sky).toBeGreaterThan(50);
    expect(counts.endless).toBeGreaterThan(50);
    expect(counts.wall).toBeGreaterThan(500);
    expect(counts.clipped).toBeGreaterThan(50);
    // within float32's rounding of the float64 law (measured 3.3e-6 on llvmpipe with a float target
    // and copy; an 8-bit level is 0.004). Absorbed over the whole distance, not clipped at the
    // plane, it is 0.124 off (shown).
    expect(worst).toBeLessThan(3e-5);
  });

  /** The largest difference from the frame without water, over the pixels that do not see the surface. */
  const offBeside = (image: { data: Float32Array }, floor: { data: Float32Array }, camera: THREE.PerspectiveCamera) => {
    let worst = 0;
    for (let row = 0; row < W; row++) {
      for (let column = 0; column < W; column++) {
        const seen = trace(camera, column, row);
        if (seen.kind === 'surface' || seen.edge) continue;
        const k = (row * W + column) * 4;
        for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(image.data[k + c]! - floor.data[k + c]!));
      }
    }
    return worst;
  };

  it('above the water, and without absorption, it draws nothing: beside the surface the frame is the scene\'s own', () => {
    const above = makeCamera(2);
    const withWater = frame({ camera: above });
    expect(withWater.lastFrame).toMatchObject({ underwater: false });
    expect(offBeside(withWater.image, frame({ camera: above, water: false }).image, above)).toBe(0);
    const clear = frame({ absorption: 0 });
    expect(clear.lastFrame).toMatchObject({ underwater: false });
    expect(offBeside(clear.image, frame({ water: false }).image, clear.camera)).toBe(0);
    // (and the absorbing frame below is not the scene's own: the comparison can fail)
    expect(offBeside(frame().image, frame({ water: false }).image, clear.camera)).toBeGreaterThan(0.1);
  });

  it('below the plane but beside the water\'s square (another water\'s, elsewhere), the eye is not in this water: nothing drawn', () => {
    const beside = makeCamera();
    beside.position.x = SIZE; // below the plane, outside the square
    beside.updateMatrixWorld();
    const frameBeside = frame({ camera: beside });
    expect(frameBeside.lastFrame).toMatchObject({ underwater: false });
    expect(offBeside(frameBeside.image, frame({ camera: beside, water: false }).image, beside)).toBe(0);
  });

  it('takes one copy of the opaque pass a frame, which the surface refracts too; not in an override-material render nor to a raycast; without absorption its triangle is not drawn', () => {
    const scene = new THREE.Scene();
    const wall = new THREE.Mesh(new THREE.PlaneGeometry(12, 36), new THREE.MeshBasicMaterial({ color: 0xffffff }));
    wall.position.set(0, -12, WALL_Z);
    const water = new WaterSystem({ size: SIZE, absorption: [...SIGMA] });
    water.position.z = WATER_Z;
    scene.add(wall, water);
    const camera = makeCamera();
    const view = new THREE.WebGLRenderTarget(W, W, { depthBuffer: true });
    kit.renderer.setRenderTarget(view);
    try {
      const counted = { copy: 0, copyWithDepth: 0 };
      for (const name of ['copy', 'copyWithDepth'] as const) {
        const original = water.opaqueCopy[name].bind(water.opaqueCopy) as (...args: never[]) => never;
        water.opaqueCopy[name] = ((...args: never[]) => {
          counted[name]++;
          return original(...args);
        }) as never;
      }
      kit.renderer.render(scene, camera);
      kit.renderer.render(scene, camera);
      expect(water.lastFrame).toMatchObject({ underwater: true, reusedOpaque: true });
      // the surface samples the copy the pass took before drawing over the frame
      expect(counted).toEqual({ copy: 0, copyWithDepth: 2 });
      const calls = () => {
        kit.renderer.render(scene, camera);
        return kit.renderer.info.render.calls;
      };
      // not in a render of the scene with one material for all (a normal or depth pre-pass), nor to a raycast after
      scene.overrideMaterial = new THREE.MeshNormalMaterial();
      kit.renderer.render(scene, camera);
      expect(water.lastFrame.underwater).toBe(false);
      scene.overrideMaterial.dispose();
      scene.overrideMaterial = null;
      kit.renderer.render(scene, camera);
      expect(water.lastFrame.underwater).toBe(true);
      const hits = new THREE.Raycaster(camera.position, new THREE.Vector3(0, 0, -1)).intersectObject(water, true);
      expect(hits.map((hit) => hit.object.name)).not.toContain('ShoalWater.underwater');
      const absorbing = calls();
      water.material.absorption = 0;
      // (the pass's triangle and the mesh's own empty draw)
      expect(calls()).toBe(absorbing - 2);
      expect(water.lastFrame.underwater).toBe(false);
    } finally {
      kit.renderer.setRenderTarget(null);
      view.dispose();
      water.dispose();
      wall.geometry.dispose();
      wall.material.dispose();
    }
  });
});
