// WaterSystem surface shading (Novén 2017): the inputs three.js has — the reflection target or
// the analytic sky, the refraction target or the copy of the opaque pass — gathered here and
// composed by shoal_waterShade (shaders/water/shade.glsl), the composite every engine calls.
// Ripples offset both projective lookups (eqs 7–8) through the edge-safe helper; normals come
// from the noise gradient (eqs 10–13, shaders/water/ripple-normal.glsl), filtered to the pixel.
// Beyond the paper: with SHOAL_TRACED_LOOKUPS the lookups follow the facet's own reflected and
// refracted rays to the depth their targets hold instead of the noise offsets (and a reflected ray
// the mirror cannot follow is marched through the opaque pass's image); with SHOAL_SAMPLES
// k > 1 the ripples are shaded at k × k points of the pixel's footprint and averaged (glints and
// ripple-bent lookups finer than the pixel are integrated, not only widened; the view ray and the
// projective coordinates stay the pixel centre's).
#include <common>
#include <logdepthbuf_pars_fragment>
#include <clipping_planes_pars_fragment>
#include <fog_pars_fragment>
#include <shoal_lighting>
#include <shoal_surface>
#include <shoal_water>
#include <shoal_inverse_tone_mapping>

uniform sampler2D reflectionMap;
uniform sampler2D refractionMap;
uniform vec2 reflectionTexel;
uniform vec2 refractionTexel;
// 0: analytic sky, 1: the reflection target, 2: found in the opaque pass's image (screen space), 3: the same, sRGB-encoded
uniform float reflectionSource;
// 0: nothing behind the surface was rendered, 1: the refraction target, 2: the same, sRGB-encoded
uniform float refractionSource;
// 1: the copy of the opaque pass holds tone-mapped colours (a tone-mapped canvas), undone after decoding
uniform float copyToneMapped;
// the camera's projection (a ShaderMaterial's fragment stage is given none)
uniform mat4 cameraProjection;
uniform mat3 shoalPlaneFrame;
uniform vec3 eyeOffset;
uniform float time;
uniform float rippleScale;
uniform float rippleSpeed;
uniform float rippleStrength;
uniform float ripplePeriod;
uniform float normalStrength;
uniform float ior;
uniform vec3 waterColor;
uniform float waterOpacity;
uniform vec3 sunDirection;
uniform vec3 sunColor;
uniform float shininess;
uniform float specularStrength;
uniform vec3 skyHorizon;
uniform vec3 skyZenith;
// 0: gradient sky with sun (shoal_skyColor), 1: flat skyFlatColor (a plain background colour)
uniform float skyFlat;
uniform vec3 skyFlatColor;

#ifdef SHOAL_SCREEN_SPACE_REFLECTION
// the opaque pass's colour (the copy 'reuse' refracts) and depth, over this view
uniform sampler2D screenColorMap;
uniform sampler2D screenDepthMap;
uniform vec2 screenTexel;
// the camera's far distance: the longest mirror ray marched
uniform float screenRayReach;
#endif

#ifdef SHOAL_ABSORPTION
// Beer–Lambert absorption (water/absorbed.glsl) over the light's path in water: from above,
// from the surface to what the refraction shows (the point its depth holds); from below, from
// the surface to the eye
uniform vec3 absorption;
#endif

#ifdef SHOAL_SHORELINE
// the soft shoreline: the water depth over which the water fades in from the shore (world units),
// and the foam's cover at the waterline
uniform float shorelineWidth;
uniform float shoreFoam;
#endif

#if defined(SHOAL_ABSORPTION) || defined(SHOAL_TRACED_LOOKUPS) || defined(SHOAL_SHORELINE)
// the depth of what the refraction shows, and the inverse of the projection that drew it
uniform sampler2D behindDepthMap;
uniform mat4 behindProjectionInverse;
// 1: that depth is bound this frame
uniform float behindDepthBound;
// 1: it is a separate pass's at a fraction of the view's size, whose texels at the shore hold
// nothing (the land above the water, clipped away): what lies behind is read at the four texels
// around the pixel, over those that hold something
uniform float behindGathers;
// 1: it is a separate pass's, which clips away the land above the water
uniform float behindClipped;
#endif

#if defined(SHOAL_TRACED_LOOKUPS) || defined(SHOAL_ABSORPTION)
// the reflection target's depth; its inverse: the mirror's normalised device coordinates → world
// offset from the surface origin (as eyeOffset); 1: that depth is bound this frame
uniform sampler2D reflectionDepthMap;
uniform mat4 reflectionUnproject;
uniform float reflectionDepthBound;
#endif

#ifdef SHOAL_TRACED_LOOKUPS
// the reflection's matrix for directions: world → clip
uniform mat4 reflectionDirections;
// 1: the depth behind is the opaque pass's, drawn by this camera ('reuse'), with its colour the
// refraction map: what the mirror cannot show is looked for there; the camera's far distance
uniform float behindIsOpaque;
uniform float tracedRayReach;
#endif

varying vec2 vShoalGround;
varying vec3 vShoalToEye;
varying vec4 vShoalReflectionClip;
varying vec4 vShoalRefractionClip;

#ifdef SHOAL_FRESNEL_EXACT
const bool shoal_exactFresnel = true;
#else
const bool shoal_exactFresnel = false;
#endif

vec3 shoal_waterSky(vec3 dir) {
  return skyFlat > 0.5 ? skyFlatColor : shoal_skyColor(dir, normalize(sunDirection), skyHorizon, skyZenith, sunColor);
}

// The refraction map's colour at uv, in linear light (an encoded or tone-mapped copy undone).
vec3 shoal_refractionColor(vec2 uv) {
  vec3 seen = texture2D(refractionMap, uv).rgb;
  if (refractionSource > 1.5) seen = shoal_srgbToLinear(seen);
  if (copyToneMapped > 0.5) seen = shoal_inverseToneMapping(seen);
  return seen;
}

#if defined(SHOAL_ABSORPTION) || defined(SHOAL_TRACED_LOOKUPS) || defined(SHOAL_SHORELINE)
// The view-space point the depth holds at uv (through the projection that drew it).
vec3 shoal_behindView(vec2 uv) {
  return shoal_viewFromDepth(uv, texture2D(behindDepthMap, uv).x, vec2(2.0, -1.0), behindProjectionInverse);
}
#endif

#ifdef SHOAL_ABSORPTION
// The point behind at uv, filtered as the colour is: the four depth texels around it, their
// points weighted bilinearly (a depth cannot be filtered, and the nearest texel's point lies
// beside the pixel's, by up to half a texel of a target at a fraction of the view's size). With
// behindGathers, over the texels that hold one: a separate pass clips away the land above the
// water, so at a fraction of the view's size its texels at the shore hold nothing, and their far
// plane made a ring of deep water there. None holding one: the far plane's point at uv.
// `colour`, the lookup at uv, is replaced (with behindGathers, where a texel holds one) by the
// refraction's colour over the same texels, from the same depth reads (the others hold only the
// pass's clear colour).
vec3 shoal_filteredBehindView(vec2 uv, vec2 texel, inout vec3 colour) {
  vec2 p = uv / texel - 0.5;
  vec2 f = fract(p);
  vec2 base = (floor(p) + 0.5) * texel;
  vec4 point = vec4(0.0);
  vec4 held = vec4(0.0);
  for (int k = 0; k < 4; k++) {
    vec2 corner = vec2(float(k == 1 || k == 3), float(k >= 2));
    vec2 at = base + corner * texel;
    float depth = texture2D(behindDepthMap, at).x;
    vec2 along = mix(1.0 - f, f, corner);
    if (depth < 1.0 || behindGathers < 0.5) point += along.x * along.y * vec4(shoal_viewFromDepth(at, depth, vec2(2.0, -1.0), behindProjectionInverse), 1.0);
    if (depth < 1.0 && behindGathers > 0.5) held += along.x * along.y * vec4(shoal_refractionColor(at), 1.0);
  }
  if (held.w >= 1e-3) colour = held.rgb / held.w;
  return point.w < 1e-3 ? shoal_behindView(uv) : point.xyz / point.w;
}
#endif

#ifdef SHOAL_SHORELINE
// Far away, where shorelineWidth spans fewer pixels, the fade spans this many pixels' change of
// depth (smoothstep's steepest step over eight is under a fifth of the whole).
#define SHOAL_SHORE_FADE_PIXELS 8.0

// The water depth of the bed a depth texel holds (1e20 where it holds nothing).
float shoal_texelWaterDepth(vec2 at, vec3 surface, vec3 up) {
  float depth = texture2D(behindDepthMap, at).x;
  return depth < 1.0 ? dot(surface - shoal_viewFromDepth(at, depth, vec2(2.0, -1.0), behindProjectionInverse), up) : 1e20;
}

// The water depth under the surface point `surface` (view space; `up` the plane's normal in it)
// from the four depth texels around uv, weighted bilinearly, and the bed's colour over the texels
// that hold one (`bare`). .x: over the texels that hold a bed (1e20 where none does); .y: with
// those that hold nothing counted as depth 0, as land; .z: the shallowest bed among them. A
// separate pass clips away the land above the water, so at a fraction of the view's size its
// texels at the shore hold nothing: read as deep water they left a ring a texel wide there.
vec3 shoal_shoreDepths(vec2 uv, vec2 texel, vec3 surface, vec3 up, out vec3 bare) {
  vec2 p = uv / texel - 0.5;
  vec2 f = fract(p);
  vec2 base = (floor(p) + 0.5) * texel;
  vec4 weight = vec4(0.0);
  vec4 water = vec4(0.0);
  vec4 holds = vec4(0.0);
  float shallowest = 1e20;
  bare = vec3(0.0);
  for (int k = 0; k < 4; k++) {
    vec2 corner = vec2(float(k == 1 || k == 3), float(k >= 2));
    vec2 at = base + corner * texel;
    float under = shoal_texelWaterDepth(at, surface, up);
    vec2 along = mix(1.0 - f, f, corner);
    weight[k] = along.x * along.y;
    holds[k] = under < 1e19 ? 1.0 : 0.0;
    water[k] = under < 1e19 ? under : 0.0;
    shallowest = min(shallowest, under);
    bare += weight[k] * holds[k] * shoal_refractionColor(at);
  }
  float held = dot(weight, holds);
  if (held < 1e-3) {
    bare = shoal_refractionColor(uv);
    return vec3(1e20);
  }
  bare /= held;
  return vec3(dot(weight, water) / held, dot(weight, water), shallowest);
}

// A separate pass at the view's size, where a water pixel's texel holds nothing: the pixel is
// drawn over land just above the surface (it won the depth test there by the depth's precision,
// and the pass clipped that land away), or over nothing. It is that land (true; `bare` the bed's
// colour beside it) where a bank beside it rises to the surface: a texel next to it holds a bed
// within `band` below the surface, and the next one along a bed at least half as deep again (a
// bank reaching 0 within a texel doubles its depth over one; the flat top of something under the
// water over nothing does not rise).
bool shoal_landBeside(vec2 uv, vec2 texel, vec3 surface, vec3 up, float band, out vec3 bare) {
  float shallowest = band;
  bare = vec3(0.0);
  for (int k = 0; k < 4; k++) {
    vec2 along = k < 2 ? vec2(float(2 * k - 1), 0.0) : vec2(0.0, float(2 * k - 5));
    float next = shoal_texelWaterDepth(uv + along * texel, surface, up);
    float after = shoal_texelWaterDepth(uv + 2.0 * along * texel, surface, up);
    if (next < shallowest && after < 1e19 && after >= 1.5 * next) {
      shallowest = next;
      bare = shoal_refractionColor(uv + along * texel);
    }
  }
  return shallowest < band;
}
#endif

#if defined(SHOAL_TRACED_LOOKUPS) || defined(SHOAL_ABSORPTION)
// How far from the surface point `from` (world offset from the surface origin, as eyeOffset)
// lies what the mirror shows at uv: its depth, unprojected; < 0 where it shows nothing (the sky,
// or from below, deep water).
float shoal_reflectionReach(vec2 uv, vec3 from) {
  float depth = texture2D(reflectionDepthMap, uv).x;
  if (depth >= 1.0) return -1.0;
  vec4 met = reflectionUnproject * vec4(uv * 2.0 - 1.0, depth * 2.0 - 1.0, 1.0);
  return distance(met.xyz / met.w, from);
}
#endif

#ifdef SHOAL_TRACED_LOOKUPS
// Where the reflection target holds what the facet's onward reflected ray meets: the ray from this
// point (`from`, a world offset from the surface origin) is followed to the distance the target's
// depth gives along it, starting from the flat mirror's texel, twice (a fixed point). Where the
// mirror drew nothing that writes depth (the sky), the ray is followed to a million units: its
// direction alone. .z is 0 where the ray leaves the mirror's view (past its edges, or turning
// behind the mirrored eye): the target does not hold what it meets there.
vec3 shoal_tracedReflectionUV(vec3 from, vec3 onward) {
  vec4 along = reflectionDirections * vec4(onward, 0.0);
  vec2 uv = shoal_projectiveUV(vShoalReflectionClip);
  vec4 clip = vShoalReflectionClip;
  for (int i = 0; i < 2; i++) {
    float depth = texture2D(reflectionDepthMap, uv).x;
    vec4 met = reflectionUnproject * vec4(uv * 2.0 - 1.0, depth * 2.0 - 1.0, 1.0);
    float t = depth >= 1.0 ? 1e6 : max(dot(met.xyz / met.w - from, onward), 0.0);
    clip = vShoalReflectionClip + t * along;
    if (clip.w <= 0.0) return vec3(uv, 0.0);
    uv = shoal_projectiveUV(clip);
  }
  return vec3(uv, all(lessThanEqual(abs(clip.xy), vec2(clip.w))) ? 1.0 : 0.0);
}


// Where the refraction holds what the facet's refracted ray meets (Snell's law, eq 1): from the
// surface (`surface`, view space) along `bent` (view space) to the depth behind, by two secant
// steps on the ray's depth against the depth seen there, from the point straight behind. What
// lies on the eye's side of the plane (`up`, view space: an object above the water, in 'reuse'),
// or nothing behind (the far plane), is not followed: the straight lookup, or the last step's.
vec2 shoal_tracedRefractionUV(vec3 surface, vec3 bent, vec3 up) {
  vec2 straight = shoal_projectiveUV(vShoalRefractionClip);
  vec3 seen = shoal_behindView(straight);
  if (texture2D(behindDepthMap, straight).x >= 1.0 || dot(seen - surface, up) > 0.0) return straight;
  float t0 = 0.0;
  float g0 = seen.z - surface.z;
  float t1 = distance(surface, seen);
  for (int i = 0; i < 2; i++) {
    vec3 x = surface + t1 * bent;
    seen = shoal_behindView(shoal_projectiveUV(cameraProjection * vec4(x, 1.0)));
    if (dot(seen - surface, up) > 0.0) {
      t1 = t0;
      break;
    }
    float g1 = seen.z - x.z;
    float t2 = abs(g1 - g0) > 1e-6 * abs(surface.z) ? t1 - g1 * (t1 - t0) / (g1 - g0) : t1;
    t0 = t1;
    g0 = g1;
    t1 = max(t2, 0.0);
  }
  return shoal_projectiveUV(cameraProjection * vec4(surface + t1 * bent, 1.0));
}

#define SHOAL_WINDOW_STEPS 32
#define SHOAL_WINDOW_REFINE 8

// Whether the view-space ray point x lies behind what the depth beyond the surface holds where
// x is seen. Whatever it is hidden behind counts, the water's side too: in 'reuse' the bank
// under the water hides what lies past the line, where a ray near it meets the bank above.
// The depth is interpolated between the four texels around: a surface seen edge-on steps far
// from texel to texel, and window depth is affine over a plane's image, so this follows a plane
// exactly (and extends it over texels that hold nothing). x is given by its clip coordinates
// (linear along the ray) and its view z. .x: 1 behind, 0 in front of what is seen, 0.25 nothing
// seen there, -1 off the image; .y: how far behind (view depth; meaningless where .x is 0.25 or
// -1); .zw: the image point.
vec4 shoal_windowBehind(vec4 clip, float z) {
  vec2 uv = shoal_projectiveUV(clip);
  if (clip.w <= 0.0 || any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) return vec4(-1.0, 0.0, uv);
  vec2 cell = uv / refractionTexel - 0.5;
  vec2 f = fract(cell);
  vec2 c0 = (floor(cell) + 0.5) * refractionTexel;
  vec2 c1 = c0 + refractionTexel;
  vec4 d = vec4(texture2D(behindDepthMap, c0).x, texture2D(behindDepthMap, vec2(c1.x, c0.y)).x,
                texture2D(behindDepthMap, vec2(c0.x, c1.y)).x, texture2D(behindDepthMap, c1).x);
  // over the texels that hold something (a separate pass clipped at the plane holds nothing
  // below the waterline's image, where a ray near the line passes)
  vec4 w = vec4((1.0 - f.x) * (1.0 - f.y), f.x * (1.0 - f.y), (1.0 - f.x) * f.y, f.x * f.y) * step(d, vec4(0.9999999));
  float held = dot(w, vec4(1.0));
  float depth = held > 0.0 ? dot(w, d) / held : 1.0;
  // the view z the depth holds there: rows 2 and 3 of the inverse projection, applied to its NDC
  vec4 ndc = vec4(uv * 2.0 - 1.0, depth * 2.0 - 1.0, 1.0);
  mat4 inv = behindProjectionInverse;
  float seen = dot(vec4(inv[0][2], inv[1][2], inv[2][2], inv[3][2]), ndc) / dot(vec4(inv[0][3], inv[1][3], inv[2][3], inv[3][3]), ndc);
  float beyond = seen - z; // > 0: x lies farther from the eye
  return vec4(held > 0.0 ? (depth < 1.0 && beyond > 0.0 ? 1.0 : 0.0) : 0.25, beyond, uv);
}

// Where between ray lengths `before` (in front of what is seen) and `after` (behind it) the ray
// passes what the image shows, halved down to it; (-1, -1) where that is the edge of something
// nearer, not met (the march's comment below says how that is told).
vec2 shoal_windowMetUV(vec3 surface, vec3 bent, vec4 clipStart, vec4 clipAlong, float before, float after) {
  vec4 met = shoal_windowBehind(clipStart + after * clipAlong, surface.z + after * bent.z);
  for (int k = 0; k < SHOAL_WINDOW_REFINE; k++) {
    float mid = 0.5 * (before + after);
    vec4 at = shoal_windowBehind(clipStart + mid * clipAlong, surface.z + mid * bent.z);
    if (at.x > 0.5) {
      after = mid;
      met = at;
    } else {
      before = mid;
    }
  }
  // one texel along the ray's image there
  float nudge = 0.01 * (after + length(surface));
  vec4 onward = clipStart + (after + nudge) * clipAlong;
  vec2 along = onward.w > 0.0 ? onward.xy / onward.w * 0.5 + 0.5 - met.zw : vec2(0.0);
  vec2 inTexels = along / refractionTexel;
  vec2 ahead = refractionTexel * (dot(along, along) > 0.0 ? inTexels / max(abs(inTexels.x), abs(inTexels.y)) : vec2(1.0, 0.0));
  // How far the ray lies behind what the next texel onwards shows (nearest, not interpolated): a
  // ray meeting a surface lies on it, within the surface's own change over a texel; one passing
  // behind the edge of something nearer lies well behind it. Onto nothing (a separate pass holds
  // nothing past the waterline's image, and its oblique projection no depth to compare) is no edge.
  float next = shoal_behindView(met.zw + ahead).z;
  float slope = abs(shoal_behindView(met.zw + 2.0 * ahead).z - next);
  float depth = -(surface.z + after * bent.z);
  float gap = texture2D(behindDepthMap, met.zw + ahead).x >= 1.0 ? 0.0 : depth + next;
  return met.x > 0.5 && met.y < 0.02 * depth && gap < 3.0 * slope + 0.02 * depth ? met.zw : vec2(-1.0);
}

// The colour at a point the march met, over the four texels around that hold something: a
// separate pass clipped at the plane holds nothing past the waterline's image, which a point met
// just above the line lies within half a texel of (bilinear filtering would mix its clear colour in).
vec3 shoal_windowMetColour(vec2 uv) {
  vec2 cell = uv / refractionTexel - 0.5;
  vec2 f = fract(cell);
  vec2 c0 = (floor(cell) + 0.5) * refractionTexel;
  vec4 held = vec4(0.0);
  for (int k = 0; k < 4; k++) {
    vec2 corner = vec2(float(k == 1 || k == 3), float(k >= 2));
    vec2 at = c0 + corner * refractionTexel;
    vec2 along = mix(1.0 - f, f, corner);
    if (texture2D(behindDepthMap, at).x <= 0.9999999) held += along.x * along.y * vec4(shoal_refractionColor(at), 1.0);
  }
  return held.w > 0.0 ? held.rgb / held.w : shoal_refractionColor(uv);
}

// From below, where the ray leaving through Snell's window meets what stands above the water: the
// ray from the surface (`surface`, view space) along `bent` (unit, view space) in geometric
// steps, from a thousandth of the eye's distance (a bank at the waterline is met that near) to
// `reach`, against the depth beyond the surface; from each step that goes behind what is seen
// there, halved back to where it passes it. A ray passing behind the edge of something nearer (a
// silhouette in the image) is not met there: it lies behind what the next texel along its image
// shows by more than three times that thing's change over a texel (its own slope) and 2% of the
// depth. The march goes on past it. (Not told apart: a ray whose image runs along such an edge;
// one behind something under about three texels across, whose next texels show what lies beyond;
// a surface seen within a few degrees of edge-on, which changes faster than that.)
// With a separate pass (clipped at the plane: it holds nothing of what lies below the water), a
// step that sees nothing where the one before it lay in front of something may have jumped a
// short stretch behind it: a ray near the line rises into the bank just above it, and a little
// further on it lies behind the bank's part under the water, which the pass does not hold. That
// span is halved for such a stretch. Where there is none, and the ray went into nothing within 2%
// of its depth in front of a surface that reaches the plane there (within 2% of the depth too: a
// bank at the line, not a deck or a branch with sky below it), that is taken as met: at the line
// the stretch is too short for any step. `up`: the plane's normal, in view space.
// (x, y): its image point; z: 1 met, 0.875 met at the line (within four texels' height of the
// plane, a heuristic measured along the view's y; or taken as met just in front of a surface at
// the plane, as above): a separate pass holds nothing just past it, so the caller reads the
// colour there over the texels that hold something; 0.5 not, the ray's far end hidden behind something nearer
// that it did not meet (what it meets, the image does not show, and its direction's image point
// shows that nearer thing: the caller takes the sky along it, a guess); 0 not (the ray left the
// image, or met nothing the image holds: the caller looks its direction up).
vec3 shoal_windowMarchUV(vec3 surface, vec3 bent, vec3 up, float reach) {
  float first = 1e-3 * length(surface);
  float grow = pow(max(reach / first, 1.0), 1.0 / float(SHOAL_WINDOW_STEPS - 1)); // the last step at reach
  // the ray's clip coordinates are linear in its length
  vec4 clipStart = cameraProjection * vec4(surface, 1.0);
  vec4 clipAlong = cameraProjection * vec4(bent, 0.0);
  float before = 0.0;
  bool hidden = false;
  bool inFront = false;
  vec4 previous = vec4(0.0);
  float t = first;
  for (int k = 0; k < SHOAL_WINDOW_STEPS; k++) {
    vec4 at = shoal_windowBehind(clipStart + t * clipAlong, surface.z + t * bent.z);
    if (at.x < 0.0) break;
    bool behind = at.x > 0.5;
    bool stepBehind = behind; // (the halving below may find a stretch behind; this step's own is what hides the next)
    float after = t;
    if (behindClipped > 0.5 && !behind && at.x > 0.1 && inFront) {
      // in front of something, then nothing: halved for a stretch behind it in between
      float lo = before;
      float hi = t;
      vec4 last = previous;
      for (int j = 0; j < SHOAL_WINDOW_REFINE; j++) {
        float mid = 0.5 * (lo + hi);
        vec4 seen = shoal_windowBehind(clipStart + mid * clipAlong, surface.z + mid * bent.z);
        if (seen.x > 0.5) {
          behind = true;
          after = mid;
          break;
        }
        if (seen.x > 0.1) {
          hi = mid;
        } else {
          lo = mid;
          last = seen;
        }
      }
      if (behind) {
        before = lo;
      } else {
        // none: gone into nothing just in front of a surface at the plane, which it met
        vec3 x = surface + lo * bent;
        vec3 seenPoint = x * ((last.y + x.z) / x.z); // on x's sight line, at the depth seen there
        if (-last.y < 0.02 * -x.z && abs(dot(seenPoint - surface, up)) < 0.02 * -x.z) return vec3(last.zw, 0.875);
      }
    }
    if (behind && !hidden) {
      vec2 met = shoal_windowMetUV(surface, bent, clipStart, clipAlong, before, after);
      // met at the line: within four texels' height of the plane (a bank seen nearly edge-on
      // there spans less of the image than its height)
      // (told only where the caller uses it: a separate pass)
      if (met.x >= 0.0) return vec3(met, behindClipped > 0.5 && after * dot(bent, up) < 4.0 * 2.0 * -(surface.z + after * bent.z) * refractionTexel.y / cameraProjection[1][1] ? 0.875 : 1.0);
    }
    inFront = at.x < 0.1;
    previous = at;
    // past the edge of something nearer, the ray stays hidden behind it until its image leaves it
    hidden = stepBehind;
    before = t;
    t *= grow;
  }
  return vec3(0.0, 0.0, hidden ? 0.5 : 0.0);
}
#endif

#ifndef SHOAL_SAMPLES
#define SHOAL_SAMPLES 1
#endif

// The water's colour at noise-space point q, filtered to a footprint of that size (noise cells).
vec3 shoal_waterAt(vec2 q, float footprint, vec2 clock, vec3 planeNormal, vec3 sun, bool below) {
  vec4 ripple = shoal_rippleNormal(q, clock.y, normalStrength * rippleScale, footprint);
  vec3 normal = shoalPlaneFrame * ripple.xyz;
  // towards the eye: from the point to the camera, or for an orthographic camera (three's
  // isOrthographic) its one view direction, the camera's +z axis (row 2 of the view rotation)
  vec3 toEye = isOrthographic ? normalize(vec3(viewMatrix[0][2], viewMatrix[1][2], viewMatrix[2][2])) : normalize(vShoalToEye);
  // A strong bump can tilt the normal away from the viewer (n·v < 0, a facet we could not see):
  // keep it on the viewer's side, nearly edge-on at worst (surface/face-viewer.glsl; the 1e-3
  // margin absorbs float32 rounding, and leaves flat water seen 0.06° above it untouched).
  vec3 facing = shoal_faceViewer(below ? -normal : normal, toEye, 1e-3);

  // Ripples (eqs 7–8) distort both lookups, kept inside their textures; the distortion is the
  // ripples' own, so it fades with them where the pixel cannot resolve them (far away).
  vec2 offset = shoal_rippleOffsetAt(q, clock.y, rippleStrength * shoal_octaveWeight(footprint));
  float margin = max(rippleStrength, 1e-4);

  vec3 reflected;
#ifdef SHOAL_SCREEN_SPACE_REFLECTION
  if (reflectionSource > 1.5) {
    // the flat plane's mirror ray, marched against the opaque pass's depth (water/screen-space-
    // reflection.glsl); where it finds nothing on screen, the sky
    vec3 found = shoal_screenSpaceReflection(-vShoalToEye, reflect(-toEye, planeNormal), mat3(viewMatrix), cameraProjection, screenDepthMap,
                                             vec2(2.0, -1.0), 1.0, screenRayReach, 0.05);
    vec3 sky = shoal_waterSky(shoal_waterReflectedRay(facing, toEye, planeNormal, below));
    reflected = sky;
    if (found.z > 0.0) {
      vec3 seen = shoal_sampleEdgeSafe(screenColorMap, found.xy, offset, screenTexel, margin).rgb;
      if (reflectionSource > 2.5) seen = shoal_srgbToLinear(seen);
      if (copyToneMapped > 0.5) seen = shoal_inverseToneMapping(seen);
      reflected = mix(sky, seen, found.z);
    }
  } else
#endif
  if (reflectionSource > 0.5) {
#ifdef SHOAL_TRACED_LOOKUPS
    if (reflectionDepthBound > 0.5 && !below) {
      vec3 onward = shoal_waterReflectedRay(facing, toEye, planeNormal, below);
      vec3 found = shoal_tracedReflectionUV(eyeOffset - vShoalToEye, onward);
      // what the ray meets outside the mirror's view is not in it: the sky along the ray there
      reflected = shoal_waterSky(onward);
      if (found.z > 0.5) {
        // blurred by the ripples the pixel cannot resolve (water/lookup-spread.glsl), by how far
        // what the ray meets lies from the surface (the mirror's depth there; nothing: far away)
        float reach = shoal_reflectionReach(found.xy, eyeOffset - vShoalToEye);
        vec2 spread = shoal_lookupSpread(ripple.w, abs(dot(toEye, planeNormal)), vec2(cameraProjection[0][0], cameraProjection[1][1]),
                                         reach, isOrthographic ? -1.0 : length(vShoalToEye));
        reflected = shoal_sampleSpread(reflectionMap, found.xy, vec2(0.0), spread, reflectionTexel, margin).rgb;
      }
      // Where the mirror shows sky along the ray, the mirrored eye may not see what the ray meets
      // (a tilted facet's low ray to a bank whose face the eye below the water sees from behind):
      // the camera itself may, in the opaque pass's image. The ray is marched against its depth
      // there (water/screen-space-reflection.glsl) and takes what it finds.
      if (behindIsOpaque > 0.5 && (found.z < 0.5 || texture2D(reflectionDepthMap, found.xy).x >= 1.0)) {
        vec3 hit = shoal_screenSpaceReflection(-vShoalToEye, onward, mat3(viewMatrix), cameraProjection, behindDepthMap, vec2(2.0, -1.0), 1.0, tracedRayReach, 0.05);
        if (hit.z > 0.0) {
          reflected = mix(reflected, shoal_refractionColor(hit.xy), hit.z);
        }
      }
    } else
#endif
    {
      vec2 mirrorUV = shoal_edgeSafeUV(shoal_projectiveUV(vShoalReflectionClip), offset, reflectionTexel, margin);
      reflected = texture2D(reflectionMap, mirrorUV).rgb;
#ifdef SHOAL_ABSORPTION
      // From below the mirror shows the water's side of the plane: what it shows reaches the
      // surface through the water too, over its own distance (its depth); where it shows
      // nothing, the ray runs on through deep water for ever, and the water's colour is all that
      // is seen (as the float64 reference traces it).
      if (below && reflectionDepthBound > 0.5) {
        float reach = shoal_reflectionReach(mirrorUV, eyeOffset - vShoalToEye);
        reflected = reach < 0.0 ? waterColor : shoal_waterAbsorbed(reflected, waterColor, shoal_waterTransmittance(absorption, reach, 0.0));
      }
#endif
    }
  } else {
#ifdef SHOAL_ABSORPTION
    // no mirror drawn from below: nothing stands on the water's side of the plane, so every
    // reflected ray runs on through deep water (as the drawn mirror shows where it holds nothing)
    reflected = below ? waterColor : shoal_waterSky(shoal_waterReflectedRay(facing, toEye, planeNormal, below));
#else
    reflected = shoal_waterSky(shoal_waterReflectedRay(facing, toEye, planeNormal, below));
#endif
  }

  // Nothing rendered beyond the surface: from above that is deep water (nothing transmitted);
  // from below, the sky seen along the refracted ray (past the critical angle refract() gives 0,
  // but the reflectance is 1 there).
  vec3 leaving = refract(-toEye, facing, ior);
  vec3 behind = below ? shoal_waterSky(leaving) : waterColor;
  float transmittance = below ? 1.0 : 0.0;
#if defined(SHOAL_ABSORPTION) || defined(SHOAL_TRACED_LOOKUPS)
  // this point in view space (the camera at the origin)
  vec3 surfaceView = mat3(viewMatrix) * -vShoalToEye;
#endif
  if (refractionSource > 0.5) {
    vec2 refractionUV = shoal_edgeSafeUV(shoal_projectiveUV(vShoalRefractionClip), offset, refractionTexel, margin);
#ifdef SHOAL_TRACED_LOOKUPS
    // from above (from below, what the refraction shows is the sky's, with no depth)
    if (behindDepthBound > 0.5 && !below)
      refractionUV = shoal_edgeSafeUV(shoal_tracedRefractionUV(surfaceView, mat3(viewMatrix) * refract(-toEye, facing, 1.0 / ior), mat3(viewMatrix) * planeNormal), vec2(0.0), refractionTexel, margin);
#endif
    // From below, Snell's window: the ray leaving the water bends away from the normal, so the
    // image straight behind the surface is not what it meets; its direction is looked up instead
    // (water/direction-uv.glsl), and the sky taken along it where the image does not hold it.
    // (Past the critical angle nothing leaves, and the reflectance is 1.)
    vec3 along = below && !isOrthographic ? shoal_directionUV(leaving, mat3(viewMatrix), cameraProjection) : vec3(refractionUV, 1.0);
    bool marched = false;
#ifdef SHOAL_TRACED_LOOKUPS
    // From below, with the depth of what stands above the water (the opaque pass's, or the
    // separate refraction's): the window's bent ray marched to it, since what is near (a bank at
    // the waterline) is off by its parallax in the direction alone; where the march meets nothing,
    // the direction, as above (exact for the sky).
    if (below && !isOrthographic && behindDepthBound > 0.5 && dot(leaving, leaving) > 0.0 && waterOpacity < 1.0) {
      vec3 met = shoal_windowMarchUV(surfaceView, normalize(mat3(viewMatrix) * leaving), mat3(viewMatrix) * planeNormal, tracedRayReach);
      marched = met.z > 0.75;
      if (marched) along = met;
      else if (met.z > 0.25) along.z = 0.0; // the sky along it, below
    }
#endif
#ifdef SHOAL_TRACED_LOOKUPS
    behind = marched && behindClipped > 0.5 && along.z < 0.95 ? shoal_windowMetColour(along.xy) : shoal_refractionColor(along.xy);
#else
    behind = shoal_refractionColor(along.xy);
#endif
    if (along.z < 0.5 && dot(leaving, leaving) > 0.0) behind = shoal_waterSky(leaving);
    transmittance = 1.0 - waterOpacity;
#ifdef SHOAL_ABSORPTION
    if (!below && behindDepthBound > 0.5) {
      // the light's path in water: from the point the refraction shows (its depth, through the
      // projection that drew it) to this point of the surface
      // (from above `behind` is the lookup at refractionUV)
      vec3 behindView = shoal_filteredBehindView(refractionUV, refractionTexel, behind);
      // what lies nearer than the surface (a ripple's lookup landing on an object in front): no water between
      float path = length(behindView) < length(surfaceView) ? 0.0 : distance(surfaceView, behindView);
      behind = shoal_waterAbsorbed(behind, waterColor, shoal_waterTransmittance(absorption, path, waterOpacity));
      transmittance = 1.0;
    }
#endif
  }

  vec3 shaded = shoal_waterShade(facing, toEye, planeNormal, below, ior, shoal_exactFresnel, reflected, behind, transmittance,
                                 waterColor, sun, sunColor, specularStrength, shininess, ripple.w);
#ifdef SHOAL_ABSORPTION
  // from below, all the surface shows reaches the eye through the water between them
  if (below) shaded = shoal_waterAbsorbed(shaded, waterColor, shoal_waterTransmittance(absorption, isOrthographic ? -surfaceView.z : length(surfaceView), 0.0));
#endif
  return shaded;
}

void main() {
  #include <clipping_planes_fragment>
  #include <logdepthbuf_fragment>

  vec3 planeNormal = shoalPlaneFrame[1];
  vec3 sun = normalize(sunDirection); // the shared environment's, as the user set it
  bool below = dot(eyeOffset, planeNormal) < 0.0;

  // Noise-space position of this point now: eqs 7–8 move along z at rippleSpeed; the clock keeps
  // that bounded and periodic (water/ripple-clock.glsl).
  vec2 clock = shoal_rippleClock(time, rippleSpeed, ripplePeriod);
  vec2 q = vShoalGround * rippleScale + vec2(clock.x, 0.0);
  // filtered to the pixel: .w is the slope variance of the octaves it cannot resolve
  float footprint = length(fwidth(vShoalGround)) * rippleScale;
#if SHOAL_SAMPLES > 1
  // k × k points across the pixel's footprint, each filtered to its own share of it
  vec2 across = dFdx(q);
  vec2 up = dFdy(q);
  const float k = float(SHOAL_SAMPLES);
  vec3 shaded = vec3(0.0);
  for (int i = 0; i < SHOAL_SAMPLES; i++) {
    for (int j = 0; j < SHOAL_SAMPLES; j++) {
      vec2 f = (vec2(float(i), float(j)) + 0.5) / k - 0.5;
      shaded += shoal_waterAt(q + f.x * across + f.y * up, footprint / k, clock, planeNormal, sun, below);
    }
  }
  shaded /= k * k;
#else
  vec3 shaded = shoal_waterAt(q, footprint, clock, planeNormal, sun, below);
#endif
#ifdef SHOAL_SHORELINE
  // The soft shoreline: where the bed this pixel sees through the surface (straight behind it, in
  // the refraction's depth) lies less than shorelineWidth below the surface, the water fades into
  // that bed seen without it, so at the shore, where the depth reaches 0, it is what the land
  // beside it continues (from below, the line stays hard). Far away, where that width is less
  // than a few pixels, the fade spans SHOAL_SHORE_FADE_PIXELS pixels' change of depth instead, so
  // no distance leaves a hard line (the change capped at the pixel's own size on the surface, a 45° bank: a steep silhouette under deep water
  // widens nothing).
  if (!below && behindDepthBound > 0.5 && refractionSource > 0.5) {
    vec2 straight = shoal_projectiveUV(vShoalRefractionClip);
    vec3 surfaceView = mat3(viewMatrix) * -vShoalToEye;
    vec3 up = mat3(viewMatrix) * planeNormal;
    vec3 bare = shoal_refractionColor(straight);
    float depth = texture2D(behindDepthMap, straight).x >= 1.0 ? 1e20 : dot(surfaceView - shoal_behindView(straight), up);
    // the fade's widest band (below, where the depth's own change is not yet known)
    float band = max(shorelineWidth, SHOAL_SHORE_FADE_PIXELS * length(fwidth(vShoalGround)));
    if (behindGathers > 0.5) {
      vec3 depths = shoal_shoreDepths(straight, refractionTexel, surfaceView, up, bare);
      // a texel that holds nothing is the land beside the shore where a bed beside it lies within
      // the fade's widest band and, where the pixels around see beds too, within a texel and a
      // half's change of depth of the surface (the bank reaching 0 there)
      vec2 texelsPerPixel = fwidth(straight) / refractionTexel;
      float perTexel = fwidth(depths.x) / max(max(texelsPerPixel.x, texelsPerPixel.y), 1e-6);
      bool land = depths.z < min(1.5 * perTexel, band);
      depth = land ? depths.y : depths.x;
    } else if (behindClipped > 0.5 && depth > 1e19) {
      vec3 beside;
      if (shoal_landBeside(straight, refractionTexel, surfaceView, up, band, beside)) {
        depth = 0.0;
        bare = beside;
      }
    }
    float perPixel = min(fwidth(depth), length(fwidth(vShoalGround)));
    float fade = smoothstep(0.0, max(shorelineWidth, SHOAL_SHORE_FADE_PIXELS * perPixel), depth);
    shaded = mix(bare, shaded, fade);
    // foam in patches across the band (water/shore-foam.glsl), a white surface lit by the sun and the sky
    if (shoreFoam > 0.0) {
      vec3 foamLit = 0.85 * (sunColor * max(dot(planeNormal, sun), 0.0) + 0.5 * shoal_waterSky(planeNormal));
      shaded = mix(shaded, foamLit, shoal_shoreFoam(q, clock.y, 1.0 - fade, footprint, shoreFoam));
    }
  }
#endif
  gl_FragColor = vec4(shaded, 1.0);
  #include <tonemapping_fragment>
  #include <colorspace_fragment>
  #include <fog_fragment>
}
