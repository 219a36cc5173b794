import { launchChromium, serveFolder } from './helpers/browser';
it('try', async () => {
  const server = await serveFolder('/tmp/gh', { 'Cross-Origin-Opener-Policy': 'same-origin', 'Cross-Origin-Embedder-Policy': 'require-corp' });
  const browser = await launchChromium();
  const page = await browser.newPage({ viewport: { width: 300, height: 300 } });
  page.on('console', (m) => console.log('console', m.type(), m.text().slice(0, 300)));
  page.on('pageerror', (e) => console.log('pageerror', e.message));
  const t0 = Date.now();
  await page.goto(server.url + 'harness.html');
  await page.waitForFunction(() => (window as any).GodotShaderViewer?.loadShader, undefined, { timeout: 120000 });
  console.log('ready after', Date.now() - t0);
  await page.evaluate(() => { const v = (window as any).GodotShaderViewer; v.setDisplayMode?.('Plane'); });
  for (const value of [0.2, 0.5, 0.8]) {
    await page.evaluate((k) => { (window as any).GodotShaderViewer.loadShader(`shader_type spatial;\nrender_mode unshaded;\nvoid fragment() { ALBEDO = vec3(${k.toFixed(3)}, ${(k/2).toFixed(3)}, 0.0); }`); }, value);
    await page.waitForTimeout(1500);
    const shot = await page.locator('canvas').screenshot();
    const { PNG } = await import('pngjs');
    const png = PNG.sync.read(shot);
    const i = (128 * png.width + 128) * 4;
    console.log(value, png.data[i], png.data[i+1], png.data[i+2]);
  }
  await browser.close();
  await server.close();
}, 180000);
