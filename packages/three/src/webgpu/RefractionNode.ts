// The 'separate' refraction for WebGPURenderer: what lies beyond the water's plane, drawn from the
// camera into a target of its own, its near plane made oblique at the plane (Lengyel 2005, as
// three's Refractor and the WebGL RefractionPass do; mirrorCamera.ts handles WebGPU's depth range),
// sampled at the fragment's screen position like the opaque pass's image. A texture node (as
// three's ReflectorNode is) whose pass runs before each render that draws the water.
import { DepthTexture, Matrix4, Node, NodeUpdateType, Plane, RenderTarget, TextureNode, Vector2, Vector3, type Camera, type Color, type Material, type NodeBuilder, type NodeFrame, type Object3D, type Renderer, type Scene } from 'three/webgpu';
import { texture, uniform, viewportUV } from 'three/tsl';
import { applyObliqueNearPlane, copyDrawingProperties, obliqueClipFits, waterClipPlane } from '../mirrorCamera.js';
import { SideCull } from '../passes/SideCull.js';
import { waterPasses } from './passDepth.js';
import { drawWaterPass } from './drawWaterPass.js';
import { PerCameraTargets } from './PerCameraTargets.js';
import { viewSize } from './viewSize.js';

const _size = new Vector2();
const _eye = new Vector3();

/** What the pass needs of its water: the plane, the colour of deep water, the sky to hide, the target scale, the clip bias. */
export interface RefractedSurface {
  /** The water's plane in world space, up this frame. */
  readonly plane: Plane;
  readonly waterColor: Color;
  readonly sky: Object3D | null;
  readonly resolutionScale: number;
  readonly clipBias: number;
  /** Whether this render needs the refraction (the water's pass policy: something lies beyond the plane). */
  needed(frame: NodeFrame): boolean;
  /** Whether the shading reads the depth of what the pass draws (the absorption's path, the soft shoreline's depth). */
  readonly needsDepth: boolean;
  /** Objects the pass never leaves out (the water surfaces, the sky). */
  ignores(object: Object3D): boolean;
  /** Hides, until showInPlane(), the other waters in its plane (none shows in its passes). */
  hideInPlane(scene: Scene): void;
  showInPlane(): void;
}

/** Renders the scene beyond the plane into a target per camera (the pass half of RefractionNode; PerCameraTargets). */
class RefractionPassNode extends Node {
  private readonly perCamera = new PerCameraTargets((target) => this.output.released(target));
  private readonly clip = new Plane();
  private readonly cull = new SideCull();
  private readonly ignores = (object: Object3D): boolean => this.surface.ignores(object);

  constructor(private readonly output: RefractionNode, private readonly surface: RefractedSurface) {
    super('void');
    this.updateBeforeType = NodeUpdateType.RENDER;
  }

  override updateBefore(frame: NodeFrame): boolean | undefined {
    // drawn inside a water pass (this one's or another's): with the image it has
    if (waterPasses.inside() || !this.surface.needed(frame)) return undefined;
    const { renderer, scene, camera, material } = frame as unknown as { renderer: Renderer; scene: Scene; camera: Camera; material: Material };
    const plane = this.surface.plane;
    const cameraInFront = plane.distanceToPoint(_eye.setFromMatrixPosition(camera.matrixWorld)) >= 0;
    const view = this.perCamera.copyOf(camera, (frame as unknown as { frameId: number }).frameId);
    view.matrixWorld.copy(camera.matrixWorld);
    view.matrixWorldInverse.copy(camera.matrixWorldInverse);
    view.projectionMatrix.copy(camera.projectionMatrix);
    view.coordinateSystem = camera.coordinateSystem;
    copyDrawingProperties(camera, view);
    // what lies beyond the plane only (an eye on the plane leaves the oblique projection no depth:
    // then what lies wholly on the camera's side is left out here, and the rest drawn whole)
    waterClipPlane(plane, !cameraInFront, this.surface.clipBias, this.clip);
    const oblique = obliqueClipFits(camera, plane);
    if (oblique) applyObliqueNearPlane(view, this.clip);

    viewSize(renderer, this.surface.resolutionScale, _size);
    const target = this.perCamera.makeTarget(camera, _size.x, _size.y, this.surface.needsDepth);
    target.setSize(_size.x, _size.y);

    const background = scene.background;
    const sky = this.surface.sky;
    const skyVisible = sky?.visible ?? false;
    drawWaterPass(renderer, scene, view, target, material, this.surface, () => {
      // from above, nothing beyond the surface is sky: what the pass meets nowhere is deep water
      if (cameraInFront) {
        scene.background = null;
        if (sky) sky.visible = false;
        renderer.setClearColor(this.surface.waterColor, 1);
      }
      if (!oblique) this.cull.hide(scene, plane, !cameraInFront, this.surface.clipBias, this.ignores);
    }, () => {
      this.cull.restore();
      scene.background = background;
      if (sky) sky.visible = skyVisible;
    });
    this.output.value = target.texture;
    this.output.drawnColor.value = target.texture;
    if (target.depthTexture) {
      this.output.drawnDepth.value = target.depthTexture;
      // the projection that drew it (oblique where the plane fit), for the points its depth holds
      (this.output.projectionInverse.value as Matrix4).copy(view.projectionMatrix).invert();
    }
    return undefined;
  }

  override dispose(): void {
    this.perCamera.dispose();
    super.dispose();
  }
}

/** The refraction's image as a texture node, sampled at the position in the view (set `uvNode` to offset it). */
export class RefractionNode extends TextureNode {
  private readonly pass: RefractionPassNode;
  /** What it samples before its first pass has drawn. */
  private readonly placeholder: RenderTarget;
  private readonly placeholderDepth = new DepthTexture(1, 1);
  /**
   * The pass's image and the depth of what it drew (where the surface asks for it: `needsDepth`),
   * as texture nodes whose `sample(uv)` may be taken more than once, and the inverse of the
   * projection that drew them.
   */
  readonly drawnColor: TextureNode;
  readonly drawnDepth: TextureNode;
  readonly projectionInverse: { value: Matrix4 };

  constructor(surface: RefractedSurface) {
    const placeholder = new RenderTarget(1, 1);
    super(placeholder.texture, viewportUV);
    this.placeholder = placeholder;
    this.drawnColor = texture(placeholder.texture) as unknown as TextureNode;
    this.drawnDepth = texture(this.placeholderDepth) as unknown as TextureNode;
    this.projectionInverse = uniform(new Matrix4()) as unknown as { value: Matrix4 };
    this.pass = new RefractionPassNode(this, surface);
  }

  override setup(builder: NodeBuilder) {
    this.pass.build(builder);
    return super.setup(builder);
  }

  /** A pass's target is given up: sample the placeholder if it was this one's image. */
  released(target: RenderTarget): void {
    if (this.value === target.texture) this.value = this.placeholder.texture;
    if (this.drawnColor.value === target.texture) this.drawnColor.value = this.placeholder.texture;
    if (this.drawnDepth.value === target.depthTexture) this.drawnDepth.value = this.placeholderDepth;
  }

  override dispose(): void {
    this.pass.dispose();
    this.placeholderDepth.dispose();
    this.placeholder.dispose();
    super.dispose();
  }
}
