/** What a WebGL2 context offers, for test logs and for choosing code paths. */
export interface GLCapabilities {
  version: string;
  shadingLanguageVersion: string;
  vendor: string;
  renderer: string;
  extensions: string[];
  maxTextureSize: number;
  maxRenderbufferSize: number;
  /** RGBA32F can be rendered to (EXT_color_buffer_float and a complete framebuffer). */
  floatRenderTargets: boolean;
  /** RGBA16F can be rendered to. */
  halfFloatRenderTargets: boolean;
  /** GPU timer queries (EXT_disjoint_timer_query_webgl2). */
  timerQueries: boolean;
}

function canRenderTo(gl: WebGL2RenderingContext, internalFormat: number, type: number): boolean {
  const texture = gl.createTexture();
  const framebuffer = gl.createFramebuffer();
  try {
    gl.bindTexture(gl.TEXTURE_2D, texture);
    gl.texImage2D(gl.TEXTURE_2D, 0, internalFormat, 4, 4, 0, gl.RGBA, type, null);
    gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, texture, 0);
    return gl.checkFramebufferStatus(gl.FRAMEBUFFER) === gl.FRAMEBUFFER_COMPLETE;
  } finally {
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.bindTexture(gl.TEXTURE_2D, null);
    gl.deleteFramebuffer(framebuffer);
    gl.deleteTexture(texture);
  }
}

export function readCapabilities(gl: WebGL2RenderingContext): GLCapabilities {
  const extensions = gl.getSupportedExtensions() ?? [];
  const colorBufferFloat = extensions.includes('EXT_color_buffer_float') && gl.getExtension('EXT_color_buffer_float') !== null;
  return {
    version: String(gl.getParameter(gl.VERSION)),
    shadingLanguageVersion: String(gl.getParameter(gl.SHADING_LANGUAGE_VERSION)),
    vendor: String(gl.getParameter(gl.VENDOR)),
    renderer: String(gl.getParameter(gl.RENDERER)),
    extensions,
    maxTextureSize: Number(gl.getParameter(gl.MAX_TEXTURE_SIZE)),
    maxRenderbufferSize: Number(gl.getParameter(gl.MAX_RENDERBUFFER_SIZE)),
    floatRenderTargets: colorBufferFloat && canRenderTo(gl, gl.RGBA32F, gl.FLOAT),
    halfFloatRenderTargets: colorBufferFloat && canRenderTo(gl, gl.RGBA16F, gl.HALF_FLOAT),
    timerQueries: extensions.includes('EXT_disjoint_timer_query_webgl2'),
  };
}
