import * as THREE from 'three';
import { allChunkPaths, bundleChunks, chunkDependencies, chunkFamilies, chunkSources, familySource, plainChunkSource, registerShaderChunks, resolveChunks } from '@shoal/shaders';
import { createHeadlessRenderer, ShaderCompileError } from '@shoal/testkit';
import { useEvaluator } from '../helpers/gpu';
import { simplexNoiseGrad } from '@shoal/reference';

const gpu = useEvaluator();

describe('every chunk compiles on its own', () => {
  it.each(allChunkPaths())('%s (GLSL ES 3.00 and 1.00)', (path) => {
    const source = resolveChunks([path]);
    expect(() => gpu.get().compile(source, '0.0', '300 es')).not.toThrow();
    expect(() => gpu.get().compile(source, '0.0', '100')).not.toThrow();
  });

  it('and declares every dependency it uses (compiling its plain text alone fails when it has any)', () => {
    for (const path of allChunkPaths()) {
      if (chunkDependencies(path).length === 0) continue;
      expect(() => gpu.get().compile(plainChunkSource(path))).toThrow(ShaderCompileError);
    }
  });

  it('prefixes every global symbol with shoal_ or SHOAL_ and guards itself', () => {
    for (const path of allChunkPaths()) {
      const source = plainChunkSource(path);
      const declared = [...source.matchAll(/^(?:float|vec[234]|mat[234]|int|bool|void)\s+(\w+)\s*\(/gm)].map((m) => m[1]!);
      expect(declared.length).toBeGreaterThan(0);
      for (const name of declared) expect(name).toMatch(/^shoal_/);
      for (const match of source.matchAll(/^#define\s+(\w+)/gm)) expect(match[1]).toMatch(/^SHOAL_/);
      expect(source).toMatch(/^#if !defined\(SHOAL_\w+\) \|\| defined\(GLSLIFY\)$/m);
      // the header names what it computes: a first line "// shoal_name — ..."
      expect(chunkSources[path].split('\n')[0]).toMatch(/^\/\/ shoal_\w+ — /);
    }
  });
});

describe('distributions', () => {
  it('the bundle compiles in a bare WebGL2 context, in 3.00 and 1.00, with every option', () => {
    const bundle = bundleChunks();
    expect(() => gpu.get().compile(bundle, 'shoal_snoise(x.xyz)')).not.toThrow();
    expect(() => gpu.get().compile(bundle, 'shoal_snoise(x.xyz)', '100')).not.toThrow();
    expect(() => gpu.get().compile(`#define SHOAL_SNOISE_LEGACY\n#define SHOAL_FBM_OCTAVES 5\n${bundle}`, 'shoal_fbmGrad(x.xyz, 2.0, 0.5)')).not.toThrow();
    for (const path of allChunkPaths()) expect(bundle).toContain(`@shoal/shaders/${path}`);
    expect(bundle).not.toMatch(/#pragma glslify/);
  });

  it('each family resolves on its own and families can be included together (guards)', () => {
    for (const family of chunkFamilies) expect(() => gpu.get().compile(familySource(family))).not.toThrow();
    expect(() => gpu.get().compile(chunkFamilies.map(familySource).join('\n'))).not.toThrow();
  });

  it('registers #include <shoal_noise> etc. in three.js ShaderChunk, usable from a ShaderMaterial', () => {
    registerShaderChunks(THREE.ShaderChunk as unknown as Record<string, string>);
    const kit = createHeadlessRenderer({ width: 4, height: 4 });
    try {
      const material = new THREE.ShaderMaterial({
        vertexShader: 'void main() { gl_Position = vec4(position.xy * 2.0, 0.0, 1.0); }',
        fragmentShader: `
          #include <shoal_noise>
          #include <shoal_water>
          void main() { gl_FragColor = vec4(shoal_snoise(vec3(0.3, 0.7, 1.1)) * 0.5 + 0.5, shoal_rippleOffset(vec2(0.0), 0.0, 1.0, 1.0, 0.0), 1.0); }`,
      });
      const scene = new THREE.Scene();
      scene.add(new THREE.Mesh(new THREE.PlaneGeometry(1, 1), material));
      const target = new THREE.WebGLRenderTarget(4, 4, { type: THREE.FloatType });
      kit.renderer.setRenderTarget(target);
      kit.renderer.render(scene, new THREE.Camera());
      kit.renderer.setRenderTarget(null);
      const pixel = kit.readPixels(target, 'float32');
      expect(pixel.data[0]).toBeCloseTo(simplexNoiseGrad(0.3, 0.7, 1.1)[0] * 0.5 + 0.5, 5);
      expect(kit.renderer.info.programs?.length).toBe(1);
      target.dispose();
      material.dispose();
    } finally {
      kit.dispose();
    }
  });
});
