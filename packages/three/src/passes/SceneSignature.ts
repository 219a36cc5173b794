import type { BufferAttribute, BufferGeometry, Camera, InterleavedBufferAttribute, Material, Object3D, Plane, Scene, Texture } from 'three';

type Drawable = Object3D & {
  geometry?: BufferGeometry;
  material?: Material | Material[];
  morphTargetInfluences?: number[];
  count?: number;
  isLight?: boolean;
  isMesh?: boolean;
  isPoints?: boolean;
  isLine?: boolean;
  isSprite?: boolean;
  color?: { r: number; g: number; b: number };
  intensity?: number;
  angle?: number;
  penumbra?: number;
  distance?: number;
  decay?: number;
};
type Rotation = { x: number; y: number; z: number };
type Lit = Scene & { backgroundIntensity?: number; backgroundBlurriness?: number; backgroundRotation?: Rotation; environmentIntensity?: number; environmentRotation?: Rotation };
type UniformValue = { elements?: ArrayLike<number>; x?: number; y?: number; z?: number; w?: number; r?: number; g?: number; b?: number; isTexture?: boolean };

/**
 * Everything a rendered view of a scene depends on that three lets a script change, written as one
 * list of numbers, to tell whether a view needs rendering again ('onChange' reflections): the
 * camera's matrices and layers, the plane; for each visible object its id, world matrix, layers,
 * geometry (id, draw range, attribute versions: instances and morphs included), morph influences,
 * materials (id, version, their numeric, colour, vector and texture parameters, clipping planes,
 * and a ShaderMaterial's uniforms, so an animated uniform counts), shadow flags, lights' colours,
 * intensities, cones and reaches; the background, environment (their intensities and rotations)
 * and fog. Compared exactly, so no change is missed by a hash collision.
 * What it cannot see — a texture whose pixels change without a version bump, a shader reading a
 * uniform object shared from elsewhere, a BatchedMesh's own matrices, a light's shadow settings or
 * a target object outside the scene — is what WaterSystem.invalidate() is for.
 */
export class SceneSignature {
  private values = new Float64Array(1024);
  private previous = new Float64Array(1024);
  private length = 0;
  private previousLength = -1;
  private ignores: ((object: Object3D) => boolean) | null = null;
  private readonly visit = (object: Object3D): void => {
    if (!this.ignores?.(object)) this.addObject(object as Drawable);
  };

  /**
   * Writes the signature of `scene` seen by `camera` across `plane`, leaving out what `ignores`
   * names (the water surfaces: their clock moves every frame, and only moves the lookups); true
   * when it differs from the last one written.
   */
  changed(scene: Scene, camera: Camera, plane: Plane, ignores: ((object: Object3D) => boolean) | null = null): boolean {
    // swap the two buffers (no array made per frame)
    const last = this.values;
    this.values = this.previous;
    this.previous = last;
    const previousLength = this.length;
    this.length = 0;
    this.addArray(camera.matrixWorld.elements);
    this.addArray(camera.projectionMatrix.elements);
    this.add(camera.layers.mask);
    this.add(plane.normal.x); this.add(plane.normal.y); this.add(plane.normal.z); this.add(plane.constant);
    this.addBackground(scene.background as never);
    this.addBackground(scene.environment as never);
    // (r163 has none of these: absent, they count as 0)
    const lit = scene as Lit;
    this.add(lit.backgroundIntensity ?? 0); this.add(lit.backgroundBlurriness ?? 0); this.add(lit.environmentIntensity ?? 0);
    this.addRotation(lit.backgroundRotation);
    this.addRotation(lit.environmentRotation);
    const fog = scene.fog as (Scene['fog'] & { near?: number; far?: number; density?: number }) | null;
    if (fog) { this.add(fog.color.r); this.add(fog.color.g); this.add(fog.color.b); this.add(fog.near ?? fog.density ?? 0); this.add(fog.far ?? 0); }
    this.ignores = ignores;
    try {
      scene.traverseVisible(this.visit);
    } finally {
      this.ignores = null;
    }
    const first = this.previousLength < 0;
    this.previousLength = previousLength;
    if (first || this.length !== previousLength) return true;
    for (let i = 0; i < this.length; i++) if (this.values[i] !== this.previous[i]) return true;
    return false;
  }

  /** Forgets the last signature: the next changed() is true. */
  reset(): void {
    this.previousLength = -1;
    this.length = 0;
  }

  private addObject(object: Drawable): void {
    this.add(object.id); this.add(object.layers.mask); this.add(object.renderOrder);
    this.add(object.castShadow ? 1 : 0); this.add(object.receiveShadow ? 1 : 0);
    this.addArray(object.matrixWorld.elements);
    if (object.isLight) {
      if (object.color) { this.add(object.color.r); this.add(object.color.g); this.add(object.color.b); }
      this.add(object.intensity ?? 0);
      // a spot's cone, a point's or spot's reach
      this.add(object.angle ?? 0); this.add(object.penumbra ?? 0); this.add(object.distance ?? 0); this.add(object.decay ?? 0);
    }
    // geometry and materials only where three draws them (a group may hold a material of its own, as WaterSystem does)
    if (!(object.isMesh || object.isPoints || object.isLine || object.isSprite)) return;
    const geometry = object.geometry;
    if (geometry) {
      this.add(geometry.id); this.add(geometry.drawRange.start); this.add(geometry.drawRange.count); this.add(object.count ?? -1);
      // an interleaved attribute's version is its buffer's
      for (const name in geometry.attributes) this.addAttribute(geometry.attributes[name]!);
      const morphs = geometry.morphAttributes as Record<string, Array<BufferAttribute | InterleavedBufferAttribute>>;
      for (const name in morphs) for (const attribute of morphs[name]!) this.addAttribute(attribute);
      if (geometry.index) this.add(geometry.index.version);
      // instanced attributes live on the mesh
      const instanced = object as Drawable & { instanceMatrix?: { version: number }; instanceColor?: { version: number } | null };
      if (instanced.instanceMatrix) { this.add(instanced.instanceMatrix.version); this.add(instanced.instanceColor?.version ?? -1); }
    }
    if (object.morphTargetInfluences) this.addArray(object.morphTargetInfluences);
    const material = object.material;
    if (Array.isArray(material)) for (const m of material) this.addMaterial(m);
    else if (material) this.addMaterial(material);
  }

  private addMaterial(material: Material): void {
    this.add(material.id); this.add(material.version);
    // a built-in material's parameters are its own properties (color, roughness, map, …); a
    // change of one does not bump its version
    const properties = material as unknown as Record<string, unknown>;
    for (const key in properties) {
      const value = properties[key];
      // a node material's nodes (colorNode, …) are TSL proxies, on which any swizzle (.x, .r) is a
      // new node: left out (their uniforms need invalidate(), or a `uniforms` record as the sky has)
      if (value !== null && typeof value === 'object' && (value as { isNode?: boolean }).isNode === true) continue;
      if (key !== 'uniforms' && key !== 'userData' && (typeof value !== 'object' || value === null || (value as UniformValue).isTexture || (value as UniformValue).r !== undefined || (value as UniformValue).x !== undefined)) this.addValue(value);
    }
    // its own clipping planes (an array, left out above)
    if (material.clippingPlanes) for (const plane of material.clippingPlanes) { this.add(plane.normal.x); this.add(plane.normal.y); this.add(plane.normal.z); this.add(plane.constant); }
    const uniforms = (material as Material & { uniforms?: Record<string, { value: unknown }> }).uniforms;
    if (uniforms) for (const name in uniforms) this.addValue(uniforms[name]!.value);
  }

  private addValue(value: unknown): void {
    if (typeof value === 'number') this.add(value);
    else if (typeof value === 'boolean') this.add(value ? 1 : 0);
    else if (Array.isArray(value)) for (const item of value) this.addValue(item);
    else if (value && typeof value === 'object') {
      const v = value as UniformValue & Partial<Texture>;
      if (v.isTexture) { this.add(v.id!); this.add(v.version!); }
      else if (v.elements) this.addArray(v.elements);
      else if (v.r !== undefined) { this.add(v.r); this.add(v.g!); this.add(v.b!); }
      else if (v.x !== undefined) { this.add(v.x); this.add(v.y ?? 0); this.add(v.z ?? 0); this.add(v.w ?? 0); }
    }
  }

  private addBackground(background: { isColor?: boolean; r: number; g: number; b: number; isTexture?: boolean; id: number; version: number } | null): void {
    if (!background) this.add(-1);
    else if (background.isColor) { this.add(background.r); this.add(background.g); this.add(background.b); }
    else if (background.isTexture) { this.add(background.id); this.add(background.version); }
  }

  private addAttribute(attribute: BufferAttribute | InterleavedBufferAttribute): void {
    this.add((attribute as InterleavedBufferAttribute).isInterleavedBufferAttribute ? (attribute as InterleavedBufferAttribute).data.version : (attribute as BufferAttribute).version);
  }

  private addRotation(rotation: Rotation | undefined): void {
    this.add(rotation?.x ?? 0); this.add(rotation?.y ?? 0); this.add(rotation?.z ?? 0);
  }

  private addArray(values: ArrayLike<number>): void {
    for (let i = 0; i < values.length; i++) this.add(values[i]!);
  }

  private add(value: number): void {
    if (this.length === this.values.length) {
      const grown = new Float64Array(this.values.length * 2);
      grown.set(this.values);
      this.values = grown;
    }
    this.values[this.length++] = value;
  }
}
