import { existsSync } from 'node:fs';
import { chromium, type Browser } from 'playwright-core';

/**
 * Flags for a headless Chromium with WebGL2 on SwiftShader (no GPU needed) that stays off the
 * network: no background services, no QUIC, no first-run work.
 */
export const CHROMIUM_ARGS: readonly string[] = [
  '--headless=new',
  '--no-sandbox',
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--ignore-gpu-blocklist',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
  '--disable-quic',
];

/** Adds WebGPU (SwiftShader's adapter, with timestamp queries) to CHROMIUM_ARGS: pages served from http://127.0.0.1 get navigator.gpu. */
export const CHROMIUM_WEBGPU_ARGS: readonly string[] = [...CHROMIUM_ARGS, '--enable-unsafe-webgpu'];

/** Debian's Chromium by default; SHOAL_CHROMIUM overrides. */
export function chromiumPath(): string {
  return process.env.SHOAL_CHROMIUM ?? '/usr/bin/chromium';
}

/** Debian's Chromium, headless, with WebGL2 on SwiftShader; `webgpu: true` adds WebGPU (serve the page from http://127.0.0.1). */
export async function launchChromium(executablePath = chromiumPath(), options: { webgpu?: boolean } = {}): Promise<Browser> {
  if (!existsSync(executablePath)) {
    throw new Error(`No Chromium at ${executablePath}: install Debian's chromium (apt-get install chromium; Shoal's scripts/setup.sh does) or set SHOAL_CHROMIUM`);
  }
  return chromium.launch({ executablePath, args: [...(options.webgpu ? CHROMIUM_WEBGPU_ARGS : CHROMIUM_ARGS)] });
}
