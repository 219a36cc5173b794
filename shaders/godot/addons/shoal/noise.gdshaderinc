// Shoal for Godot 4 — noise (generated from shaders/noise/*.glsl by @shoal/shaders' build; do not edit).
// Copy the folder to res://addons/shoal/ and #include "res://addons/shoal/noise.gdshaderinc".
#ifndef SHOAL_GODOT_NOISE
#define SHOAL_GODOT_NOISE

// ---- noise/simplex3d.glsl
// shoal_snoiseGrad — 3D simplex noise with its analytic gradient.
// Algorithm: S. Gustavson, "Simplex noise demystified" (2005), in the textureless form of
// McEwan & Gustavson's webgl-noise (permutation polynomial mod 289, 7x7 gradients folded onto an
// octahedron), with its later kernel correction: radius² 0.5 and scale 105, so every corner's
// kernel is zero before the point leaves that corner's simplices and there are no seams.
// in:  p — any vec3; float32 keeps ~1e-3 of sub-cell resolution up to |p| ~ 1e4 (see docs/stability)
// out: .x the value, in [-1, 1]; .yzw the gradient d(value)/dp (continuous for the default kernel)
// options: SHOAL_SNOISE_LEGACY — the original webgl-noise (2011) exactly as the glsl-noise npm
//          package computes it: kernel radius² 0.6 and scale 42, cut off at simplex boundaries
//          (seams), and its float32 hash rounding (see shoal_simplexFloorDiv4).
// precision: float32; the error grows with |p| as ~ulp(|p|)·|∇n|: at |p| ≤ 8, within 4e-6 (value) and
//            3e-5 (gradient) of a float64 evaluation (tests/shaders/noise.test.ts)
#ifndef SHOAL_NOISE_SIMPLEX3D
#define SHOAL_NOISE_SIMPLEX3D

// floor(x / m) for the integer-valued hash arithmetic, in floats (GLSL ES 1.00 has no wide ints).
// x · (1/m) rounds to just below k when x is an exact multiple k·m, and floor() then gives k − 1:
// the 2011 code does this, picking a wrong gradient for ~14% of points. Adding 0.5 first keeps the
// product ≥ 0.5/m away from any integer, so the corrected code hashes exactly.
vec4 shoal_simplexFloorDiv4(vec4 x, float m) {
#ifdef SHOAL_SNOISE_LEGACY
  return floor(x * (1.0 / m));
#else
  return floor((x + 0.5) * (1.0 / m));
#endif
}

// x mod 289: 289 = 17², the ring of the permutation polynomial below.
vec3 shoal_simplexMod289v3(vec3 x) { return x - shoal_simplexFloorDiv4(vec4(x, 0.0), 289.0).xyz * 289.0; }
vec4 shoal_simplexMod289v4(vec4 x) { return x - shoal_simplexFloorDiv4(x, 289.0) * 289.0; }

// The permutation (34x² + x) mod 289: a cheap hash of lattice coordinates, exact in float32
// because every intermediate is an integer below 2^24.
vec4 shoal_simplexPermute(vec4 x) {
#ifdef SHOAL_SNOISE_LEGACY
  return shoal_simplexMod289v4((x * 34.0 + 1.0) * x);
#else
  // Reduced in two steps, so no product passes ~1.7e5 and the floor-division's 0.5 margin stays wider
  // than float32's rounding of x · (1/289) (at 1.1e7, the one-step form, it would not).
  return shoal_simplexMod289v4(shoal_simplexMod289v4(x * 34.0 + 1.0) * x);
#endif
}

vec4 shoal_snoiseGrad(vec3 p) {
#ifdef SHOAL_SNOISE_LEGACY
  const float radius2 = 0.6;
  const float scale = 42.0;
#else
  const float radius2 = 0.5;
  const float scale = 105.0; // normalises the radius²-0.5 kernel to a peak of about ±1
#endif
  // Skew into the cubic lattice (F3 = 1/3), find the cell, unskew (G3 = 1/6) to the offset from its origin.
  vec3 cell = floor(p + dot(p, vec3(1.0 / 3.0)));
  vec3 d0 = p - cell + dot(cell, vec3(1.0 / 6.0));

  // Which of the six simplices of the cell: rank the components of d0 (x ≥ y, y ≥ z, z > x). One
  // comparison strict: with all three ≥, a triple tie d0.x = d0.y = d0.z (integer inputs hit it)
  // ranks cyclically and picks a degenerate simplex — webgl-noise's jump at such points.
  vec3 ge = step(d0.yzx, d0.xyz);
  ge.z = 1.0 - step(d0.z, d0.x);
  vec3 lt = 1.0 - ge;
  vec3 o1 = min(ge, lt.zxy);
  vec3 o2 = max(ge, lt.zxy);

  // Offsets to the other three corners (each step adds G3 = 1/6 back).
  vec3 d1 = d0 - o1 + 1.0 / 6.0;
  vec3 d2 = d0 - o2 + 1.0 / 3.0;
  vec3 d3 = d0 - 0.5;

  // Hash the four corners.
  cell = shoal_simplexMod289v3(cell);
  vec4 h = shoal_simplexPermute(shoal_simplexPermute(shoal_simplexPermute(
             cell.z + vec4(0.0, o1.z, o2.z, 1.0))
           + cell.y + vec4(0.0, o1.y, o2.y, 1.0))
           + cell.x + vec4(0.0, o1.x, o2.x, 1.0));

  // Hash → one of 49 gradients: a 7x7 grid over [-1,1]² lifted onto the octahedron |x|+|y|+|z| = 1,
  // the lower half folded over. 289 ≈ 6·49, so h mod 49 is close to uniform.
  const float sevenths = 0.142857142857; // 1/7
#ifdef SHOAL_SNOISE_LEGACY
  vec4 j = h - 49.0 * floor(h * sevenths * sevenths); // the 2011 arithmetic, bit for bit
#else
  vec4 j = h - 49.0 * shoal_simplexFloorDiv4(h, 49.0);
#endif
  vec4 gi = shoal_simplexFloorDiv4(j, 7.0);
  vec4 gk = j - 7.0 * gi;
#ifdef SHOAL_SNOISE_LEGACY
  vec4 gx = gi * (2.0 * sevenths) + (0.5 * sevenths - 1.0);
  vec4 gy = gk * (2.0 * sevenths) + (0.5 * sevenths - 1.0);
  vec4 gz = 1.0 - abs(gx) - abs(gy); // rounding decides the fold where |x| + |y| = 1 exactly
  vec4 fold = step(gz, vec4(0.0));
  gx -= (floor(gx) * 2.0 + 1.0) * fold;
  gy -= (floor(gy) * 2.0 + 1.0) * fold;
#else
  // Counted in sevenths, x = 2i − 6.5 is a half-integer, so the octahedron test and the fold are
  // exact: points with |x| + |y| = 1 fold, as the lower half's definition (z ≤ 0) says.
  vec4 ax = gi * 2.0 - 6.5;
  vec4 ay = gk * 2.0 - 6.5;
  vec4 az = 7.0 - abs(ax) - abs(ay);
  vec4 fold = step(az, vec4(0.0));
  ax -= sign(ax) * 7.0 * fold;
  ay -= sign(ay) * 7.0 * fold;
  vec4 gx = ax * sevenths;
  vec4 gy = ay * sevenths;
  vec4 gz = az * sevenths;
#endif

  vec3 g0 = vec3(gx.x, gy.x, gz.x);
  vec3 g1 = vec3(gx.y, gy.y, gz.y);
  vec3 g2 = vec3(gx.z, gy.z, gz.z);
  vec3 g3 = vec3(gx.w, gy.w, gz.w);
  // Normalise with the first-order Taylor expansion of 1/sqrt(r) about r = 0.7 (part of the
  // function's definition: the float64 reference uses it too).
  vec4 inv = 1.79284291400159 - 0.85373472095314 *
             vec4(dot(g0, g0), dot(g1, g1), dot(g2, g2), dot(g3, g3));
  g0 *= inv.x;
  g1 *= inv.y;
  g2 *= inv.z;
  g3 *= inv.w;

  // Sum the corners' radial kernels m⁴ (g·d), m = max(r² − |d|², 0).
  vec4 m = max(radius2 - vec4(dot(d0, d0), dot(d1, d1), dot(d2, d2), dot(d3, d3)), 0.0);
  vec4 m2 = m * m;
  vec4 m4 = m2 * m2;
  vec4 gd = vec4(dot(g0, d0), dot(g1, d1), dot(g2, d2), dot(g3, d3));
  float value = scale * dot(m4, gd);

  // d/dp [m⁴ (g·d)] = m⁴ g − 8 m³ (g·d) d   (dd/dp = I inside a cell)
  vec4 t = m2 * m * gd;
  vec3 grad = m4.x * g0 + m4.y * g1 + m4.z * g2 + m4.w * g3
            - 8.0 * (t.x * d0 + t.y * d1 + t.z * d2 + t.w * d3);
  return vec4(value, scale * grad);
}

#endif

// ---- noise/fbm-filtered.glsl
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
#ifndef SHOAL_NOISE_FBM_FILTERED
#define SHOAL_NOISE_FBM_FILTERED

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

// ---- noise/fbm.glsl
// shoal_fbmGrad — fractal sum of simplex noise octaves, with its analytic gradient.
// Each octave k adds gain^k · n(p · lacunarity^k + k·shift); by the chain rule its gradient is
// gain^k · lacunarity^k · ∇n. (Fractional Brownian motion, Musgrave in Ebert et al. 2003.)
// in:  p — any vec3; lacunarity > 0 (frequency ratio, usually ~2); gain (amplitude ratio, usually 0.5)
// out: .x the sum, in ±(1 − gain^N)/(1 − gain) for N octaves; .yzw its gradient d/dp
// options: SHOAL_FBM_OCTAVES — the octave count N (compile-time so the loop unrolls; default 3)
// precision: float32; each octave adds the error of shoal_snoiseGrad times its weight
#ifndef SHOAL_NOISE_FBM
#define SHOAL_NOISE_FBM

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

// ---- noise/snoise.glsl
// shoal_snoise — the value of 3D simplex noise alone.
// The gradient code of shoal_snoiseGrad is dead here and compilers drop it, so this costs no more
// than a value-only implementation. Source: see noise/simplex3d.glsl.
// in:  p — any vec3 (see noise/simplex3d.glsl for float32 limits)
// out: noise value in [-1, 1]
// precision: that of shoal_snoiseGrad
#ifndef SHOAL_NOISE_SNOISE
#define SHOAL_NOISE_SNOISE

float shoal_snoise(vec3 p) { return shoal_snoiseGrad(p).x; }

#endif

#endif // SHOAL_GODOT_NOISE
