// The PCK reader and writer (testkit/godot/pck.ts) against the one pack whose layout is not ours:
// the Godot 4.6 web export's own index.pck.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { buildGodotPack, defaultGodotExportDir, readPack, writePack } from '@shoal/testkit';

const exported = readFileSync(join(defaultGodotExportDir(), 'index.pck'));

describe('Godot resource packs (format 3)', () => {
  it("reads the export's own pack: Godot 4.6, every entry's MD5 matches its data", () => {
    const pack = readPack(exported);
    expect(pack.version).toEqual({ major: 4, minor: 6, patch: 0 });
    expect(pack.entries.map((e) => e.path)).toEqual(expect.arrayContaining(['project.binary', '.godot/uid_cache.bin']));
    expect(pack.entries.every((e) => e.md5Matches)).toBe(true);
  });

  it("writes it back: the same header, paths and data, and the engine's 16-byte alignment", () => {
    const pack = readPack(exported);
    const written = writePack(pack.entries);
    // the header up to the directory offset (which depends on the files' order) is the export's
    expect(written.subarray(0, 32).equals(exported.subarray(0, 32))).toBe(true);
    expect(written.length).toBe(exported.length);
    const again = readPack(written);
    expect(again.entries.map((e) => [e.path, e.md5, e.md5Matches])).toEqual(pack.entries.map((e) => [e.path, e.md5, true]));
    expect(again.entries.every((e, i) => e.data.equals(pack.entries[i]!.data))).toBe(true);
  });

  it('stores paths without res://, and a later file of the same path replaces the earlier', () => {
    const pack = readPack(writePack([{ path: 'res://a.txt', data: 'one' }, { path: 'b/c.gd', data: 'two' }, { path: 'res://a.txt', data: 'three' }]));
    expect(pack.entries.map((e) => [e.path, e.data.toString()])).toEqual([['a.txt', 'three'], ['b/c.gd', 'two']]);
  });

  it('refuses what is not a pack, and a file without a path', () => {
    expect(() => readPack(Buffer.alloc(200))).toThrow(/not a Godot pack/);
    expect(() => writePack([{ path: 'res://', data: 'x' }])).toThrow(/needs a path/);
  });

  it("buildGodotPack: the export's project settings and uid cache, the caller's files, and the class list their class_name scripts need", () => {
    const script = Buffer.from('@tool\nclass_name ShoalThing\nextends Node3D\n');
    const scene = Buffer.from('[gd_scene format=3]\n');
    const pack = readPack(buildGodotPack([{ path: 'res://thing.gd', data: script }, { path: 'res://main.tscn', data: scene }]));
    const byPath = new Map(pack.entries.map((entry) => [entry.path, entry.data]));
    const exported = new Map(readPack(readFileSync(join(defaultGodotExportDir(), 'index.pck'))).entries.map((entry) => [entry.path, entry.data]));
    expect(byPath.get('project.binary')).toEqual(exported.get('project.binary'));
    expect(byPath.get('.godot/uid_cache.bin')).toEqual(exported.get('.godot/uid_cache.bin'));
    expect(byPath.get('thing.gd')).toEqual(script);
    expect(byPath.get('main.tscn')).toEqual(scene);
    const classes = byPath.get('.godot/global_script_class_cache.cfg')!.toString('utf8');
    expect(classes).toContain('"class": &"ShoalThing"');
    expect(classes).toContain('"base": &"Node3D"');
    expect(classes).toContain('"is_tool": true');
  });
});
