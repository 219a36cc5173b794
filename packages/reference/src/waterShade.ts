// Float64 mirror of shaders/water/shade.glsl (shoal_waterShade), the water composite every engine
// calls; written from the paper's equations with the exact Fresnel forms of ./optics.ts.
import { fresnelExact, schlickCorrected } from './optics.js';
import { phong, type Vec3 } from './surface.js';

export interface WaterShadeInputs {
  /** Unit normal on the viewer's side. */
  facing: Vec3;
  /** Unit vector towards the eye. */
  toEye: Vec3;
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
}

/** shoal_waterShade: Fresnel mix of reflection and refraction (eqs 2–6), plus a Phong glint above the water (eqs 14–15). */
export function waterShade(i: WaterShadeInputs): Vec3 {
  const cosTheta = Math.abs(i.facing[0] * i.toEye[0] + i.facing[1] * i.toEye[1] + i.facing[2] * i.toEye[2]);
  const n1 = i.below ? i.ior : 1;
  const n2 = i.below ? 1 : i.ior;
  const reflectance = i.exactFresnel ? fresnelExact(cosTheta, n1, n2) : schlickCorrected(cosTheta, n1, n2);
  const glint: Vec3 = i.below ? [0, 0, 0] : phong(i.facing, i.sunDirection, i.toEye, [0, 0, 0], [0, 0, 0], [i.specular, i.specular, i.specular], i.shininess, [0, 0, 0], [0, 0, 0], i.sunColor);
  return [0, 1, 2].map((c) => {
    const refracted = i.waterColor[c]! + (i.behind[c]! - i.waterColor[c]!) * i.transmittance;
    return refracted + (i.reflected[c]! - refracted) * reflectance + glint[c]!;
  }) as Vec3;
}
