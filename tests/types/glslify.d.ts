declare module 'glslify' {
  interface GlslifyOptions {
    basedir?: string;
    transform?: unknown[];
  }
  interface Glslify {
    compile(source: string, options?: GlslifyOptions): string;
    file(path: string, options?: GlslifyOptions): string;
  }
  const glslify: Glslify;
  export default glslify;
}
