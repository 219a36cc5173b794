// Writes a TypeScript module that exports GLSL files as strings, so shader sources live in their
// own .glsl files and still reach the browser through any bundler.
import { writeFileSync } from 'node:fs';

/**
 * @param {Record<string, string>} sources  key → GLSL text
 * @param {string} outFile                  the .ts file to write
 * @param {string} exportName               the exported const
 * @param {string} origin                   what the header says it was generated from
 */
export function embedGlsl(sources, outFile, exportName, origin) {
  const lines = [
    `// Generated from ${origin} by @shoal/build-tools. Do not edit.`,
    `export const ${exportName} = {`,
    ...Object.entries(sources).map(([key, text]) => `  ${JSON.stringify(key)}: ${JSON.stringify(text)},`),
    '} as const;',
    '',
  ];
  writeFileSync(outFile, lines.join('\n'));
}
