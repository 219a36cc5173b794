import { execFileSync, spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { readPNG } from '@shoal/testkit';

const script = join(process.cwd(), 'examples/headless/render.mjs');
const dir = mkdtempSync(join(tmpdir(), 'shoal-render-'));

describe('npm run render (examples/headless/render.mjs)', () => {
  it('writes a PNG of the requested size, deterministic for a fixed --time, and --time changes it', () => {
    const run = (name: string): Buffer => {
      const out = join(dir, name);
      const printed = execFileSync(process.execPath, [script, '--out', out, '--width', '96', '--height', '64', '--time', '2.5', '--preset', 'rugged', '--camera', 'grazing'], { encoding: 'utf8' });
      expect(printed).toContain(`wrote ${out} (96×64`);
      return readFileSync(out);
    };
    const first = run('a.png');
    const second = run('b.png');
    const image = readPNG(first);
    expect([image.width, image.height]).toEqual([96, 64]);
    expect(first.equals(second)).toBe(true);
    const later = join(dir, 'c.png');
    execFileSync(process.execPath, [script, '--out', later, '--width', '96', '--height', '64', '--time', '4', '--preset', 'rugged', '--camera', 'grazing']);
    expect(readFileSync(later).equals(first)).toBe(false);
    // not a blank frame: many distinct colours
    const colours = new Set<number>();
    for (let i = 0; i < image.data.length; i += 4) colours.add((image.data[i]! << 16) | (image.data[i + 1]! << 8) | image.data[i + 2]!);
    expect(colours.size).toBeGreaterThan(200);
  });

  it.each([
    [['--width', '0'], /--width must be an integer in \[1, 8192\], got '0'/],
    [['--time', 'soon'], /--time must be a number in \[0, 1000000\], got 'soon'/],
    [['--colour', 'red'], /Unknown option '--colour'/],
    [['--preset', 'stormy'], /--preset must be one of calm, rugged, got 'stormy'/],
    [['--camera', 'side'], /--camera must be one of default, grazing, topDown, got 'side'/],
    [['--height', ''], /--height must be an integer/],
  ])('rejects %j with a message naming the option', (args, message) => {
    const result = spawnSync(process.execPath, [script, '--out', join(dir, 'x.png'), ...args], { encoding: 'utf8' });
    expect(result.status).toBe(2);
    expect(result.stderr).toMatch(message);
  });
});
