// Runs a Godot scene of the caller's own — text scenes, GDScript, shaders, the Shoal addon — in
// the engine of the Godot 4.6 web export, in headless Chromium (Compatibility renderer, WebGL 2).
// The export's own pack supplies the project settings (project.binary: its main scene is
// uid://bqj8x7k3m4n5o) and the uid cache that maps that uid to res://main.tscn, so a main.tscn
// that carries the uid is what runs.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { launchChromium } from '../browser/chromium.js';
import { serveStatic } from '../browser/serveStatic.js';
import { readPNG, type RGBA8Image } from '../images.js';
import { defaultGodotExportDir } from './GodotHarness.js';
import { readPack, writePack, type PackFile } from './pck.js';

/** The uid the export's project names as its main scene: give main.tscn this uid. */
export const GODOT_MAIN_SCENE_UID = 'uid://bqj8x7k3m4n5o';

export interface GodotSceneOptions {
  /** The project's files: res://main.tscn (with GODOT_MAIN_SCENE_UID) and whatever it loads. */
  files: readonly PackFile[];
  /** Command-line user arguments, read in GDScript with OS.get_cmdline_user_args(). */
  args?: readonly string[];
  /** The scene is done when a printed line contains this; default 'SHOAL_DONE'. */
  doneMarker?: string;
  /** Default 120 s; on timeout the result says done: false. */
  timeoutMs?: number;
  /** Canvas (and window) size; default 256×256. */
  width?: number;
  height?: number;
  exportDir?: string;
}

export interface GodotSceneResult {
  done: boolean;
  /** print() lines, the engine's banner included. */
  prints: string[];
  /** printerr() lines and every engine error or warning (script, shader, resource). */
  errors: string[];
  /** What the scene handed over with shoalPut(name, text). */
  outputs: Record<string, string>;
  /** Screenshots of the canvas (PNG) the scene asked for with shoalCanvas(name): what the page showed. */
  canvases: Record<string, Buffer>;
  ms: number;
}

/** Decodes an image the scene handed over as a base64 PNG (Marshalls.raw_to_base64(image.save_png_to_buffer())). */
export function sceneImage(result: GodotSceneResult, name: string): RGBA8Image {
  const text = result.outputs[name];
  if (text === undefined) throw new Error(`sceneImage: the scene handed over no '${name}' (it has: ${Object.keys(result.outputs).join(', ') || 'nothing'})`);
  return readPNG(Buffer.from(text, 'base64'));
}

/** A screenshot of the canvas the scene asked for with shoalCanvas(name): the pixels as displayed. */
export function sceneCanvas(result: GodotSceneResult, name: string): RGBA8Image {
  const png = result.canvases[name];
  if (png === undefined) throw new Error(`sceneCanvas: the scene asked for no canvas '${name}' (it has: ${Object.keys(result.canvases).join(', ') || 'nothing'})`);
  return readPNG(png);
}

/**
 * The global class list Godot's editor would write for these files: each GDScript that declares
 * `class_name`, so scenes and scripts can name the class (ShoalWater.new()) as in a real project.
 */
export function globalScriptClassCache(files: readonly PackFile[]): string {
  const entries: string[] = [];
  for (const { path, data } of files) {
    if (!path.endsWith('.gd')) continue;
    const text = typeof data === 'string' ? data : Buffer.from(data).toString('utf8');
    const name = /^class_name\s+(\w+)/m.exec(text)?.[1];
    if (!name) continue;
    const base = /^extends\s+(\w+)/m.exec(text)?.[1] ?? 'RefCounted';
    const resPath = path.startsWith('res://') ? path : `res://${path.replace(/^\/+/, '')}`;
    entries.push(`{\n"base": &"${base}",\n"class": &"${name}",\n"icon": "",\n"is_abstract": false,\n"is_tool": ${/^@tool\b/m.test(text)},\n"language": &"GDScript",\n"path": "${resPath}"\n}`);
  }
  return `list=[${entries.join(', ')}]\n`;
}

/** The export's project settings and uid cache, the caller's files, and their global class list. */
export function buildGodotPack(files: readonly PackFile[], exportDir = defaultGodotExportDir()): Buffer {
  const exported = readPack(readFileSync(join(exportDir, 'index.pck')));
  const reused = ['project.binary', '.godot/uid_cache.bin'].map((path) => {
    const entry = exported.entries.find((e) => e.path === path);
    if (!entry) throw new Error(`buildGodotPack: the export's index.pck has no ${path}`);
    return { path, data: entry.data };
  });
  // without one the engine reports "Could not load global script cache"
  const classes = { path: '.godot/global_script_class_cache.cfg', data: globalScriptClassCache(files) };
  return writePack([...reused, classes, ...files]);
}

export async function runGodotScene(options: GodotSceneOptions): Promise<GodotSceneResult> {
  const started = Date.now();
  const exportDir = options.exportDir ?? defaultGodotExportDir();
  const marker = options.doneMarker ?? 'SHOAL_DONE';
  const timeoutMs = options.timeoutMs ?? 120_000;
  const server = await serveStatic(exportDir, {
    pages: { '/shoal-scene.html': readFileSync(new URL('./scene.html', import.meta.url), 'utf8') },
    files: { '/shoal-scene.pck': buildGodotPack(options.files, exportDir) },
  });
  try {
    const browser = await launchChromium();
    try {
      const page = await browser.newPage({ viewport: { width: options.width ?? 256, height: options.height ?? 256 } });
      const pageErrors: string[] = [];
      page.on('pageerror', (error) => pageErrors.push(`page: ${error.message}`));
      const args = options.args?.length ? ['--', ...options.args] : [];
      const query = new URLSearchParams({ width: String(options.width ?? 256), height: String(options.height ?? 256), args: JSON.stringify(args) });
      await page.goto(`${server.url}shoal-scene.html?${query}`);
      type SceneState = { prints: string[]; errors: string[]; outputs: Record<string, string>; canvasRequests: string[]; captured: string[]; failed: string | null; exitCode: number | null };
      type SceneWindow = { shoalScene: SceneState };
      const canvases: Record<string, Buffer> = {};
      const deadline = started + timeoutMs;
      let finished = false;
      // until the scene is done: serve each canvas screenshot it asks for, then tell it (captured)
      for (;;) {
        const waiting = await page
          .waitForFunction(({ m, served }) => {
            const s = (window as unknown as SceneWindow).shoalScene;
            return s.failed !== null || s.exitCode !== null || s.prints.some((line) => line.includes(m)) || s.canvasRequests.length > served;
          }, { m: marker, served: Object.keys(canvases).length }, { timeout: Math.max(1, deadline - Date.now()), polling: 100 })
          .then(() => true, (error: Error) => {
            if (error.name === 'TimeoutError') return false;
            throw error;
          });
        if (!waiting) break;
        const requests = await page.evaluate(() => (window as unknown as SceneWindow).shoalScene.canvasRequests);
        const fresh = requests.filter((name) => canvases[name] === undefined);
        if (fresh.length === 0) {
          finished = true;
          break;
        }
        for (const name of fresh) {
          canvases[name] = await page.locator('canvas').screenshot();
          await page.evaluate((n) => (window as unknown as SceneWindow).shoalScene.captured.push(n), name);
        }
      }
      const state = await page.evaluate(() => (window as unknown as SceneWindow).shoalScene);
      if (state.failed) throw new Error(`runGodotScene: the engine did not start: ${state.failed}`);
      return { done: finished && state.prints.some((line) => line.includes(marker)), prints: state.prints, errors: [...state.errors, ...pageErrors], outputs: state.outputs, canvases, ms: Date.now() - started };
    } finally {
      await browser.close();
    }
  } finally {
    await server.close();
  }
}
