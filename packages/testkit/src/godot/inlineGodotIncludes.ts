import { readFileSync } from 'node:fs';
import { join } from 'node:path';

/**
 * Replaces each `#include "res://…"` line by the file's text, recursively. A file already inlined
 * is not inlined again (Shoal's includes are guarded, so a second copy would be empty anyway).
 * `resRoot` is the folder that stands for `res://` (the Godot project root).
 */
export function inlineGodotIncludes(code: string, resRoot: string, seen = new Set<string>()): string {
  return code.replace(/^[ \t]*#include\s+"res:\/\/([^"]+)"[ \t]*$/gm, (_line, path: string) => {
    if (seen.has(path)) return `// (already included: res://${path})`;
    seen.add(path);
    let text: string;
    try {
      text = readFileSync(join(resRoot, path), 'utf8');
    } catch {
      throw new Error(`inlineGodotIncludes: cannot read res://${path} (looked in ${join(resRoot, path)})`);
    }
    return inlineGodotIncludes(text, resRoot, seen);
  });
}
