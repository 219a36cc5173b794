import { BufferGeometry, Color, Float32BufferAttribute, Matrix4, Mesh, NoBlending, Plane, ShaderMaterial, Vector3, Vector4, type Camera, type Scene, type Texture, type ToneMapping, type WebGLRenderer } from 'three';
import { glsl } from '../glsl.generated.js';
import { resolveShoalIncludes } from '../shaderSource.js';

const _plane = new Plane();

/** What the pass absorbs with: the water's absorption and scattered colour, and the copy's encoding. */
export interface UnderwaterInputs {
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
 * over the eye's distance). `mesh`, which the water adds to the scene, is drawn in the frame's own
 * order, target and viewport and draws nothing itself; from its onBeforeRender the pass draws one
 * triangle over the view (renderBufferDirect: no render of its own, no clear, no shadow update),
 * with no depth test or write. Transparent objects, which three draws after the water, are not
 * absorbed.
 */
export class UnderwaterPass {
  readonly mesh: Mesh;
  private readonly geometry = new BufferGeometry();
  /** What the mesh draws itself: nothing, through a trivial program (the pass's own compiles only when first drawn). */
  private readonly emptyGeometry = new BufferGeometry();
  private readonly placeholder = new ShaderMaterial({ name: 'ShoalUnderwaterPlaceholder', vertexShader: 'void main() { gl_Position = vec4(0.0); }', fragmentShader: 'void main() { gl_FragColor = vec4(0.0); }', colorWrite: false, depthWrite: false, depthTest: false });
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
    this.emptyGeometry.setAttribute('position', this.geometry.getAttribute('position'));
    this.emptyGeometry.setDrawRange(0, 0);
    this.mesh = new Mesh(this.emptyGeometry, this.placeholder);
    this.mesh.frustumCulled = false;
    this.mesh.name = 'ShoalWater.underwater';
  }

  /**
   * Draws the pass now, into the bound target's viewport (called from the mesh's onBeforeRender,
   * in the frame's own render: no render of its own); `plane` is the water's, in world space (the
   * water below it); `color` and `depth`, the copy of the opaque pass.
   */
  draw(renderer: WebGLRenderer, scene: Scene, camera: Camera, plane: Plane, color: Texture, depth: Texture, inputs: UnderwaterInputs): void {
    const uniforms = this.uniforms;
    uniforms.colorMap.value = color;
    uniforms.depthMap.value = depth;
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
    renderer.renderBufferDirect(camera, scene, this.geometry, this.material, this.mesh, null as never);
    // hold no reference to the frame's textures between frames
    uniforms.colorMap.value = uniforms.depthMap.value = null;
  }

  dispose(): void {
    this.geometry.dispose();
    this.emptyGeometry.dispose();
    this.material.dispose();
    this.placeholder.dispose();
  }
}
