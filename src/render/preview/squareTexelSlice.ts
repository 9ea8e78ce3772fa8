/** How a 2D view of any aspect shows a texture-space slice: square texels, the shorter side spanning the slice. */

/**
 * The texture rectangle [x, y, w, h] a width x height image shows for `slice`: the slice's
 * extent along the image's shorter side, more of the texture along the longer one, centred
 * on the slice. The main preview's 2D view and PNG export share it, so an export at the
 * view's aspect is the view's picture at another resolution.
 */
export function squareTexelSlice(
  slice: readonly [number, number, number, number],
  width: number,
  height: number,
): [number, number, number, number] {
  const [x, y, sw, sh] = slice;
  const aspect = width / height;
  const rw = aspect >= 1 ? sw * aspect : sw;
  const rh = aspect >= 1 ? sh : sh / aspect;
  return [x + (sw - rw) / 2, y + (sh - rh) / 2, rw, rh];
}
