/** Opening the palette where the user is: the node chosen goes into the graph under that point, or onto a dropped wire. */
import type { PortRef } from '../graph/types';
import { screenToWorld, type Camera } from './camera';
import type { Point } from './geometry';
import type { NodeEdits } from './NodeEdits';
import type { Palette } from './Palette';
import type { ScopePath } from './scopes/scopePath';

/** What the palette uses of the graph editor (Editor implements it). */
export interface PaletteHost {
  readonly canvas: { readonly element: HTMLElement; readonly pointer: Point };
  readonly edits: Pick<NodeEdits, 'add'>;
  readonly view: { in(path: ScopePath): Camera };
  /** The graph the active tool works in. */
  readonly toolPath: ScopePath;
  pathAt(screen: Point): ScopePath;
}

/** Opens `palette` at a screen point (the pointer by default); `world` and `from` when a tool asks (a dropped wire). */
export function openPaletteAt(
  host: PaletteHost,
  palette: Palette,
  screen?: Point,
  world?: Point,
  from?: { ref: PortRef; type: string },
): void {
  const s = screen ?? host.canvas.pointer;
  // a tool asking (a dropped wire) works in its graph; otherwise the graph under the point
  const path = world && from ? host.toolPath : host.pathAt(s);
  const w = world ?? screenToWorld(host.view.in(path), s);
  const connect = (input: string | null) => (from && input ? { from: from.ref, input } : undefined);
  const r = host.canvas.element.getBoundingClientRect();
  palette.show({
    clientX: r.left + s.x,
    clientY: r.top + s.y,
    ...(from ? { fromType: from.type } : {}),
    choose: (entry, input) => host.edits.add(entry, w, connect(input), path),
    closed: () => host.canvas.element.focus({ preventScroll: true }),
  });
}
