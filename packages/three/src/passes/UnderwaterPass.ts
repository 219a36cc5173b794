import { BufferGeometry, Color, Float32BufferAttribute, Matrix4, Mesh, NoBlending, Plane, ShaderMaterial, Vector3, Vector4, type Camera, type Texture, type ToneMapping } from 'three';
import { glsl } from '../glsl.generated.js';
import { resolveShoalIncludes } from '../shaderSource.js';

const _plane = new Plane();

/** What the pass absorbs with: the water's absorption and scattered colour, and the copy's encoding. */
export interface UnderwaterInputs {
  color: Texture;
  depth: Texture;
  absorption: Vector3;
  waterColor: Color;
  /** The copy holds sRGB-encoded colours (a copy of the canvas). */
  encoded: boolean;
  /** The copy holds colours tone-mapped by this curve of three's (a tone-mapped canvas), or null. */
  toneMapping: ToneMapping | null;
}

/**
 * The eye under the water sees what it meets directly through the water too: after the opaque
 * objects and before the surface, this pass draws the opaque pass's copy back over the view, each
 * pixel absorbed along the part of its line of sight below the plane (glsl/underwater.frag.glsl).
 * The surface, drawn next, covers the pixels whose sight crosses it (it absorbs its own colour
 * over the eye's distance). The pass is one triangle over the view, `mesh`, which the water adds
 * to the scene to be drawn in the frame's own order, target and viewport (no render of its own:
 * no clear, no shadow update), with no depth test or write; it draws nothing until prepared for
 * the frame. Transparent objects, which three draws after the water, are not absorbed.
 */
export class UnderwaterPass {
  readonly mesh: Mesh;
  private readonly geometry = new BufferGeometry();
  private readonly material: ShaderMaterial;
  private readonly uniforms = {
    colorMap: { value: null as Texture | null },
    depthMap: { value: null as Texture | null },
    projectionInverse: { value: new Matrix4() },
    planeView: { value: new Vector4() },
    absorption: { value: new Vector3() },
    waterColor: { value: new Color() },
    copyEncoded: { value: 0 },
    copyToneMapped: { value: 0 },
  };

  constructor() {
    // one triangle covering clip space's square (corners beyond it are clipped)
    this.geometry.setAttribute('position', new Float32BufferAttribute([-1, -1, 0, 3, -1, 0, -1, 3, 0], 3));
    this.material = new ShaderMaterial({
      name: 'ShoalUnderwaterMaterial',
      uniforms: this.uniforms,
      vertexShader: glsl['underwater.vert.glsl'],
      fragmentShader: resolveShoalIncludes(glsl['underwater.frag.glsl']),
      depthTest: false,
      depthWrite: false,
      blending: NoBlending,
    });
    this.geometry.setDrawRange(0, 0);
    this.mesh = new Mesh(this.geometry, this.material);
    this.mesh.frustumCulled = false;
    this.mesh.name = 'ShoalWater.underwater';
  }

  /** The next draw of the mesh absorbs with these; `plane` is the water's, in world space (the water below it). */
  prepare(camera: Camera, plane: Plane, inputs: UnderwaterInputs): void {
    const uniforms = this.uniforms;
    uniforms.colorMap.value = inputs.color;
    uniforms.depthMap.value = inputs.depth;
    uniforms.absorption.value.copy(inputs.absorption);
    uniforms.waterColor.value.copy(inputs.waterColor);
    uniforms.copyEncoded.value = inputs.encoded ? 1 : 0;
    uniforms.copyToneMapped.value = inputs.toneMapping === null ? 0 : 1;
    const curve = inputs.toneMapping ?? 0;
    if ((this.material.defines.SHOAL_INVERSE_TONE_MAPPING ?? 0) !== curve) {
      if (curve === 0) delete this.material.defines.SHOAL_INVERSE_TONE_MAPPING;
      else this.material.defines.SHOAL_INVERSE_TONE_MAPPING = curve;
      this.material.needsUpdate = true;
    }
    // (inverted here: an app may write projectionMatrix without its inverse)
    uniforms.projectionInverse.value.copy(camera.projectionMatrix).invert();
    // the plane in the camera's space, formed in double precision (far from the origin too)
    _plane.copy(plane).applyMatrix4(camera.matrixWorldInverse);
    uniforms.planeView.value.set(_plane.normal.x, _plane.normal.y, _plane.normal.z, _plane.constant);
    this.geometry.setDrawRange(0, 3);
  }

  /** The next draw of the mesh draws nothing (and holds no reference to a frame's textures). */
  skip(): void {
    this.geometry.setDrawRange(0, 0);
    this.uniforms.colorMap.value = this.uniforms.depthMap.value = null;
  }

  dispose(): void {
    this.geometry.dispose();
    this.material.dispose();
  }
}
