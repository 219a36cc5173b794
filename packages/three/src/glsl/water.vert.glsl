// WaterSystem surface: the paper's plane of two triangles; all detail is in the fragment shader.
#include <common>
#include <logdepthbuf_pars_vertex>
#include <clipping_planes_pars_vertex>

uniform mat4 shoalReflectionMatrix; // mirror camera's projection × view: world → its clip space

varying vec3 vShoalWorld;
varying vec4 vShoalReflectionClip;
varying vec4 vShoalRefractionClip;

void main() {
  vec4 world = modelMatrix * vec4(position, 1.0);
  vShoalWorld = world.xyz;
  vShoalReflectionClip = shoalReflectionMatrix * world;
  vec4 mvPosition = viewMatrix * world;
  gl_Position = projectionMatrix * mvPosition;
  vShoalRefractionClip = gl_Position;
  #include <logdepthbuf_vertex>
  #include <clipping_planes_vertex>
}
