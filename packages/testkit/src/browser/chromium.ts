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

/** Debian's Chromium by default; SHOAL_CHROMIUM overrides. */
export function chromiumPath(): string {
  return process.env.SHOAL_CHROMIUM ?? '/usr/bin/chromium';
}

export async function launchChromium(executablePath = chromiumPath()): Promise<Browser> {
  if (!existsSync(executablePath)) {
    throw new Error(`No Chromium at ${executablePath}: install Debian's chromium (apt-get install chromium; Shoal's scripts/setup.sh does) or set SHOAL_CHROMIUM`);
  }
  return chromium.launch({ executablePath, args: [...CHROMIUM_ARGS] });
}
