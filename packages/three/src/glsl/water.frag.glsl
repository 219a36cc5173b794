// WaterSystem surface shading (Novén 2017): ripple offsets of the projective lookups (eqs 7–8)
// through the edge-safe helper, normals from the noise gradient (eqs 10–13), Fresnel exact
// (eqs 2–4) or Schlick (eqs 5–6, corrected from below) by define, Phong sun light (eqs 14–15).
#include <common>
#include <logdepthbuf_pars_fragment>
#include <clipping_planes_pars_fragment>
#include <shoal_noise>
#include <shoal_surface>
#include <shoal_optics>
#include <shoal_lighting>
#include <shoal_water>

uniform sampler2D reflectionMap;
uniform sampler2D refractionMap;
uniform vec2 reflectionTexel;
uniform vec2 refractionTexel;
// 0: analytic sky, 1: the reflection target
uniform float reflectionSource;
// 0: deep water colour only, 1: the refraction target, 2: the refraction target, sRGB-encoded
uniform float refractionSource;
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
// 0: gradient sky with sun (shoal_skyColor), 1: flat skyHorizon (a plain background colour)
uniform float skyFlat;

varying vec2 vShoalGround;
varying vec3 vShoalToEye;
varying vec4 vShoalReflectionClip;
varying vec4 vShoalRefractionClip;

vec3 shoal_waterSky(vec3 dir) {
  return skyFlat > 0.5 ? skyHorizon : shoal_skyColor(dir, sunDirection, skyHorizon, skyZenith, sunColor);
}

vec3 shoal_srgbToLinear(vec3 c) {
  return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), step(0.04045, c));
}

void main() {
  #include <clipping_planes_fragment>
  #include <logdepthbuf_fragment>

  vec2 ground = vShoalGround;
  bool below = eyeOffset.y < 0.0;

  // Normal: the surface y = h, h = normalStrength · fbm(ground · scale, t); its normal is
  // (−∇h, 1) — eq 12 adds g⊥, so pass g = −∇h (∇ in world units: chain rule gives · scale).
  // Noise-space position of this point now: eqs 7–8 move along z at rippleSpeed; the clock keeps
  // that bounded and periodic (water/ripple-clock.glsl).
  vec2 clock = shoal_rippleClock(time, rippleSpeed, ripplePeriod);
  vec2 q = ground * rippleScale + vec2(clock.x, 0.0);
  vec4 ripple = shoal_fbmGrad(vec3(q, clock.y), 2.0, 0.5);
  // Ripples finer than a pixel alias into sparkling glints: fade the bump as the pixel footprint
  // (in ripple periods; the finest octave is 2^(octaves−1) times finer) grows past ~1/4.
  float footprint = length(fwidth(ground)) * rippleScale * exp2(float(SHOAL_FBM_OCTAVES - 1));
  float antialias = 1.0 / (1.0 + 16.0 * footprint * footprint);
  vec3 gradient = antialias * normalStrength * rippleScale * vec3(ripple.y, 0.0, ripple.z);
  vec3 normal = shoal_perturbNormal(vec3(0.0, 1.0, 0.0), -gradient);
  vec3 toEye = normalize(vShoalToEye);
  // A strong bump can tilt the normal away from the viewer (n·v < 0, a facet we could not see):
  // keep it on the viewer's side, nearly edge-on at worst (surface/face-viewer.glsl; the 1e-3
  // margin absorbs float32 rounding, and leaves flat water seen 0.06° above it untouched).
  vec3 facing = shoal_faceViewer(below ? -normal : normal, toEye, 1e-3);
  float cosTheta = abs(dot(facing, toEye));
  float n1 = below ? ior : 1.0;
  float n2 = below ? 1.0 : ior;
#ifdef SHOAL_FRESNEL_EXACT
  float reflectance = shoal_fresnelExact(cosTheta, n1, n2);
#else
  float reflectance = shoal_fresnelSchlick(cosTheta, n1, n2);
#endif

  // Ripples (eqs 7–8) distort both lookups, kept inside their textures.
  vec2 offset = shoal_rippleOffsetAt(q, clock.y, rippleStrength);
  float margin = max(rippleStrength, 1e-4);

  vec3 reflected;
  if (reflectionSource > 0.5) {
    reflected = shoal_sampleEdgeSafe(reflectionMap, shoal_projectiveUV(vShoalReflectionClip), offset, reflectionTexel, margin).rgb;
  } else {
    reflected = shoal_waterSky(reflect(-toEye, facing));
  }

  // Nothing rendered beyond the surface: from above that is deep water; from below, the sky,
  // seen along the refracted ray (past the critical angle refract() gives 0, but R is 1 there).
  vec3 refracted = below ? shoal_waterSky(refract(-toEye, facing, n1 / n2)) : waterColor;
  if (refractionSource > 0.5) {
    vec3 seen = shoal_sampleEdgeSafe(refractionMap, shoal_projectiveUV(vShoalRefractionClip), offset, refractionTexel, margin).rgb;
    if (refractionSource > 1.5) seen = shoal_srgbToLinear(seen);
    refracted = mix(seen, waterColor, waterOpacity);
  }

  // Sun glints (eqs 14–15): specular only, the water's diffuse look comes from the refraction.
  vec3 glint = below ? vec3(0.0) : shoal_phong(facing, sunDirection, toEye, vec3(0.0), vec3(0.0), vec3(specularStrength), shininess, vec3(0.0), vec3(0.0), sunColor);

  gl_FragColor = vec4(mix(refracted, reflected, reflectance) + glint, 1.0);
  #include <tonemapping_fragment>
  #include <colorspace_fragment>
}
