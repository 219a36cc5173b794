// Terrain colour: grass/mud/sand by height and noise (section 7), a fine bump from the noise
// gradient (eqs 10–13), Phong-lit by the sun (eqs 14–15), in the shadows of three's lights. Lit in
// view space, where every vector is small.
#include <common>
#include <logdepthbuf_pars_fragment>
#include <clipping_planes_pars_fragment>
#include <fog_pars_fragment>
// three's shadows (receiveShadow): the lights' shadow maps and getShadowMask(), as its ShadowMaterial has them
#include <packing>
#include <bsdfs>
#include <lights_pars_begin>
#include <shadowmap_pars_fragment>
#include <shadowmask_pars_fragment>
#include <shoal_noise>
#include <shoal_surface>
#include <shoal_terrain>
#include <shoal_lighting>
#ifdef SHOAL_CAUSTICS
// the water's ripple clock, and the caustics (only when the terrain has them)
#include <shoal_water>
#include <shoal_caustics>
#endif

uniform float seed;
uniform float shoreHeight;
uniform float shoreBlend;
uniform float colorNoiseScale;
uniform float detailStrength;
uniform vec3 grassColor;
uniform vec3 mudColor;
uniform vec3 sandColor;
uniform vec3 sunDirection;
uniform vec3 sunColor;
uniform vec3 ambientColor;

varying vec3 vShoalLocal;
varying float vShoalHeight;
varying vec3 vShoalViewPosition;
varying vec3 vShoalViewNormal;
varying vec3 vShoalViewAxisX;
varying vec3 vShoalViewAxisZ;

#ifdef SHOAL_CAUSTICS
// The water's ripples, followed each frame (Terrain.setCaustics): its plane's frame (along x,
// normal, along z) and origin, its square (world offsets to its own coordinates, and half its
// side), its clock and its ripples' parameters.
uniform mat3 causticsPlaneFrame;
uniform mat3 causticsToSurface;
uniform float causticsHalfSize;
uniform vec2 causticsRippleOrigin;
uniform float causticsTime;
uniform float causticsRippleScale;
uniform float causticsRippleSpeed;
uniform float causticsRipplePeriod;
uniform float causticsNormalStrength;
uniform float causticsIor;
uniform float causticsStrength;
varying vec3 vShoalFromWater;

// The sun's light here, under flat water 1: focused by the ripples above (caustics/caustics.glsl),
// faded towards even light by causticsStrength; 1 above the plane and outside the water's square.
float shoal_terrainCaustics(vec3 sunWorld) {
  float depth = -dot(vShoalFromWater, causticsPlaneFrame[1]);
  vec3 onSurface = causticsToSurface * vShoalFromWater;
  if (depth <= 0.0 || max(abs(onSurface.x), abs(onSurface.z)) > causticsHalfSize) return 1.0;
  vec2 ground = vec2(dot(vShoalFromWater, causticsPlaneFrame[0]), dot(vShoalFromWater, causticsPlaneFrame[2])) + causticsRippleOrigin;
  vec2 clock = shoal_rippleClock(causticsTime, causticsRippleSpeed, causticsRipplePeriod);
  vec2 q = ground * causticsRippleScale + vec2(clock.x, 0.0);
  vec3 sun = vec3(dot(sunWorld, causticsPlaneFrame[0]), dot(sunWorld, causticsPlaneFrame[1]), dot(sunWorld, causticsPlaneFrame[2]));
  float light = shoal_caustics(q, clock.y, causticsNormalStrength * causticsRippleScale, length(fwidth(ground)) * causticsRippleScale,
                               depth * causticsRippleScale, sun, causticsIor);
  return mix(1.0, light, causticsStrength);
}
#endif

void main() {
  #include <clipping_planes_fragment>
  #include <logdepthbuf_fragment>
  vec4 detail = shoal_fbmGrad(vec3(vShoalLocal.xz * colorNoiseScale, seed), 2.0, 0.5);
  // fbm spans ±1.75 with 3 octaves; scaled so sand (noise > 0.35) forms occasional patches
  vec3 albedo = shoal_terrainColor(vShoalHeight, shoreHeight, shoreBlend, 0.45 * detail.x, grassColor, mudColor, sandColor);
  // a bump of height detailStrength · fbm: g = −∇h (∇ in the terrain's units by the chain rule), in view space
  vec2 gradient = detailStrength * colorNoiseScale * detail.yz;
  vec3 viewGradient = gradient.x * vShoalViewAxisX + gradient.y * vShoalViewAxisZ;
  vec3 normal = shoal_perturbNormal(vShoalViewNormal, -viewGradient);
  // an orthographic camera (three's isOrthographic) looks along its −z everywhere
  vec3 toEye = isOrthographic ? vec3(0.0, 0.0, 1.0) : normalize(-vShoalViewPosition);
  vec3 sun = normalize((viewMatrix * vec4(sunDirection, 0.0)).xyz);
  // the sun's light where no shadow-casting light of the scene is blocked (1 without shadows)
  vec3 direct = sunColor * getShadowMask();
#ifdef SHOAL_CAUSTICS
  direct *= shoal_terrainCaustics(normalize(sunDirection));
#endif
  vec3 lit = shoal_phong(normal, sun, toEye, albedo, albedo, vec3(0.03), 24.0, ambientColor, direct, direct);
  gl_FragColor = vec4(lit, 1.0);
  #include <tonemapping_fragment>
  #include <colorspace_fragment>
  #include <fog_fragment>
}
