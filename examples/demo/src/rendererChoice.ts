// Which three.js renderer the demo runs on, remembered in the page's URL (?renderer=webgpu):
// WebGLRenderer (the default) or WebGPURenderer (WebGPU where the browser has it, else its own
// WebGL2 fallback), each with its own @shoal/three entry.
export const RENDERERS = { webgl2: 'WebGL2', webgpu: 'WebGPU' } as const;
export type RendererKind = keyof typeof RENDERERS;

/** The renderer a URL's query asks for; anything but a known name is an error that names the choices. */
export function rendererFromQuery(search: string): RendererKind {
  const asked = new URLSearchParams(search).get('renderer');
  if (asked === null) return 'webgl2';
  if (Object.hasOwn(RENDERERS, asked)) return asked as RendererKind;
  throw new RangeError(`demo: ?renderer must be one of ${Object.keys(RENDERERS).map((k) => `'${k}'`).join(', ')}, got '${asked}'`);
}

/** The same page with `kind` in its query (other parameters kept). */
export function queryWithRenderer(search: string, kind: RendererKind): string {
  const params = new URLSearchParams(search);
  if (kind === 'webgl2') params.delete('renderer');
  else params.set('renderer', kind);
  const query = params.toString();
  return query ? `?${query}` : '';
}
