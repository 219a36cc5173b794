// shoal_snoise — the value of 3D simplex noise alone.
// The gradient code of shoal_snoiseGrad is dead here and compilers drop it, so this costs no more
// than a value-only implementation. Source: see noise/simplex3d.glsl.
// in:  p — any vec3 (see noise/simplex3d.glsl for float32 limits)
// out: noise value in [-1, 1]
// precision: that of shoal_snoiseGrad
// glslify keeps a renamed copy of a module per requirer, so the guard is for plain #includes only.
#if !defined(SHOAL_NOISE_SNOISE) || defined(GLSLIFY)
#define SHOAL_NOISE_SNOISE
#pragma glslify: shoal_snoiseGrad = require(./simplex3d.glsl)

float shoal_snoise(vec3 p) { return shoal_snoiseGrad(p).x; }

#endif
#pragma glslify: export(shoal_snoise)
