// shoal_fbmGrad — fractal sum of simplex noise octaves, with its analytic gradient.
// Each octave k adds gain^k · n(p · lacunarity^k + k·shift); by the chain rule its gradient is
// gain^k · lacunarity^k · ∇n. (Fractional Brownian motion, Musgrave in Ebert et al. 2003.)
// in:  p — any vec3; lacunarity > 0 (frequency ratio, usually ~2); gain (amplitude ratio, usually 0.5)
// out: .x the sum, in ±(1 − gain^N)/(1 − gain) for N octaves; .yzw its gradient d/dp
// options: SHOAL_FBM_OCTAVES — the octave count N (compile-time so the loop unrolls; default 3)
// precision: float32; each octave adds the error of shoal_snoiseGrad times its weight
// glslify keeps a renamed copy of a module per requirer, so the guard is for plain #includes only.
#if !defined(SHOAL_NOISE_FBM) || defined(GLSLIFY)
#define SHOAL_NOISE_FBM
#pragma glslify: shoal_snoiseGrad = require(./simplex3d.glsl)

#ifndef SHOAL_FBM_OCTAVES
#define SHOAL_FBM_OCTAVES 3
#endif

vec4 shoal_fbmGrad(vec3 p, float lacunarity, float gain) {
  // Offsets the lattice of each octave, so the octaves' zeros do not all coincide at the origin.
  const vec3 shift = vec3(17.13, 31.71, 5.37);
  vec4 sum = vec4(0.0);
  float frequency = 1.0;
  float amplitude = 1.0;
  for (int k = 0; k < SHOAL_FBM_OCTAVES; k++) {
    vec4 n = shoal_snoiseGrad(p * frequency + float(k) * shift);
    sum += amplitude * vec4(n.x, n.yzw * frequency);
    frequency *= lacunarity;
    amplitude *= gain;
  }
  return sum;
}

#endif
#pragma glslify: export(shoal_fbmGrad)
