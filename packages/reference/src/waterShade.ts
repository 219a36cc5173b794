// Float64 mirror of shaders/water/shade.glsl (shoal_waterShade), the water composite every engine
// calls; written from the paper's equations with the exact Fresnel forms of ./optics.ts.
import { fresnelExact, schlickCorrected } from './optics.js';
import { reflectLight, type Vec3 } from './surface.js';

export interface WaterShadeInputs {
  /** Unit normal on the viewer's side. */
  facing: Vec3;
  /** Unit vector towards the eye. */
  toEye: Vec3;
  /** The mean plane's unit normal, towards the air. */
  planeNormal: Vec3;
  below: boolean;
  ior: number;
  exactFresnel: boolean;
  reflected: Vec3;
  behind: Vec3;
  /** Share of `behind` that reaches the eye, the rest being waterColor. */
  transmittance: number;
  waterColor: Vec3;
  sunDirection: Vec3;
  sunColor: Vec3;
  specular: number;
  shininess: number;
  /** Unresolved slope variance per axis: widens the glint's lobe, keeping its energy (0: none). */
  slopeVariance: number;
}

/**
 * shoal_waterShade: Fresnel mix of reflection and refraction (eqs 2–6), a reflected ray that
 * crosses the mean plane closed by its second reflection there, plus a Phong glint above the water
 * (eqs 14–15) whose lobe the unresolved slope variance widens, a = 4σ²α, by 1 + a in the plane of
 * incidence and 1 + a (N·L)² across it (φ⊥ the eye's angle out of that plane):
 * (R·V)^(α/(1+a)) · exp(−α sin²φ⊥ / 2 · (1/(1 + a (N·L)²) − 1/(1 + a))) / √((1 + a)(1 + a (N·L)²)).
 */
export function waterShade(i: WaterShadeInputs): Vec3 {
  const dot = (a: Vec3, b: Vec3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const cross = (a: Vec3, b: Vec3): Vec3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const signedCos = dot(i.facing, i.toEye);
  const cosTheta = Math.abs(signedCos);
  const n1 = i.below ? i.ior : 1;
  const n2 = i.below ? 1 : i.ior;
  const fresnel = (c: number): number => (i.exactFresnel ? fresnelExact(c, n1, n2) : schlickCorrected(c, n1, n2));
  const reflectance = fresnel(cosTheta);
  const r: Vec3 = [0, 1, 2].map((c) => 2 * signedCos * i.facing[c]! - i.toEye[c]!) as Vec3;
  const away = dot(r, i.planeNormal) * (i.below ? -1 : 1);
  const again = away < 0 ? fresnel(-away) : 1;
  // the glint's lobe, widened along the plane of incidence by 1 + a and across it by 1 + a (N·L)²
  const a = 4 * i.slopeVariance * i.shininess;
  const nDotL = dot(i.facing, i.sunDirection);
  const along = 1 + a;
  const across = 1 + a * nDotL * nDotL;
  const incidence = cross(i.sunDirection, i.facing);
  const outOfPlane2 = dot(i.toEye, incidence) ** 2 / Math.max(dot(incidence, incidence), 1e-12);
  const rDotV = Math.max(dot(reflectLight(i.sunDirection, i.facing), i.toEye), 0);
  const lobe = rDotV ** (i.shininess / along) * Math.exp(-0.5 * i.shininess * outOfPlane2 * (1 / across - 1 / along)) / Math.sqrt(along * across);
  const glint: Vec3 = i.below || nDotL <= 0 ? [0, 0, 0] : [0, 1, 2].map((c) => i.specular * lobe * i.sunColor[c]!) as Vec3;
  return [0, 1, 2].map((c) => {
    const refracted = i.waterColor[c]! + (i.behind[c]! - i.waterColor[c]!) * i.transmittance;
    const reflected = i.waterColor[c]! + (i.reflected[c]! - i.waterColor[c]!) * again;
    return refracted + (reflected - refracted) * reflectance + glint[c]!;
  }) as Vec3;
}
