/**
 * The GL state a texgraph draw changes in a context it shares with its host (three.js,
 * Babylon, the page's own renderer), saved before and restored after, so the host's
 * own state cache stays true and it needs no reset call.
 */

const CAPABILITIES = [
  'BLEND',
  'CULL_FACE',
  'DEPTH_TEST',
  'SCISSOR_TEST',
  'STENCIL_TEST',
  'POLYGON_OFFSET_FILL',
  'SAMPLE_ALPHA_TO_COVERAGE',
  'SAMPLE_COVERAGE',
  'RASTERIZER_DISCARD',
  'DITHER',
] as const;

type Capability = (typeof CAPABILITIES)[number];

/** A snapshot of the host's state that texgraph's draws touch. */
interface HostState {
  readonly drawFramebuffer: WebGLFramebuffer | null;
  readonly readFramebuffer: WebGLFramebuffer | null;
  readonly viewport: Int32Array;
  readonly program: WebGLProgram | null;
  readonly vertexArray: WebGLVertexArrayObject | null;
  readonly arrayBuffer: WebGLBuffer | null;
  readonly activeTexture: number;
  readonly texture: WebGLTexture | null;
  readonly colorMask: readonly boolean[];
  readonly capabilities: readonly boolean[];
  // What drawing a solid (a cleared, depth-tested viewport) changes besides.
  readonly renderbuffer: WebGLRenderbuffer | null;
  readonly scissorBox: Int32Array;
  readonly clearColor: Float32Array;
  readonly clearDepth: number;
  readonly depthMask: boolean;
  readonly depthFunc: number;
}

function save(gl: WebGL2RenderingContext): HostState {
  return {
    drawFramebuffer: gl.getParameter(gl.DRAW_FRAMEBUFFER_BINDING),
    readFramebuffer: gl.getParameter(gl.READ_FRAMEBUFFER_BINDING),
    viewport: gl.getParameter(gl.VIEWPORT),
    program: gl.getParameter(gl.CURRENT_PROGRAM),
    vertexArray: gl.getParameter(gl.VERTEX_ARRAY_BINDING),
    arrayBuffer: gl.getParameter(gl.ARRAY_BUFFER_BINDING),
    activeTexture: gl.getParameter(gl.ACTIVE_TEXTURE),
    texture: gl.getParameter(gl.TEXTURE_BINDING_2D),
    colorMask: gl.getParameter(gl.COLOR_WRITEMASK),
    capabilities: CAPABILITIES.map((c) => gl.isEnabled(gl[c])),
    renderbuffer: gl.getParameter(gl.RENDERBUFFER_BINDING),
    scissorBox: gl.getParameter(gl.SCISSOR_BOX),
    clearColor: gl.getParameter(gl.COLOR_CLEAR_VALUE),
    clearDepth: gl.getParameter(gl.DEPTH_CLEAR_VALUE),
    depthMask: gl.getParameter(gl.DEPTH_WRITEMASK),
    depthFunc: gl.getParameter(gl.DEPTH_FUNC),
  };
}

function restore(gl: WebGL2RenderingContext, s: HostState): void {
  gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, s.drawFramebuffer);
  gl.bindFramebuffer(gl.READ_FRAMEBUFFER, s.readFramebuffer);
  gl.viewport(s.viewport[0], s.viewport[1], s.viewport[2], s.viewport[3]);
  gl.useProgram(s.program);
  gl.bindVertexArray(s.vertexArray);
  gl.bindBuffer(gl.ARRAY_BUFFER, s.arrayBuffer);
  gl.activeTexture(s.activeTexture);
  gl.bindTexture(gl.TEXTURE_2D, s.texture);
  gl.colorMask(s.colorMask[0], s.colorMask[1], s.colorMask[2], s.colorMask[3]);
  CAPABILITIES.forEach((c: Capability, i) => (s.capabilities[i] ? gl.enable(gl[c]) : gl.disable(gl[c])));
  gl.bindRenderbuffer(gl.RENDERBUFFER, s.renderbuffer);
  gl.scissor(s.scissorBox[0], s.scissorBox[1], s.scissorBox[2], s.scissorBox[3]);
  gl.clearColor(s.clearColor[0], s.clearColor[1], s.clearColor[2], s.clearColor[3]);
  gl.clearDepth(s.clearDepth);
  gl.depthMask(s.depthMask);
  gl.depthFunc(s.depthFunc);
}

/** Runs `draw` with the fixed-function state a full-screen pass needs, then puts the host's state back. */
export function asGuest<T>(gl: WebGL2RenderingContext, draw: () => T): T {
  const saved = save(gl);
  try {
    for (const c of CAPABILITIES) if (c !== 'DITHER') gl.disable(gl[c]);
    gl.colorMask(true, true, true, true);
    gl.depthMask(true);
    gl.depthFunc(gl.LESS);
    return draw();
  } finally {
    restore(gl, saved);
  }
}
