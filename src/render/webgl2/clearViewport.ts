/** Clearing one viewport's colour and depth, not the whole framebuffer (tiles, shared canvases). */

/** Clears `viewport` [x, y, width, height] to `colour` and depth 1 through a scissor; leaves the scissor test off. */
export function clearViewport(
  gl: WebGL2RenderingContext,
  viewport: readonly [number, number, number, number],
  colour: readonly [number, number, number, number],
): void {
  gl.enable(gl.SCISSOR_TEST);
  gl.scissor(viewport[0], viewport[1], viewport[2], viewport[3]);
  gl.clearColor(colour[0], colour[1], colour[2], colour[3]);
  gl.clearDepth(1);
  gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
  gl.disable(gl.SCISSOR_TEST);
}
