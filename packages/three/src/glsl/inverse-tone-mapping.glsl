// shoal_inverseToneMapping — three's tone mapping curves undone, so the copy of a tone-mapped
// canvas (which 'reuse' refracts and 'screenSpace' finds its reflection in) gives back the linear
// light the opaque pass drew, to the precision of its 8 bits; what a curve clipped stays clipped.
// SHOAL_INVERSE_TONE_MAPPING is three's constant for the curve (1 Linear, 2 Reinhard, 3 Cineon,
// 4 ACES filmic, 6 AgX, 7 Neutral); the water sets it from renderer.toneMapping. The curves are
// three's (tonemapping_pars_fragment, r163–r187 alike); each inverse is solved from its formula:
// the matrices' inverses were computed in float64 from three's constants.
// Included as #include <shoal_inverse_tone_mapping> (shaderSource.ts resolves it).
#if defined(TONE_MAPPING) && defined(SHOAL_INVERSE_TONE_MAPPING)

// Linear: y = e·x; Reinhard: y = e·x / (1 + e·x)
vec3 shoal_untoneLinear(vec3 y) { return y / toneMappingExposure; }
vec3 shoal_untoneReinhard(vec3 y) {
  vec3 v = min(y, vec3(0.9999));
  return v / (1.0 - v) / toneMappingExposure;
}

// Cineon (Hejl, Burgess-Dawson): y = (u(6.2u + 0.5) / (u(6.2u + 1.7) + 0.06))^2.2, u = e·x − 0.004,
// so with w = y^(1/2.2), u is the root ≥ 0 of 6.2(1 − w)u² + (0.5 − 1.7w)u − 0.06w = 0
vec3 shoal_untoneCineon(vec3 y) {
  vec3 w = min(pow(y, vec3(1.0 / 2.2)), vec3(0.9999));
  vec3 a = 6.2 * (1.0 - w);
  vec3 b = 0.5 - 1.7 * w;
  vec3 u = (-b + sqrt(b * b + 0.24 * a * w)) / (2.0 * a);
  return (u + 0.004) / toneMappingExposure;
}

// ACES filmic (three's fit): y = Out · f(In · (e/0.6)·x), f(v) = (v(v + a1) − a0) / (v(b2·v + b1) + b0),
// so f(v) = t is the quadratic (1 − b2·t)v² + (a1 − b1·t)v − (a0 + b0·t) = 0
vec3 shoal_untoneACES(vec3 y) {
  const mat3 outInverse = mat3(vec3(0.643038249, 0.0592686904, 0.00596190125), vec3(0.311186752, 0.931436487, 0.0639290157), vec3(0.0457754574, 0.00929491568, 0.930118384));
  const mat3 inInverse = mat3(vec3(1.76474097, -0.147027852, -0.0363368301), vec3(-0.675777678, 1.16025151, -0.162436437), vec3(-0.0889632938, -0.0132236597, 1.19877327));
  vec3 t = clamp(outInverse * y, 0.0, 1.0); // f approaches 1/0.983729 only as v → ∞
  vec3 a = 1.0 - 0.983729 * t;
  vec3 b = 0.0245786 - 0.4329510 * t;
  vec3 c = 0.000090537 + 0.238081 * t;
  vec3 v = (-b + sqrt(b * b + 4.0 * a * c)) / (2.0 * a);
  return (inInverse * v) * (0.6 / toneMappingExposure);
}

// AgX (three's, after Filament): y = R2S · (Out · s(z))^2.2 with z the log2 encoding of
// Inset · S2R · e·x over [−12.47393, 4.026069] and s the contrast polynomial, monotonic on [0, 1]:
// undone step by step, s by bisection then Newton
vec3 shoal_agxContrast(vec3 x) {
  vec3 x2 = x * x;
  vec3 x4 = x2 * x2;
  return 15.5 * x4 * x2 - 40.14 * x4 * x + 31.96 * x4 - 6.868 * x2 * x + 0.4298 * x2 + 0.1191 * x - 0.00232;
}
vec3 shoal_agxContrastSlope(vec3 x) {
  vec3 x2 = x * x;
  vec3 x4 = x2 * x2;
  return 93.0 * x4 * x - 200.7 * x4 + 127.84 * x2 * x - 20.604 * x2 + 0.8596 * x + 0.1191;
}
vec3 shoal_untoneAgX(vec3 y) {
  const mat3 rec2020FromSRGB = mat3(vec3(0.627409440, 0.0691248390, 0.0164233580), vec3(0.329260252, 0.919548614, 0.0880478476), vec3(0.0432718936, 0.0113207668, 0.895616714));
  const mat3 outsetInverse = mat3(vec3(0.899796956, 0.111420989, 0.111420989), vec3(0.0871996192, 0.875575586, 0.0871996192), vec3(0.0130034249, 0.0130034249, 0.801379392));
  const mat3 insetInverse = mat3(vec3(1.19744108, -0.196474626, -0.146557417), vec3(-0.144261513, 1.35409513, -0.108284059), vec3(-0.0531795642, -0.157620505, 1.25484148));
  const mat3 sRGBFromRec2020 = mat3(vec3(1.66051228, -0.124563464, -0.0181675039), vec3(-0.587704679, 1.13294912, -0.100559587), vec3(-0.0728663674, -0.00827236161, 1.11871703));
  vec3 s = outsetInverse * pow(max(rec2020FromSRGB * y, vec3(0.0)), vec3(1.0 / 2.2));
  s = clamp(s, vec3(-0.00232), vec3(0.998));
  vec3 lo = vec3(0.0);
  vec3 hi = vec3(1.0);
  for (int i = 0; i < 10; i++) {
    vec3 mid = 0.5 * (lo + hi);
    vec3 below = step(shoal_agxContrast(mid), s);
    lo = mix(lo, mid, below);
    hi = mix(mid, hi, below);
  }
  vec3 z = 0.5 * (lo + hi);
  for (int i = 0; i < 3; i++) z = clamp(z - (shoal_agxContrast(z) - s) / max(shoal_agxContrastSlope(z), 1e-4), 0.0, 1.0);
  vec3 encoded = exp2(z * (4.026069 + 12.47393) - 12.47393);
  return (sRGBFromRec2020 * (insetInverse * encoded)) / toneMappingExposure;
}

// Neutral (Khronos PBR Neutral): an offset by the smallest channel, then a compression of the
// peak above 0.76 that also desaturates towards it; undone from the peak, which it keeps as the max
vec3 shoal_untoneNeutral(vec3 y) {
  const float start = 0.8 - 0.04;
  const float d = 1.0 - start;
  vec3 color = y;
  float newPeak = max(y.r, max(y.g, y.b));
  if (newPeak >= start) {
    float peak = d * d / max(1.0 - newPeak, 1e-4) - d + start;
    float g = 1.0 - 1.0 / (0.15 * (peak - newPeak) + 1.0);
    color = (y - g * newPeak) / (1.0 - g) * (peak / newPeak);
  }
  // the offset: x − 6.25x² for x = min < 0.08 (the min became 6.25x²), else 0.04
  float m = min(color.r, min(color.g, color.b));
  float offset = m < 0.04 ? sqrt(max(m, 0.0) / 6.25) - m : 0.04;
  return (color + offset) / toneMappingExposure;
}

vec3 shoal_inverseToneMapping(vec3 y) {
#if SHOAL_INVERSE_TONE_MAPPING == 1
  return shoal_untoneLinear(y);
#elif SHOAL_INVERSE_TONE_MAPPING == 2
  return shoal_untoneReinhard(y);
#elif SHOAL_INVERSE_TONE_MAPPING == 3
  return shoal_untoneCineon(y);
#elif SHOAL_INVERSE_TONE_MAPPING == 4
  return shoal_untoneACES(y);
#elif SHOAL_INVERSE_TONE_MAPPING == 6
  return shoal_untoneAgX(y);
#elif SHOAL_INVERSE_TONE_MAPPING == 7
  return shoal_untoneNeutral(y);
#else
  return y;
#endif
}

#else
vec3 shoal_inverseToneMapping(vec3 y) { return y; }
#endif
