// Shoal for Godot 4 — water (generated from shaders/water/*.glsl by @shoal/shaders' build; do not edit).
// Copy the folder to res://addons/shoal/ and #include "res://addons/shoal/water.gdshaderinc".
#ifndef SHOAL_GODOT_WATER
#define SHOAL_GODOT_WATER
#include "res://addons/shoal/noise.gdshaderinc"
#include "res://addons/shoal/optics.gdshaderinc"
#include "res://addons/shoal/lighting.gdshaderinc"
#include "res://addons/shoal/surface.gdshaderinc"

// ---- water/absorbed.glsl
// shoal_waterAbsorbed — what is seen through water: `seen` dimmed by the transmittance of its path
// (Beer–Lambert's, water/absorption.glsl), the light it loses made up by the water's own scattered
// colour. The water's composite calls it on the refraction (from above) and on all the surface
// shows (from below), so every engine absorbs alike.
// in:  seen — linear colour of what lies beyond the water; scatter — the water's own colour;
//      transmittance in [0, 1] per channel
// out: linear RGB
// precision: float32
#ifndef SHOAL_WATER_ABSORBED
#define SHOAL_WATER_ABSORBED

vec3 shoal_waterAbsorbed(vec3 seen, vec3 scatter, vec3 transmittance) {
  return mix(scatter, seen, transmittance);
}

#endif

// ---- water/absorption.glsl
// shoal_waterTransmittance — the share of the light from behind the surface that reaches it
// through `pathLength` of water, per colour channel: Beer–Lambert, exp(−σ·d) with σ each channel's
// extinction per unit length, times 1 − opacity (waterOpacity's constant share of the water's
// colour; 0 leaves the law alone). The rest of the light is the water's own, scattered colour.
// in:  absorption ≥ 0 — extinction per unit length, per channel; pathLength — the distance the
//      light travels in water (below 0 counts as 0); opacity in [0, 1]
// out: per-channel transmittance in [0, 1]
// precision: float32 exp (relative 1e-6)
#ifndef SHOAL_WATER_ABSORPTION
#define SHOAL_WATER_ABSORPTION

vec3 shoal_waterTransmittance(vec3 absorption, float pathLength, float opacity) {
  return (1.0 - opacity) * exp(-absorption * max(pathLength, 0.0));
}

#endif

// ---- water/direction-uv.glsl
// shoal_directionUV — where a camera's image shows a direction: the image point of the point at
// infinity along it (a projective lookup of a direction, as an environment map is looked up).
// Seen from below, a ray leaving the water bends away from the normal (Snell's law; the whole sky
// above is squeezed into a cone of 48.6° about the zenith, Snell's window), so the image point
// straight behind the surface is not what the pixel sees: its bent ray's direction is, with what
// lies above taken as far away (exact for the sky; near objects are off by their parallax).
// in:  dir — a direction in world axes (any length; 0 finds nothing); viewRotation — world → view
//      axes; projection — the camera's (perspective: an orthographic camera's image holds no
//      direction, and nothing is found)
// out: (uv, inside): the image coordinate in [0,1]², and 1 where the direction lies in front of
//      the camera and inside its view, else 0 (the caller takes the sky along dir there)
// precision: float32
#ifndef SHOAL_WATER_DIRECTION_UV
#define SHOAL_WATER_DIRECTION_UV

vec3 shoal_directionUV(vec3 dir, mat3 viewRotation, mat4 projection) {
  vec4 clip = projection * vec4(viewRotation * dir, 0.0);
  float inside = clip.w > 0.0 && max(abs(clip.x), abs(clip.y)) <= clip.w ? 1.0 : 0.0;
  return vec3(clip.xy / max(clip.w, 1e-30) * 0.5 + 0.5, inside);
}

#endif

// ---- water/edge-safe.glsl
// shoal_edgeSafeUV — a distorted lookup that stays inside its texture.
// Plain uv + offset leaves the texture near its borders, where the lookup either clamps (a smear:
// every pixel within |offset| of the border reads the same edge texel) or wraps (the opposite
// side bleeds in). Here the offset fades linearly to zero over a band of width `margin` at each
// border, so the distortion stays continuous and monotone (d uv'/d uv ∈ [0, 2]) and, when
// |offset| ≤ margin, never passes the outermost texel centre; a final clamp covers larger offsets.
// in:  uv — undistorted coordinate; offset — the distortion; texel — 1 / texture size;
//      margin > 0 — the largest |offset| component the caller makes (for ripples: their strength)
// out: uv' within [texel/2, 1 − texel/2]²
// precision: float32
#ifndef SHOAL_WATER_EDGE_SAFE
#define SHOAL_WATER_EDGE_SAFE

vec2 shoal_edgeSafeUV(vec2 uv, vec2 offset, vec2 texel, float margin) {
  vec2 lo = 0.5 * texel;
  vec2 hi = 1.0 - 0.5 * texel;
  vec2 room = max(min(uv - lo, hi - uv), 0.0);
  vec2 fade = clamp(room / margin, 0.0, 1.0);
  return clamp(uv + offset * fade, lo, hi);
}

#endif

// ---- water/sample-edge-safe.glsl
// shoal_sampleEdgeSafe — sample a projective texture at a distorted coordinate that stays inside it
// (see water/edge-safe.glsl for why).
// in:  tex — the texture; uv — undistorted coordinate; offset — the distortion (uv units);
//      texel — 1 / texture size; margin — the largest |offset| component (see water/edge-safe.glsl)
// out: the texel colour at the kept-inside coordinate
// precision: that of the sampler
#ifndef SHOAL_WATER_SAMPLE_EDGE_SAFE
#define SHOAL_WATER_SAMPLE_EDGE_SAFE

vec4 shoal_sampleEdgeSafe(sampler2D tex, vec2 uv, vec2 offset, vec2 texel, float margin) {
  return texture(tex, shoal_edgeSafeUV(uv, offset, texel, margin));
}

#endif

// ---- water/lookup-spread.glsl
// shoal_sampleSpread — the reflection's lookup blurred by the ripples a pixel cannot resolve, as
// far as shoal_lookupSpread says (footprint filtering, as LEAN mapping's roughness, Olano & Baker
// 2010, here applied to a projective lookup instead of a lobe). The normal's filter (water/ripple-normal.glsl)
// leaves slopes of variance σ² per axis unresolved; a slope δ turns the mirror ray by 2δ in the
// plane of incidence and by 2δ (N·V) across it. What the ray meets at a distance `reach` from the
// surface moves by reach · 2δ, which the mirrored eye, `eyeDistance` from the surface, sees turned
// by reach / (eyeDistance + reach) of that (all of it far away); near the view centre a direction
// turned by θ moves a projective lookup by θ · P/2 (P the projection's focal scale, P[0][0] and
// P[1][1]; an orthographic projection moves it by the distance moved · P/2). So the lookups of the
// pixel's facets spread, as a standard deviation in uv, by σ · (P[0][0] · (N·V), P[1][1]) times
// that share: first order in σ, with the plane of incidence upright on screen (a level camera).
// shoal_sampleSpread averages the texture over that Gaussian by a 3 × 3 Gauss–Hermite product
// rule (nodes 0, ±√3 σ, weights 2/3, 1/6: exact for polynomials of degree 5), edge-safe
// (water/edge-safe.glsl); one lookup where the spread is under a quarter texel.
// in:  slopeVariance ≥ 0 — unresolved slope variance per axis; cosView = |N·V| in [0, 1];
//      focal — (P[0][0], P[1][1]) of the camera the texture was drawn for; reach — from the
//      surface to what the lookup shows (< 0: nothing, the sky far away); eyeDistance — from the
//      eye to the surface (< 0: an orthographic camera)
//      tex, uv, offset, texel, margin — as shoal_sampleEdgeSafe; spread ≥ 0 — standard deviation (uv)
// out: the spread (uv units, per axis); the blurred texel colour
// precision: that of the sampler
#ifndef SHOAL_WATER_LOOKUP_SPREAD
#define SHOAL_WATER_LOOKUP_SPREAD

vec2 shoal_lookupSpread(float slopeVariance, float cosView, vec2 focal, float reach, float eyeDistance) {
  // an orthographic mirror moves a lookup only by what the ray meets: the sky (none) stays put
  float share = eyeDistance < 0.0 ? max(reach, 0.0) : reach < 0.0 ? 1.0 : reach / (eyeDistance + reach);
  return sqrt(max(slopeVariance, 0.0)) * share * focal * vec2(cosView, 1.0);
}

vec4 shoal_sampleSpread(sampler2D tex, vec2 uv, vec2 offset, vec2 spread, vec2 texel, float margin) {
  if (spread.x < 0.25 * texel.x && spread.y < 0.25 * texel.y) return shoal_sampleEdgeSafe(tex, uv, offset, texel, margin);
  vec2 step = 1.7320508 * spread;
  // the taps reach √3 σ past the offset: their distortion fades over that much more at the borders
  float reach = margin + max(step.x, step.y);
  vec4 sum = vec4(0.0);
  for (int i = -1; i <= 1; i++) {
    for (int j = -1; j <= 1; j++) {
      float weight = (i == 0 ? 0.6666667 : 0.1666667) * (j == 0 ? 0.6666667 : 0.1666667);
      sum += weight * shoal_sampleEdgeSafe(tex, uv, offset + step * vec2(float(i), float(j)), texel, reach);
    }
  }
  return sum;
}

#endif

// ---- water/path-below.glsl
// shoal_waterPathBelow — how far a line of sight runs under the water: the part of the segment
// start → end on the plane's water side, or with `endless` (it met nothing: the sky) of the ray
// from start through end, which stays in the water for ever unless it rises to the plane.
// in:  start, end — points in one space; plane — (n, w), unit n, dot(n, p) + w < 0 in the water
// out: the length under the water, ≥ 0; 1e30 for an endless ray that stays in it
// precision: float32 (relative 1e-6 of the segment's length)
#ifndef SHOAL_WATER_PATH_BELOW
#define SHOAL_WATER_PATH_BELOW
float shoal_waterPathBelow(vec3 start, vec3 end, bool endless, vec4 plane) {
  float s0 = dot(plane.xyz, start) + plane.w;
  float s1 = dot(plane.xyz, end) + plane.w;
  float span = length(end - start);
  // where the line meets the plane, as a share of the segment (unused where it runs level)
  float t = s0 == s1 ? 0.0 : s0 / (s0 - s1);
  // a segment: all of it in the water, none, or the part on the water's side of t
  float part = s0 <= 0.0 ? (s1 <= 0.0 ? 1.0 : t) : (s1 <= 0.0 ? 1.0 - t : 0.0);
  // a ray: rising, in the water up to the plane; sinking or level, for ever where it is in the
  // water or enters it
  float ray = s1 > s0 ? (s0 < 0.0 ? span * t : 0.0) : (s0 < 0.0 || s1 < s0 ? 1e30 : 0.0);
  return endless ? ray : span * part;
}
#endif

// ---- water/projective.glsl
// shoal_projectiveUV — the texture coordinate at which a projective texture (a reflection or
// refraction target rendered from the same or a mirrored view) holds the point whose clip-space
// position is clipPos (Belyaev 2003, projective texturing; Novén 2017, section 5).
// in:  clipPos — clip-space position (w > 0 for points in front of the camera), interpolated
//      per fragment; divide here, not in the vertex shader, or the mapping is not projective
// out: uv in [0,1]² for points inside the view
// precision: float32
#ifndef SHOAL_WATER_PROJECTIVE
#define SHOAL_WATER_PROJECTIVE

vec2 shoal_projectiveUV(vec4 clipPos) { return clipPos.xy / clipPos.w * 0.5 + 0.5; }

#endif

// ---- water/reflected-ray.glsl
// shoal_waterReflectedRay — the direction to look along for the water's reflection, where the
// reflected ray is looked up by direction (an analytic sky): the mirror direction of toEye about
// the facing normal, or, where a tilted facet sends it across the mean plane, that ray after its
// second reflection there (mirrored in the plane), the ray water/shade.glsl weighs by that
// reflection's Fresnel share. Without it a crossing ray would look up the sky below the horizon.
// in:  facing — unit normal on the viewer's side; toEye — unit, towards the eye; planeNormal —
//      the mean plane's unit normal, towards the air; below — the eye is under the water
// out: a unit direction on the eye's side of the plane
// precision: float32
#ifndef SHOAL_WATER_REFLECTED_RAY
#define SHOAL_WATER_REFLECTED_RAY

vec3 shoal_waterReflectedRay(vec3 facing, vec3 toEye, vec3 planeNormal, bool below) {
  vec3 r = 2.0 * dot(facing, toEye) * facing - toEye;
  float away = dot(r, planeNormal) * (below ? -1.0 : 1.0);
  return away < 0.0 ? r - 2.0 * dot(r, planeNormal) * planeNormal : r;
}

#endif

// ---- water/ripple-clock.glsl
// shoal_rippleClock — a bounded, periodic clock for the ripples' noise.
// Eqs 7–8 move through the noise along z = time · speed, which grows without bound: float32 loses
// the noise's detail after hours, and an engine clock that wraps (Godot's TIME, at 3600 s) makes
// the ripples jump. Here the noise coordinate runs round a circle instead, of circumference
// period · speed in the (x, z) plane of noise space: it moves at the same speed, repeats exactly
// every `period` seconds (choose one that divides the engine's wrap), and stays within
// period · speed / π of the start. Add .x to the noise-space x, use .y as eq 7's t.
// in:  time — seconds (any; only time mod period matters); speed ≥ 0 — noise units per second;
//      period > 0 — seconds per cycle
// out: vec2(x drift, t) in noise units; (0, 0) at time 0, ≈ (0, speed · time) for small times
// precision: float32; the phase carries the rounding of time / period, a position error of
//            ~2·2^-23·speed·time: keep time within a period or two (WaterSystem wraps it on the CPU)
#ifndef SHOAL_WATER_RIPPLE_CLOCK
#define SHOAL_WATER_RIPPLE_CLOCK

vec2 shoal_rippleClock(float time, float speed, float period) {
  const float tau = 6.283185307179586;
  float radius = period * speed / tau;
  float angle = tau * fract(time / period);
  return radius * vec2(cos(angle) - 1.0, sin(angle));
}

#endif

// ---- water/ripple-normal.glsl
// shoal_rippleNormal — the water's normal from the analytic gradient of its ripple noise
// (Novén 2017, eqs 10–13), in the plane's own frame (x, z along the surface, y its normal),
// filtered to the pixel. The surface is y = h, h = height · fbm(q, t) with q the noise-space
// position; its normal is (−∇h, 1), so eq 12 adds g⊥ with g = −∇h. Octaves finer than the pixel
// would alias into sparkling glints: noise/fbm-filtered.glsl fades them with the footprint and
// returns the slope variance they carried, for the glint's lobe (water/shade.glsl).
// in:  q, t — the noise-space position and slice (water/ripple-clock.glsl gives the moving ones);
//      slope — height · (noise units per world unit): the bump's world-space scale of ∇fbm;
//      footprint ≥ 0 — a pixel's size in first-octave noise units (length(fwidth(q)))
// out: .xyz the unit normal, y ≥ 0; .w the unresolved slope variance per axis (world slopes)
// options: SHOAL_FBM_OCTAVES (noise/fbm.glsl), the most octaves evaluated
// precision: float32
#ifndef SHOAL_WATER_RIPPLE_NORMAL
#define SHOAL_WATER_RIPPLE_NORMAL

vec4 shoal_rippleNormal(vec2 q, float t, float slope, float footprint) {
  float unresolved;
  vec4 ripple = shoal_fbmGradFiltered(vec3(q, t), 2.0, 0.5, footprint, unresolved);
  vec3 gradient = slope * vec3(ripple.y, 0.0, ripple.z);
  return vec4(shoal_perturbNormal(vec3(0.0, 1.0, 0.0), -gradient), slope * slope * unresolved);
}

#endif

// ---- water/ripple.glsl
// shoal_rippleOffset — animated distortion of the reflection/refraction lookups (Novén 2017, eqs 7–8):
//   nx = snoise(u, v, t),  ny = snoise(u, v + t, c),  with (u, v) = uv · scale and t = time · speed.
// shoal_rippleOffsetAt takes the noise-space (u, v) and t directly, for callers that run the
// clock themselves (water/ripple-clock.glsl keeps t bounded and periodic).
// in:  uv — surface coordinate (world xz or texture uv); time — seconds; scale > 0 — ripples per
//      unit; speed — noise-space units per second; strength — offset size in texture uv
// out: the uv offset, each component in [−strength, strength]
// precision: float32; t must stay small enough to keep sub-unit resolution in the noise's z
//      (|t| < ~1e4; long-running callers use shoal_rippleClock)
#ifndef SHOAL_WATER_RIPPLE
#define SHOAL_WATER_RIPPLE

vec2 shoal_rippleOffsetAt(vec2 q, float t, float strength) {
  const float slice = 7.31; // the constant c of eq 8: any slice away from eq 7's z = t
  float nx = shoal_snoise(vec3(q, t));                            // eq 7
  float ny = shoal_snoise(vec3(q.x, q.y + t, slice));             // eq 8
  return strength * vec2(nx, ny);
}

vec2 shoal_rippleOffset(vec2 uv, float time, float scale, float speed, float strength) {
  return shoal_rippleOffsetAt(uv * scale, time * speed, strength);
}

#endif

// ---- water/screen-space-reflection.glsl
// shoal_screenSpaceReflection — the water's mirror image found in the opaque image already drawn,
// instead of drawing the scene again from a mirrored camera (Novén 2017, section 5, does the
// latter). The flat plane's mirror ray from the water point is marched across the screen against
// the opaque pass's depth buffer, perspective-correctly (McGuire & Mara 2014: equal steps on the
// screen, depth interpolated as 1/w), then refined by bisection. It finds what the planar pass
// would draw where that is on screen and not hidden; elsewhere it reports a miss, and the caller
// looks up the sky.
// in:  start — the water point relative to the eye, in world axes; dir — the unit mirror direction
//      (the view ray reflected in the mean plane: the ripples offset the found coordinate, as they
//      offset the planar lookup); viewRotation — world → view axes; projection — the camera's;
//      depthMap — the opaque pass's depth over this view; ndcFromDepth — (scale, bias) taking a
//      depth sample to NDC z (OpenGL: (2, −1); a [0, 1] clip depth: (1, 0)); clearDepth — the
//      depth sample where nothing was drawn (1, or 0 for a reversed buffer); reach — the longest
//      ray in world units (the camera's far distance); thickness — how far behind a depth sample
//      an object is taken to extend, as a share of its distance from the eye
// out: (uv, share): the screen coordinate of the reflected point, and how much of its colour to
//      take — 1 for a hit, fading to 0 near the screen's edges where the image ends, 0 for a miss
// precision: float32; depth as stored (24-bit: ~1e-7 of the depth range)
#ifndef SHOAL_WATER_SCREEN_SPACE_REFLECTION
#define SHOAL_WATER_SCREEN_SPACE_REFLECTION

// steps across the screen, then bisections between the last two
#ifndef SHOAL_SSR_STEPS
#define SHOAL_SSR_STEPS 24
#endif
#define SHOAL_SSR_REFINE 5

float shoal_ssrDepth(sampler2D depthMap, vec2 uv) {
  return texture(depthMap, uv).x;
}

// The view-space z whose projection has NDC z `ndcZ` (perspective or orthographic alike): solves
// ndcZ = (p[2][2] z + p[3][2]) / (p[2][3] z + p[3][3]).
float shoal_ssrViewZ(float ndcZ, mat4 p) {
  return (p[3][2] - ndcZ * p[3][3]) / (ndcZ * p[2][3] - p[2][2]);
}

// The NDC z of view-space z.
float shoal_ssrNdcZ(float z, mat4 p) {
  return (p[2][2] * z + p[3][2]) / (p[2][3] * z + p[3][3]);
}

vec3 shoal_screenSpaceReflection(vec3 start, vec3 dir, mat3 viewRotation, mat4 projection, sampler2D depthMap,
                                 vec2 ndcFromDepth, float clearDepth, float reach, float thickness) {
  vec3 v0 = viewRotation * start;
  vec3 vd = viewRotation * dir;
  vec4 c0 = projection * vec4(v0, 1.0);
  vec4 cd = projection * vec4(vd, 0.0);
  // a ray turning towards the eye stops before it reaches the eye's plane (w = 0)
  float len = cd.w < 0.0 ? min(reach, 0.99 * c0.w / -cd.w) : reach;
  vec4 c1 = c0 + cd * len;
  vec2 p0 = c0.xy / c0.w;
  vec2 p1 = c1.xy / c1.w;
  // only the part of the segment on the screen (p0 is: the water point is visible)
  vec2 d = p1 - p0;
  float f = 1.0;
  if (d.x > 0.0) f = min(f, (1.0 - p0.x) / d.x);
  if (d.x < 0.0) f = min(f, (p0.x + 1.0) / -d.x);
  if (d.y > 0.0) f = min(f, (1.0 - p0.y) / d.y);
  if (d.y < 0.0) f = min(f, (p0.y + 1.0) / -d.y);
  // NDC depth is affine along the screen, so the ray's is a mix of its ends'; view z (for the
  // thickness test) interpolates as z/w over 1/w
  float n0 = c0.z / c0.w;
  float n1 = c1.z / c1.w;
  vec2 zw0 = vec2(v0.z, 1.0) / c0.w;
  vec2 zw1 = vec2(v0.z + vd.z * len, 1.0) / c1.w;
  // +1 where NDC depth grows with distance (OpenGL's), −1 where it falls (a reversed buffer)
  float order = sign(shoal_ssrNdcZ(-2.0, projection) - shoal_ssrNdcZ(-1.0, projection));
  float stride = f / float(SHOAL_SSR_STEPS);

  float before = 0.0;
  float after = -1.0;
  for (int k = 1; k <= SHOAL_SSR_STEPS; k++) {
    float g = stride * float(k);
    float depth = shoal_ssrDepth(depthMap, mix(p0, p1, g) * 0.5 + 0.5);
    // behind what was drawn there (compared in NDC depth, one mix per step) …
    if (abs(depth - clearDepth) > 1e-7 && order * (mix(n0, n1, g) - (depth * ndcFromDepth.x + ndcFromDepth.y)) > 0.0) {
      // … and by no more than that object's assumed thickness plus the depth the step spans
      // (else the ray passed behind it)
      vec2 zw = mix(zw0, zw1, g);
      vec2 zwLast = mix(zw0, zw1, g - stride);
      float rayZ = zw.x / zw.y;
      float sceneZ = shoal_ssrViewZ(depth * ndcFromDepth.x + ndcFromDepth.y, projection);
      if (sceneZ - rayZ < thickness * -sceneZ + abs(rayZ - zwLast.x / zwLast.y)) {
        after = g;
        break;
      }
    }
    before = g;
  }
  // (no early return on a miss: one exit, as TSL, which this chunk is translated to, needs)
  bool hit = after >= 0.0;
  // the crossing lies between `before` (in front of the depth, or behind an object the ray passed
  // behind) and `after` (on the surface): bisect with the same test, so a thin object the ray
  // passed behind just before is not what it finds
  if (hit) {
    for (int k = 0; k < SHOAL_SSR_REFINE; k++) {
      float g = 0.5 * (before + after);
      float depth = shoal_ssrDepth(depthMap, mix(p0, p1, g) * 0.5 + 0.5);
      vec2 zw = mix(zw0, zw1, g);
      vec2 zwBefore = mix(zw0, zw1, before);
      float rayZ = zw.x / zw.y;
      float sceneZ = shoal_ssrViewZ(depth * ndcFromDepth.x + ndcFromDepth.y, projection);
      float behind = sceneZ - rayZ;
      if (abs(depth - clearDepth) > 1e-7 && behind > 0.0 && behind < thickness * -sceneZ + abs(rayZ - zwBefore.x / zwBefore.y)) after = g;
      else before = g;
    }
  }
  vec2 uv = mix(p0, p1, after) * 0.5 + 0.5;
  // the image ends at the screen's edges: fade the hit out over the last 4% of it
  vec2 edge = min(uv, 1.0 - uv);
  return hit ? vec3(uv, smoothstep(0.0, 0.04, min(edge.x, edge.y))) : vec3(0.0);
}

#endif

// ---- water/shade.glsl
// shoal_waterShade — the water's colour from what it reflects and what lies behind it: the one
// composite every engine calls (three.js's WaterMaterial, the Godot pack's water.gdshader) and the
// float64 reference mirrors (@shoal/reference, waterShade). Novén 2017: Fresnel reflectance, exact
// (eqs 2–4) or Schlick (eqs 5–6, taken at the transmitted angle from below), mixes reflection
// and refraction; the refracted light is the scene behind, seen through water colour; a Phong
// glint (eqs 14–15, specular only) adds the sun's reflection above the water.
// Two additions for ripples finer than the pixel (both on the filtered normal: where the slopes
// are unresolved, neither sees their spread — the Fresnel and crossing terms of the average are
// still those of the mean normal):
// - a facet tilted far enough sends the reflected ray across the mean plane, into the water (or,
//   from below, out of it): it meets the surface again at grazing incidence, where the share F of
//   it is reflected on (`reflected`, the colour the mirror shows there, or the sky along
//   water/reflected-ray.glsl's onward ray) and the rest is waterColor (from below, where that
//   rest would leave into the air, an approximation: past the critical angle it is 0);
// - the slope variance the normal's filter took away (water/ripple-normal.glsl) widens the glint's
//   lobe and lowers its peak, keeping its energy: for a lobe (R·V)^α ≈ exp(−α φ²/2), slopes of
//   variance σ² per axis spread R by 4σ² in the plane of incidence and 4σ² (N·L)² across it, so
//   with a = 4σ²α the lobe is 1 + a and 1 + a (N·L)² times as wide (in variance) along the two,
//   and its peak 1 / √((1 + a)(1 + a (N·L)²)) as high (Toksvig 2005; Olano & Baker 2010). Each
//   direction keeps its own width: with φ⊥ the eye's angle out of the plane of incidence,
//   lobe = (R·V)^(α/(1+a)) · exp(−α sin²φ⊥ / 2 · (1/(1 + a (N·L)²) − 1/(1 + a))) · peak. A low sun's
//   glitter is a long streak towards the eye, which one exponent for both (their geometric mean)
//   rounds off. At σ = 0 it is Phong's specular term (eqs 14–15) exactly.
// in:  facing — the unit normal on the viewer's side (surface/face-viewer.glsl); toEye — unit,
//      towards the eye; planeNormal — the mean plane's unit normal, towards the air; below — the
//      eye is under the water; ior ≥ 1 — the water's index; exactFresnel — eqs 2–4 rather than
//      Schlick (pass a constant and the other form compiles away); reflected — the colour seen
//      along the reflected ray; behind — the colour of the scene seen through the surface;
//      transmittance in [0, 1] — the share of `behind` that reaches the eye (the rest is
//      waterColor); sunDirection — unit, towards the sun; sunColor; specular ≥ 0 (k_s);
//      shininess > 0 (α); slopeVariance ≥ 0 — unresolved slope variance per axis (0: none)
// out: linear RGB
// precision: float32; that of the Fresnel forms (optics/) and of pow, as Phong's (lighting/phong.glsl)
#ifndef SHOAL_WATER_SHADE
#define SHOAL_WATER_SHADE

vec3 shoal_waterShade(vec3 facing, vec3 toEye, vec3 planeNormal, bool below, float ior, bool exactFresnel,
                      vec3 reflected, vec3 behind, float transmittance, vec3 waterColor,
                      vec3 sunDirection, vec3 sunColor, float specular, float shininess, float slopeVariance) {
  float cosTheta = abs(dot(facing, toEye));
  float n1 = below ? ior : 1.0;
  float n2 = below ? 1.0 : ior;
  float reflectance = exactFresnel ? shoal_fresnelExact(cosTheta, n1, n2) : shoal_fresnelSchlick(cosTheta, n1, n2);
  // the reflected ray's height over the plane, on the eye's side: < 0, it crosses into the other medium
  float away = dot(2.0 * dot(facing, toEye) * facing - toEye, planeNormal) * (below ? -1.0 : 1.0);
  if (away < 0.0) {
    float again = exactFresnel ? shoal_fresnelExact(-away, n1, n2) : shoal_fresnelSchlick(-away, n1, n2);
    reflected = mix(waterColor, reflected, again);
  }
  vec3 refracted = mix(waterColor, behind, transmittance);
  // From below the sun's glint would be seen through the surface, refracted: not modelled.
  float a = 4.0 * slopeVariance * shininess;
  float nDotL = dot(facing, sunDirection);
  float along = 1.0 + a;
  float across = 1.0 + a * nDotL * nDotL;
  vec3 incidence = cross(sunDirection, facing); // the normal of the plane of incidence
  float outOfPlane = dot(toEye, incidence);
  float outOfPlane2 = outOfPlane * outOfPlane / max(dot(incidence, incidence), 1e-12); // sin² φ⊥
  float rDotV = max(dot(shoal_reflect(sunDirection, facing), toEye), 0.0);
  float lobe = pow(rDotV, shininess / along) * exp(-0.5 * shininess * outOfPlane2 * (1.0 / across - 1.0 / along)) * inversesqrt(along * across);
  vec3 glint = below || nDotL <= 0.0 ? vec3(0.0) : specular * lobe * sunColor;
  return mix(refracted, reflected, reflectance) + glint;
}

#endif

// ---- water/shore-foam.glsl
// shoal_shoreFoam — how much foam covers the water along the shore: patches from the ripples' own
// noise (noise/snoise.glsl, at six times their scale and drifting with their clock), solid at the
// waterline and thinning out to none where the water is as deep as the shoreline's width. Where
// the pixel cannot resolve the patches (far away), their contrast fades with the footprint
// (as noise/fbm-filtered.glsl weighs an octave), leaving their average: a soft band, no sparkle.
// in:  q, t — the ripples' noise-space position and slice (water/ripple-clock.glsl); band in
//      [0, 1] — 1 at the waterline, 0 at the shoreline's width of water depth and deeper;
//      footprint ≥ 0 — a pixel's size in ripple noise cells; amount in [0, 1] — the foam's cover at
//      the waterline
// out: the share of the water foam covers, in [0, amount]; 0 wherever band is 0
// precision: float32
#ifndef SHOAL_WATER_SHORE_FOAM
#define SHOAL_WATER_SHORE_FOAM

// foam cells per ripple cell, and how fast the pattern drifts against the ripples' slice
#define SHOAL_FOAM_SCALE 6.0
#define SHOAL_FOAM_DRIFT 1.7

float shoal_shoreFoam(vec2 q, float t, float band, float footprint, float amount) {
  // the patches' contrast, by how well the pixel resolves them (the octaves' weight of
  // noise/fbm-filtered.glsl, for noise spanning that many pixel-sized cells)
  float cells = footprint * SHOAL_FOAM_SCALE;
  float n = shoal_snoise(vec3(q * SHOAL_FOAM_SCALE, t * SHOAL_FOAM_DRIFT + 11.0)) / (1.0 + 4.0 * cells * cells);
  // noise in [−1, 1] against a threshold the band lowers: above 0.8 of it (near the waterline) most
  // of the water clears it, at 0.2 little does, at 0 none (n − 1.2 < −0.2)
  return amount * smoothstep(-0.2, 0.2, n + 2.0 * band - 1.2);
}

#endif

// ---- water/view-from-depth.glsl
// shoal_viewFromDepth — the view-space point a depth texture holds at a texture coordinate: the
// inverse of the projection that drew it, applied to the point's normalised device coordinates.
// in:  uv — the coordinate in [0, 1]² (up the image, as OpenGL's); depth — the texel's window
//      depth; ndcFromDepth — (scale, bias) to NDC z: (2, −1) for OpenGL's [−1, 1], (1, 0) for
//      [0, 1]; inverseProjection — the inverse of the projection that drew the depth
// out: the view-space position (the camera looks down −z)
// precision: float32; relative to the depth's own resolution near the far plane
#ifndef SHOAL_WATER_VIEW_FROM_DEPTH
#define SHOAL_WATER_VIEW_FROM_DEPTH

vec3 shoal_viewFromDepth(vec2 uv, float depth, vec2 ndcFromDepth, mat4 inverseProjection) {
  vec4 view = inverseProjection * vec4(uv * 2.0 - 1.0, depth * ndcFromDepth.x + ndcFromDepth.y, 1.0);
  return view.xyz / view.w;
}

#endif

#endif // SHOAL_GODOT_WATER
