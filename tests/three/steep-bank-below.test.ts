// A steep bank seen from under the water, inside Snell's window (issue 17: no hard edge at the
// shoreline). Each window pixel of flat water shows T·(the bank above the water, where the ray
// leaving the water meets it) + R·(the bank under the water, where the mirrored ray meets it),
// and both points are known in closed form: Snell's law bends the ray, a plane stops it. The
// paper's lookup takes the bent ray's direction as if what it meets were far away (exact for the
// sky): the bank near the waterline is as near as anything gets, so the window shows the wrong
// part of it, and the line steps. With lookups 'traced' the bent ray is marched to the depth of
// what stands above the water. The bank's colour varies strongly along its slope, so the straight
// and the bent lookups differ; the water's constant opacity is 0 (the documented approximation's
// share of its colour, by design) and nothing absorbs: the optics alone are compared.
import * as THREE from 'three';
import { createHeadlessRenderer, type HeadlessRenderer } from '@shoal/testkit';
import { floatFrame } from '../helpers/images';
import { Sky, WaterSystem, type WaterSystemOptions } from '@shoal/three';

const W = 96;
const IOR = 1.33;
const BANK = (58 * Math.PI) / 180; // the bank: y = tan(58°) · x, under the water for x < 0, the line x = 0
const SLOPE = Math.tan(BANK);
const VIEW = (42 * Math.PI) / 180; // the line seen 42° from the vertical: inside the 48.6° window, steeper than the bank's 32° complement
const REACH = 60; // what is compared: points met within this distance

/** The bank's colour at a point of it (the shader below, in float64). */
const bankColour = (p: THREE.Vector3): number[] => [0.45 + 0.35 * Math.sin(0.25 * p.y), 0.35 + 0.25 * Math.sin(0.2 * p.y + 0.1 * p.z), 0.2];
const BANK_SHADER = 'varying vec3 vWorld; void main() { gl_FragColor = vec4(0.45 + 0.35 * sin(0.25 * vWorld.y), 0.35 + 0.25 * sin(0.2 * vWorld.y + 0.1 * vWorld.z), 0.2, 1.0); }';

let kit: HeadlessRenderer;
beforeAll(() => {
  kit = createHeadlessRenderer({ width: W, height: W });
});
afterAll(() => kit.dispose());

/** 10 units under and beside the line's point (0, 0, 0), looking at it. */
function camera(): THREE.PerspectiveCamera {
  const c = new THREE.PerspectiveCamera(40, 1, 0.1, 500);
  c.position.set(-10 * Math.sin(VIEW), -10 * Math.cos(VIEW), 0);
  c.lookAt(0, 0, 0);
  c.updateMatrixWorld();
  return c;
}

function pixelRay(eye: THREE.PerspectiveCamera, column: number, row: number): THREE.Vector3 {
  return new THREE.Vector3(((column + 0.5) / W) * 2 - 1, 1 - ((row + 0.5) / W) * 2, 0.5).unproject(eye).sub(eye.position).normalize();
}

/** Where the ray o + t·d first meets the bank plane, or null (not ahead, or past REACH). */
function onBank(o: THREE.Vector3, d: THREE.Vector3): THREE.Vector3 | null {
  const t = (SLOPE * o.x - o.y) / (d.y - SLOPE * d.x);
  return t > 0 && t < REACH ? o.clone().addScaledVector(d, t) : null;
}

/** Whether pixel (column, row)'s ray meets the surface before the bank (null: neither, or the bank above the water). */
function seesSurface(eye: THREE.PerspectiveCamera, column: number, row: number): boolean | null {
  const d = pixelRay(eye, column, row);
  const o = eye.position;
  const tPlane = d.y > 0 ? -o.y / d.y : Infinity;
  const tBank = (SLOPE * o.x - o.y) / (d.y - SLOPE * d.x);
  const first = Math.min(tPlane, tBank > 0 ? tBank : Infinity);
  if (!(first < REACH)) return null;
  if (tPlane === first) return o.x + tPlane * d.x < 0; // the plane over the bank is under the ground
  return o.y + tBank * d.y < 0 ? false : null;
}

/** Exact Fresnel reflectance (unpolarised) at incidence cosine c from index n1 into n2. */
function fresnel(c: number, n1: number, n2: number): number {
  const s2 = (n1 / n2) ** 2 * (1 - c * c);
  if (s2 >= 1) return 1;
  const t = Math.sqrt(1 - s2);
  const rs = (n1 * c - n2 * t) / (n1 * c + n2 * t);
  const rp = (n1 * t - n2 * c) / (n1 * t + n2 * c);
  return 0.5 * (rs * rs + rp * rp);
}

/** The float64 colour of a window pixel of flat water seen from below, or null where it is not one whose both rays meet the bank within REACH, where the image shows it. */
function truth(eye: THREE.PerspectiveCamera, column: number, row: number): number[] | null {
  if (seesSurface(eye, column, row) !== true) return null;
  const d = pixelRay(eye, column, row);
  const at = eye.position.clone().addScaledVector(d, -eye.position.y / d.y);
  const c = d.y; // cos of incidence on the plane, normal +y
  const s2 = IOR * IOR * (1 - c * c);
  if (s2 >= 1) return null; // outside the window
  const bent = new THREE.Vector3(d.x * IOR, 0, d.z * IOR).setY(Math.sqrt(1 - s2));
  const mirrored = new THREE.Vector3(d.x, -d.y, d.z);
  const [up, down] = [onBank(at, bent), onBank(at, mirrored)];
  if (!up || !down || up.y < 0 || down.y > 0) return null;
  // what the ray meets must be in the image the lookup reads: seen from the eye through the water
  // over the water, not hidden behind the bank under it (where the sight line crosses the plane
  // over the land), and inside the view
  const sight = up.clone().sub(eye.position);
  if (eye.position.x + (-eye.position.y / sight.y) * sight.x > 0) return null;
  const image = up.clone().project(eye);
  if (Math.abs(image.x) > 0.98 || Math.abs(image.y) > 0.98) return null;
  // and resolved there: one pixel of the image spans under 0.6 units of the bank (its colour
  // changes by at most 0.053 across it), else the image's own sampling decides
  const nextPixel = new THREE.Vector3(image.x, image.y + 2 / W, 0.5).unproject(eye).sub(eye.position).normalize();
  const there = onBank(eye.position, nextPixel);
  if (!there || there.distanceTo(up) > 0.6) return null;
  const f = fresnel(c, IOR, 1);
  const [a, b] = [bankColour(up), bankColour(down)];
  return a.map((v, i) => (1 - f) * v + f * b[i]!);
}

function frame(eye: THREE.Camera, water: Partial<WaterSystemOptions>, extra?: THREE.Object3D) {
  const scene = new THREE.Scene();
  const sky = new Sky();
  const bankMaterial = new THREE.ShaderMaterial({
    vertexShader: 'varying vec3 vWorld; void main() { vec4 w = modelMatrix * vec4(position, 1.0); vWorld = w.xyz; gl_Position = projectionMatrix * viewMatrix * w; }',
    fragmentShader: BANK_SHADER,
  });
  const bank = new THREE.Mesh(new THREE.PlaneGeometry(200, 200).rotateX(-Math.PI / 2).rotateZ(BANK), bankMaterial);
  scene.add(sky, bank);
  if (extra) scene.add(extra);
  const system = new WaterSystem({ size: 200, resolutionScale: 1, environment: sky.environment, ior: IOR, fresnel: 'exact', normalStrength: 0, rippleStrength: 0, specularStrength: 0, waterOpacity: 0, ...water });
  scene.add(system);
  system.update(0);
  const pixels = floatFrame(kit, scene, eye, 2);
  const lastFrame = { ...system.lastFrame };
  system.dispose();
  sky.dispose();
  bank.geometry.dispose();
  bankMaterial.dispose();
  return { pixels, lastFrame };
}

/** Over the window pixels the truth knows: the mean and the 99th percentile of the largest channel's difference (linear), and how many. */
function againstTruth(eye: THREE.PerspectiveCamera, pixels: ArrayLike<number>): { mean: number; p99: number; count: number } {
  const errors: number[] = [];
  for (let row = 1; row < W - 1; row++) {
    for (let column = 1; column < W - 1; column++) {
      const expected = truth(eye, column, row);
      if (!expected) continue;
      // and its neighbours too: a pixel beside the line mixes in its filtering what lies across it
      if ([[-1, 0], [1, 0], [0, -1], [0, 1]].some(([dc, dr]) => !truth(eye, column + dc!, row + dr!))) continue;
      errors.push(Math.max(...expected.map((v, c) => Math.abs(pixels[(row * W + column) * 4 + c]! - v))));
    }
  }
  errors.sort((a, b) => a - b);
  return { mean: errors.reduce((s, e) => s + e, 0) / errors.length, p99: errors[Math.floor(0.99 * (errors.length - 1))]!, count: errors.length };
}

/** The largest colour step (linear) between horizontally or vertically neighbouring pixels where one sees the surface and the other the bank under the water. */
function stepAcross(eye: THREE.PerspectiveCamera, pixels: ArrayLike<number>): { worst: number; pairs: number } {
  let worst = 0;
  let pairs = 0;
  for (let row = 2; row < W - 3; row++) {
    for (let column = 2; column < W - 3; column++) {
      const a = seesSurface(eye, column, row);
      for (const [c2, r2] of [[column + 1, row], [column, row + 1]] as const) {
        const b = seesSurface(eye, c2, r2);
        if (a === null || b === null || a === b) continue;
        pairs++;
        for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(pixels[(row * W + column) * 4 + c]! - pixels[(r2 * W + c2) * 4 + c]!));
      }
    }
  }
  return { worst, pairs };
}

describe("from below a 58° bank inside Snell's window", () => {
  const eye = camera();
  const frames = new Map<string, ReturnType<typeof frame>>();
  const get = (refraction: 'reuse' | 'separate', lookups: 'offset' | 'traced') => {
    const key = `${refraction} ${lookups}`;
    if (!frames.has(key)) frames.set(key, frame(eye, { refraction, lookups }));
    return frames.get(key)!;
  };

  it("refraction 'reuse': the traced lookups show what the bent ray meets, as the closed form has it", () => {
    const [offset, traced] = [get('reuse', 'offset'), get('reuse', 'traced')];
    expect(traced.lastFrame).toMatchObject({ traced: true, reflection: true, reusedOpaque: true });
    expect(offset.lastFrame).toMatchObject({ traced: false });
    const [before, after] = [againstTruth(eye, offset.pixels), againstTruth(eye, traced.pixels)];
    // the window pixels whose both rays meet the bank where the image resolves it: near the line
    expect(after.count).toBeGreaterThan(500);
    // Measured (linear, largest channel): the paper's lookup 0.35 mean off; traced 0.00014 mean,
    // 0.0003 at the 99th percentile. Bounds: well under the 0.053 the bank's colour changes over
    // one pixel there (a meeting point off by a pixel would show it)
    expect(before.mean).toBeGreaterThan(0.1);
    expect(after.mean).toBeLessThan(0.005);
    expect(after.p99).toBeLessThan(0.02);
  });

  it("refraction 'reuse': and the waterline no longer steps", () => {
    const [before, after] = [stepAcross(eye, get('reuse', 'offset').pixels), stepAcross(eye, get('reuse', 'traced').pixels)];
    expect(before.pairs).toBeGreaterThan(W / 2);
    // measured (linear): 0.33 with the paper's lookup, 0.019 traced
    expect(before.worst).toBeGreaterThan(0.2);
    expect(after.worst).toBeLessThan(0.1 * before.worst);
  });

  it("refraction 'separate': the same, at the line too, where the pass clipped at the plane holds nothing past it", () => {
    const [offset, traced] = [get('separate', 'offset'), get('separate', 'traced')];
    expect(traced.lastFrame).toMatchObject({ traced: true, reflection: true, refraction: true });
    const [before, after] = [againstTruth(eye, offset.pixels), againstTruth(eye, traced.pixels)];
    expect(after.count).toBeGreaterThan(500);
    // Measured: 0.33 mean off with the paper's lookup; traced 0.00093 mean, 0.0072 at the 99th
    // percentile (0.049 before the march looked for the short stretch a step jumps, where the
    // ray lies behind the bank just above the line, and took what it went into nothing just in
    // front of as met; 0.019 with the first alone). Bounds as for 'reuse'
    expect(before.mean).toBeGreaterThan(0.1);
    expect(after.mean).toBeLessThan(0.005);
    expect(after.p99).toBeLessThan(0.02);
    // and the line: measured 0.33 with the paper's lookup, 0.031 traced (the last row at the line
    // is met where the ray goes into nothing, a step coarser than the bank's part 'reuse' holds)
    const [stepBefore, stepAfter] = [stepAcross(eye, offset.pixels), stepAcross(eye, traced.pixels)];
    expect(stepBefore.worst).toBeGreaterThan(0.2);
    expect(stepAfter.worst).toBeLessThan(0.15 * stepBefore.worst);
  });

  it.each(['reuse', 'separate'] as const)("refraction '%s': a post nearer the eye: a ray passing behind it is not met at its edge, one hidden behind it for good takes the sky, one meeting it shows it", (refraction) => {
    // A red post standing out of the water between the eye and the bank. Window pixels whose bent
    // ray misses it must not take its colour: some rays pass behind its top in the image and go
    // on to meet the bank (the march must not stop at the post's edge), some stay behind it for
    // good (the image shows the post where their direction points: what they meet, it does not
    // show, and the sky along the ray is taken)
    const post = new THREE.Mesh(new THREE.BoxGeometry(POST.max.x - POST.min.x, POST.max.y - POST.min.y, POST.max.z - POST.min.z), new THREE.MeshBasicMaterial({ color: 0xff0000 }));
    POST.getCenter(post.position);
    const [plain, traced] = [frame(eye, { refraction }, post), frame(eye, { refraction, lookups: 'traced' }, post)];
    post.geometry.dispose();
    (post.material as THREE.Material).dispose();
    let missed = 0;
    const red = { plain: 0, traced: 0 };
    // and the rays that do meet it where the image shows it must show it; those that meet the bank
    // where the image shows it, as the closed form has it
    let onPost = 0;
    let postShown = 0;
    const bankErrors: number[] = [];
    for (let row = 0; row < W; row++) {
      for (let column = 0; column < W; column++) {
        const d = pixelRay(eye, column, row);
        if (d.y <= 0 || hitsPost(eye.position, d, -eye.position.y / d.y) || seesSurface(eye, column, row) !== true) continue;
        const s2 = IOR * IOR * (1 - d.y * d.y);
        if (s2 >= 1) continue;
        const at = eye.position.clone().addScaledVector(d, -eye.position.y / d.y);
        const bent = new THREE.Vector3(d.x * IOR, Math.sqrt(1 - s2), d.z * IOR);
        const i0 = (row * W + column) * 4;
        const metPost = postHit(at, bent);
        if (metPost) {
          if (seenOnPost(eye, metPost)) {
            onPost++;
            if (traced.pixels[i0 + 2]! < 0.15) postShown++;
          }
          continue;
        }
        const expected = truth(eye, column, row);
        if (expected && !hitsPost(at, new THREE.Vector3(d.x, -d.y, d.z), REACH)) {
          const up = onBank(at, bent)!;
          if (!postHit(eye.position, up.clone().sub(eye.position).normalize())) bankErrors.push(Math.max(...expected.map((v, c) => Math.abs(traced.pixels[i0 + c]! - v))));
        }
        missed++;
        // the post's colour in the pixel, a quarter or more (nothing else here has so little blue)
        const i = (row * W + column) * 4 + 2;
        if (plain.pixels[i]! < 0.15) red.plain++;
        if (traced.pixels[i]! < 0.15) red.traced++;
      }
    }
    expect(missed).toBeGreaterThan(2000);
    // Measured, 'reuse': 574 of 3,804 such pixels show the post with the paper's lookup; traced,
    // 548 when the march stops at the post's edge, 522 when a ray hidden for good takes its
    // direction's lookup, and 56 as it is: pixels at the post's sides, whose rays' images run
    // along the edge. 'separate': 76 with the paper's lookup (the pass holds nothing of the post
    // below the water, where most of those lookups land), 42 traced
    if (refraction === 'reuse') expect(red.plain).toBeGreaterThan(0.1 * missed);
    // (with 'separate' under the paper's lookup's own 76: 0.015 × 3,804 is 57)
    expect(red.traced).toBeLessThan((refraction === 'reuse' ? 0.02 : 0.015) * missed);
    // of 210 rays meeting the post where the image shows it, 'reuse' shows 202 (the rest at its
    // top edge); 'separate' 160: the rest meet it at its foot, about 0.05 over the water, and show
    // the bank behind it (so before the march's handling of the line, too: a stated limit)
    expect(onPost).toBeGreaterThan(100);
    expect(postShown).toBeGreaterThan((refraction === 'reuse' ? 0.9 : 0.7) * onPost);
    // of 448 meeting the bank where the image shows it, off the closed form by 0.0053 mean with
    // 'reuse', 8 by more than 0.1 (beside the post's image); 0.0021 with 'separate', none over
    // 0.1 (0.080 and 106 before the march met the bank at the line there)
    expect(bankErrors.length).toBeGreaterThan(200);
    expect(bankErrors.reduce((a, b) => a + b, 0) / bankErrors.length).toBeLessThan(0.01);
    expect(bankErrors.filter((e) => e > 0.1).length).toBeLessThan(0.03 * bankErrors.length);
  });

  it("refraction 'separate': a deck above the water, with sky below it in the window, is not met by the rays that pass under it", () => {
    // The march takes a ray that goes into nothing just in front of a surface as meeting it, and
    // reads the colour there over the texels that hold something: right at the line, where the
    // clipped pass holds nothing of the bank below the water. A red deck 1 to 1.3 over the water
    // has sky beyond its lower edge in the image instead: rays rising past that edge must show
    // what lies beyond, not the deck
    const deck = new THREE.Mesh(new THREE.BoxGeometry(DECK.max.x - DECK.min.x, DECK.max.y - DECK.min.y, DECK.max.z - DECK.min.z), new THREE.MeshBasicMaterial({ color: 0xff0000 }));
    DECK.getCenter(deck.position);
    const traced = frame(eye, { refraction: 'separate', lookups: 'traced' }, deck);
    deck.geometry.dispose();
    (deck.material as THREE.Material).dispose();
    let missed = 0;
    let red = 0;
    let onDeck = 0;
    let deckShown = 0;
    const meets = (o: THREE.Vector3, d: THREE.Vector3): boolean => new THREE.Ray(o, d).intersectBox(DECK, new THREE.Vector3()) !== null;
    for (let row = 0; row < W; row++) {
      for (let column = 0; column < W; column++) {
        const d = pixelRay(eye, column, row);
        if (d.y <= 0) continue;
        const at = eye.position.clone().addScaledVector(d, -eye.position.y / d.y);
        const s2 = IOR * IOR * (1 - d.y * d.y);
        if (at.x > 0 || s2 >= 1) continue;
        const i0 = (row * W + column) * 4;
        const shows = traced.pixels[i0]! > 0.5 && traced.pixels[i0 + 2]! < 0.15;
        if (meets(at, new THREE.Vector3(d.x * IOR, Math.sqrt(1 - s2), d.z * IOR))) {
          onDeck++;
          if (shows) deckShown++;
        } else if (!meets(at, new THREE.Vector3(d.x, -d.y, d.z))) {
          missed++;
          if (shows) red++;
        }
      }
    }
    // measured: of 3,264 rays that miss it, none show it (82 when every point met took the colour
    // of the texels that hold something; 34 when a ray going into nothing just in front of any
    // surface, not only one at the plane, was taken as meeting it); of 1,344 that meet it, 1,260
    expect(missed).toBeGreaterThan(1000);
    expect(red).toBeLessThan(0.005 * missed);
    expect(onDeck).toBeGreaterThan(500);
    expect(deckShown).toBeGreaterThan(0.9 * onDeck);
  });
});

/** The deck: a slab over the water in front of the bank, with sky beyond its lower edge in the window. */
const DECK = new THREE.Box3(new THREE.Vector3(-9, 1, -6), new THREE.Vector3(-2, 1.3, 6));

/** The post: a box standing out of the water in front of the bank. */
const POST = new THREE.Box3(new THREE.Vector3(-1.2, -3, -1.5), new THREE.Vector3(-0.9, 0.4, 1.5));

/** Where the ray o + t·d first meets the post, or null. */
function postHit(o: THREE.Vector3, d: THREE.Vector3): THREE.Vector3 | null {
  return new THREE.Ray(o, d).intersectBox(POST, new THREE.Vector3());
}

/** Whether the eye sees point p of the post's surface through the water: nothing of the post nearer on its sight line, and that line crossing the plane over the water. */
function seenOnPost(eye: THREE.PerspectiveCamera, p: THREE.Vector3): boolean {
  const sight = p.clone().sub(eye.position);
  const first = postHit(eye.position, sight.clone().normalize());
  if (!first || first.distanceTo(p) > 1e-6 * sight.length() + 1e-9) return false;
  const image = p.clone().project(eye);
  return eye.position.x + (-eye.position.y / sight.y) * sight.x < 0 && Math.abs(image.x) < 0.98 && Math.abs(image.y) < 0.98;
}

/** Whether the ray o + t·d meets the post for 0 < t < reach. */
function hitsPost(o: THREE.Vector3, d: THREE.Vector3, reach: number): boolean {
  const hit = new THREE.Ray(o, d).intersectBox(POST, new THREE.Vector3());
  return hit !== null && hit.distanceTo(o) < reach;
}

it("an orthographic camera under the water: no march (its image holds no direction to bend), and lastFrame.traced says so", () => {
  const eye = new THREE.OrthographicCamera(-10, 10, 10, -10, 0.1, 500);
  eye.position.set(-10 * Math.sin(VIEW), -10 * Math.cos(VIEW), 0);
  eye.lookAt(0, 0, 0);
  eye.updateMatrixWorld();
  expect(frame(eye, { refraction: 'reuse', lookups: 'traced' }).lastFrame).toMatchObject({ traced: false, reusedOpaque: true });
});

it('an opaque water (waterOpacity 1) under a perspective camera: nothing is transmitted, so no march, and lastFrame.traced says so', () => {
  expect(frame(camera(), { refraction: 'reuse', lookups: 'traced', waterOpacity: 1 }).lastFrame).toMatchObject({ traced: false, reusedOpaque: true });
  expect(frame(camera(), { refraction: 'reuse', lookups: 'traced', waterOpacity: 0.99 }).lastFrame).toMatchObject({ traced: true });
});
