// Float64 references for the surface, lighting and terrain chunks, written from the paper's
// equations (Novén 2017, eqs 9–15).
export type Vec3 = [number, number, number];

const dot = (a: Vec3, b: Vec3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const scale = (a: Vec3, s: number): Vec3 => [a[0] * s, a[1] * s, a[2] * s];
const add = (a: Vec3, b: Vec3): Vec3 => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
export const normalize = (a: Vec3): Vec3 => scale(a, 1 / Math.sqrt(dot(a, a)));

/** Eqs 10–13. */
export function perturbNormal(n0: Vec3, g: Vec3): Vec3 {
  const n = normalize(n0);
  const gPerp = sub(g, scale(n, dot(g, n)));
  return normalize(add(n, gPerp));
}

/** Eq 15. */
export function reflectLight(l: Vec3, n: Vec3): Vec3 {
  return sub(scale(n, 2 * dot(l, n)), l);
}

/** Eq 14 for one light, per colour channel; no diffuse or specular when L·N ≤ 0. */
export function phong(n: Vec3, l: Vec3, v: Vec3, ka: Vec3, kd: Vec3, ks: Vec3, alpha: number, ia: Vec3, id: Vec3, is: Vec3): Vec3 {
  const ndl = dot(n, l);
  const rv = Math.max(0, dot(reflectLight(l, n), v));
  return [0, 1, 2].map((c) => ka[c]! * ia[c]! + (ndl > 0 ? kd[c]! * ndl * id[c]! + ks[c]! * rv ** alpha * is[c]! : 0)) as Vec3;
}

/** Eq 9. */
export function gaussian2(x: number, y: number, cx: number, cy: number, sx: number, sy: number, a: number): number {
  return a * Math.exp(-((x - cx) ** 2 / (2 * sx * sx) + (y - cy) ** 2 / (2 * sy * sy)));
}

const clamp = (v: number, lo: number, hi: number): number => Math.min(hi, Math.max(lo, v));
export const smoothstep = (e0: number, e1: number, v: number): number => {
  const t = clamp((v - e0) / (e1 - e0), 0, 1);
  return t * t * (3 - 2 * t);
};
const mix = (a: number, b: number, t: number): number => a * (1 - t) + b * t;

/** Grass weight and colour as shoal_terrainColor documents them. */
export function terrainColor(height: number, shore: number, blend: number, noise: number, grass: Vec3, mud: Vec3, sand: Vec3): Vec3 {
  const w = smoothstep(shore - blend, shore + blend, height + blend * noise);
  const s = smoothstep(0.35, 0.9, noise);
  return [0, 1, 2].map((c) => mix(mix(mud[c]!, grass[c]!, w), sand[c]!, s)) as Vec3;
}

/** The edge-safe distorted coordinate of one axis, as water/edge-safe.glsl documents it. */
export function edgeSafe(uv: number, offset: number, texel: number, margin: number): number {
  const lo = texel / 2;
  const hi = 1 - texel / 2;
  const room = Math.max(Math.min(uv - lo, hi - uv), 0);
  return clamp(uv + offset * clamp(room / margin, 0, 1), lo, hi);
}

/** shoal_skyColor as its header defines it. */
export function skyColor(dir: Vec3, sun: Vec3, horizon: Vec3, zenith: Vec3, sunColor: Vec3): Vec3 {
  const up = clamp(dir[1], -1, 1);
  const toSun = Math.max(dot(dir, sun), 0);
  const glow = toSun ** 2000 + 0.04 * toSun ** 32;
  return [0, 1, 2].map((c) => {
    const base = up >= 0 ? mix(horizon[c]!, zenith[c]!, Math.sqrt(up)) : mix(horizon[c]!, horizon[c]! * 0.35, Math.sqrt(-up));
    return base + sunColor[c]! * glow;
  }) as Vec3;
}
