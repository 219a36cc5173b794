// shoal_fbmGradFiltered — shoal_fbmGrad (noise/fbm.glsl) filtered to a pixel's footprint, for
// surfaces whose finer octaves fall below a pixel: each octave is weighted by how well the pixel
// resolves it, the slope variance the weights take away is returned instead of lost (the idea of
// Toksvig 2005 and of LEAN mapping, Olano & Baker 2010: unresolved bumps become roughness), and
// octaves the pixel cannot resolve at all are not evaluated.
// Octave k (frequency f_k = lacunarity^k) is kept with weight a_k = 1 / (1 + 4 (footprint·f_k)²);
// its gradient's x and y each have variance SHOAL_SNOISE_GRADIENT_VARIANCE · (gain·lacunarity)^2k
// over the noise, and (1 − a_k²) of that becomes `unresolved`. Octaves with a_k < 1/64 are skipped.
// in:  p — any vec3; lacunarity > 0; gain; footprint ≥ 0 — a pixel's size in p's units (x, y)
// out: .x the filtered sum, .yzw its gradient; unresolved — the variance, per axis, of the x and y
//      of the gradient the filter removed
// options: SHOAL_FBM_OCTAVES (noise/fbm.glsl), the most octaves evaluated; SHOAL_FBM_FILTERED_OCTAVES
//          (default SHOAL_FBM_OCTAVES) for a shader whose other fbm has another count
// precision: float32; as shoal_fbmGrad, octave by octave
// glslify keeps a renamed copy of a module per requirer, so the guard is for plain #includes only.
#if !defined(SHOAL_NOISE_FBM_FILTERED) || defined(GLSLIFY)
#define SHOAL_NOISE_FBM_FILTERED
#pragma glslify: shoal_snoiseGrad = require(./simplex3d.glsl)

#ifndef SHOAL_FBM_OCTAVES
#define SHOAL_FBM_OCTAVES 3
#endif
#ifndef SHOAL_FBM_FILTERED_OCTAVES
#define SHOAL_FBM_FILTERED_OCTAVES SHOAL_FBM_OCTAVES
#endif
// The variance of ∂n/∂x (and of ∂n/∂y) of shoal_snoiseGrad over all p, measured in float64
// (tests/shaders/noise.test.ts checks it): about 2.6 for the default kernel, 2.3 for the legacy one.
#ifndef SHOAL_SNOISE_GRADIENT_VARIANCE
#ifdef SHOAL_SNOISE_LEGACY
#define SHOAL_SNOISE_GRADIENT_VARIANCE 2.3
#else
#define SHOAL_SNOISE_GRADIENT_VARIANCE 2.6
#endif
#endif

// How well a pixel resolves noise of unit frequency that spans `cells` of it: 1 fully, → 0 not at all.
float shoal_octaveWeight(float cells) { return 1.0 / (1.0 + 4.0 * cells * cells); }

vec4 shoal_fbmGradFiltered(vec3 p, float lacunarity, float gain, float footprint, out float unresolved) {
  // the same lattice offsets as shoal_fbmGrad, so a footprint of 0 gives its sum exactly
  const vec3 shift = vec3(17.13, 31.71, 5.37);
  vec4 sum = vec4(0.0);
  unresolved = 0.0;
  float frequency = 1.0;
  float amplitude = 1.0;
  for (int k = 0; k < SHOAL_FBM_FILTERED_OCTAVES; k++) {
    float cells = footprint * frequency;
    float weight = shoal_octaveWeight(cells);
    float slope = amplitude * frequency;
    if (weight >= 1.0 / 64.0) {
      vec4 n = shoal_snoiseGrad(p * frequency + float(k) * shift);
      sum += weight * amplitude * vec4(n.x, n.yzw * frequency);
      unresolved += (1.0 - weight * weight) * SHOAL_SNOISE_GRADIENT_VARIANCE * slope * slope;
    } else {
      unresolved += SHOAL_SNOISE_GRADIENT_VARIANCE * slope * slope;
    }
    frequency *= lacunarity;
    amplitude *= gain;
  }
  return sum;
}

#endif
#pragma glslify: export(shoal_fbmGradFiltered)
