// WaterSystem surface: the paper's plane of two triangles; all detail is in the fragment shader.
// Positions stay small for float32 wherever the water is: ripples use the position in the plane's
// own frame plus an origin the CPU reduces modulo the noise's period, and the view vector is taken
// relative to the camera (the CPU forms camera − surface origin in double precision).
#include <common>
#include <logdepthbuf_pars_vertex>
#include <clipping_planes_pars_vertex>
#include <fog_pars_vertex>

uniform mat4 shoalReflectionMatrix; // mirror camera's projection × view × this model: local → its clip space
uniform mat3 shoalPlaneFrame;       // the plane's world axes, orthonormal: (along x, normal, along z)
uniform vec2 rippleOrigin;          // the surface origin in the plane's (x, z), modulo the ripples' period
uniform vec3 eyeOffset;             // camera position − surface origin (world units)

varying vec2 vShoalGround;
varying vec3 vShoalToEye;
varying vec4 vShoalReflectionClip;
varying vec4 vShoalRefractionClip;

void main() {
  vec3 offset = mat3(modelMatrix) * position;
  // in world units along the plane's axes, so a scaled plane keeps the ripples' size
  vShoalGround = vec2(dot(offset, shoalPlaneFrame[0]), dot(offset, shoalPlaneFrame[2])) + rippleOrigin;
  vShoalToEye = eyeOffset - offset;
  vShoalReflectionClip = shoalReflectionMatrix * vec4(position, 1.0);
  vec4 mvPosition = modelViewMatrix * vec4(position, 1.0);
  gl_Position = projectionMatrix * mvPosition;
  vShoalRefractionClip = gl_Position;
  #include <logdepthbuf_vertex>
  #include <clipping_planes_vertex>
  #include <fog_vertex>
}
