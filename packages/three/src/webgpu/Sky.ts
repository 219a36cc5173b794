// Sky for WebGPURenderer: the WebGL Sky's options, errors and environment, drawn with the
// generated shoal_skyColor (the function the water uses for reflected sky).
import { BackSide, BoxGeometry, Mesh, MeshBasicNodeMaterial } from 'three/webgpu';
import { cameraProjectionMatrix, cameraViewMatrix, mat3, normalize, positionLocal, uniform, vec4 } from 'three/tsl';
import { checkKnownKeys, checkOptionsObject } from '../options.js';
import { SKY_DEFAULTS, type SkyOptions } from '../Sky.js';
import { environmentFrom, type WaterEnvironment } from '../WaterEnvironment.js';
import { shoalNodes } from './nodes.generated.js';

const OWNER = 'Sky';
type NodeValue = any;

/** An analytic sky drawn behind everything (see the WebGL Sky); pass `sky.environment` to the WaterSystem and terrain. */
export class Sky extends Mesh<BoxGeometry, MeshBasicNodeMaterial> {
  readonly environment: WaterEnvironment;

  constructor(options: SkyOptions = {}) {
    const given = checkOptionsObject(OWNER, options);
    checkKnownKeys(OWNER, given, [...Object.keys(SKY_DEFAULTS), 'environment']);
    const environment = environmentFrom(OWNER, given, { sunDirection: 'sunDirection', sunColor: 'sunColor', skyHorizon: 'horizon', skyZenith: 'zenith' });
    const material = new MeshBasicNodeMaterial({ side: BackSide, depthWrite: false });
    material.name = 'ShoalSkyNodeMaterial';
    // a unit box around the camera at the far plane (z = w): it never occludes anything and no
    // near or far plane (an oblique one included) cuts it
    material.vertexNode = (cameraProjectionMatrix as NodeValue).mul(vec4(mat3(cameraViewMatrix).mul(positionLocal), 1)).xyww;
    material.colorNode = (shoalNodes.shoal_skyColor as (...a: unknown[]) => NodeValue)(normalize(positionLocal), normalize(uniform(environment.sunDirection)), uniform(environment.skyHorizon), uniform(environment.skyZenith), uniform(environment.sunColor));
    material.fog = false;
    // the values it draws with, where a scene's signature ('onChange') reads a material's uniforms
    (material as unknown as { uniforms: Record<string, { value: unknown }> }).uniforms = { sunDirection: { value: environment.sunDirection }, sunColor: { value: environment.sunColor }, skyHorizon: { value: environment.skyHorizon }, skyZenith: { value: environment.skyZenith } };
    super(new BoxGeometry(2, 2, 2), material);
    this.name = 'ShoalSky';
    this.environment = environment;
    environment.sky = this;
    this.frustumCulled = false;
    this.renderOrder = -1e6;
  }

  override dispose(): void {
    if (this.environment.sky === this) this.environment.sky = null;
    this.geometry.dispose();
    this.material.dispose();
    this.removeFromParent();
  }
}
