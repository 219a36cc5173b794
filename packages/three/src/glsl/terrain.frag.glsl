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
  vec3 lit = shoal_phong(normal, sun, toEye, albedo, albedo, vec3(0.03), 24.0, ambientColor, direct, direct);
  gl_FragColor = vec4(lit, 1.0);
  #include <tonemapping_fragment>
  #include <colorspace_fragment>
  #include <fog_fragment>
}
