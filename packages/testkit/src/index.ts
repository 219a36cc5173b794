/**
 * Headless WebGL2 tests for shaders in node: a three.js renderer on headless-gl, a GPU GLSL evaluator, pixel readback and image comparison.
 *
 * @packageDocumentation
 * @module @shoal/testkit
 */
export { createHeadlessRenderer, HeadlessRenderer, type HeadlessRendererOptions, type ReadRect } from './HeadlessRenderer.js';
export { createHeadlessContext, destroyHeadlessContext, NoDisplayError, XVFB_HINT, type HeadlessGL } from './headlessContext.js';
export { readCapabilities, type GLCapabilities } from './capabilities.js';
export { GLSLEvaluator, evaluateGLSL, disposeSharedEvaluator, MAX_EVALUATIONS, type EvaluateOptions, type GLSLVersion } from './GLSLEvaluator.js';
export { ShaderCompileError, linkProgram } from './ShaderCompileError.js';
export { compareImages, type CompareOptions, type ImageComparison } from './compareImages.js';
export { preprocessGLSL } from './preprocessGLSL.js';
export { flipRows, readPNG, savePNG, toPNG, toRGBA8, type FloatImage, type Image, type RGBA8Image } from './images.js';
export { launchChromium, chromiumPath, CHROMIUM_ARGS, CHROMIUM_WEBGPU_ARGS } from './browser/chromium.js';
export { serveStatic, type StaticServer, type ServeOptions } from './browser/serveStatic.js';
export { GodotHarness, compileGodotShader, defaultGodotExportDir, type GodotHarnessOptions, type GodotCompileResult, type GodotDisplayMode, type GodotParameterValue } from './godot/GodotHarness.js';
export { inlineGodotIncludes } from './godot/inlineGodotIncludes.js';
export { readPack, writePack, packPath, type Pack, type PackEntry, type PackFile } from './godot/pck.js';
export { runGodotScene, buildGodotPack, globalScriptClassCache, sceneImage, sceneCanvas, GODOT_MAIN_SCENE_UID, type GodotSceneOptions, type GodotSceneResult } from './godot/runGodotScene.js';
