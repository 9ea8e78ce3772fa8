/**
 * What is under a point of the canvas: a socket, a widget, a node's code box, header or
 * body, a wire, or nothing. Works in world coordinates; tolerances are in screen pixels
 * so picking feels the same at every zoom.
 */
import type { Edge } from '../graph/types';
import { contains, type Point } from './geometry';
import { socketOf, type NodeLayout, type PortLayout, type WidgetLayout } from './layout';
import { detailAlpha, widgetAlpha } from './semanticZoom';
import { implicitName } from './widgetValues';
import { distanceToWire } from './wires';

/** The result of a hit test. */
export type Hit =
  | { readonly kind: 'socket'; readonly node: string; readonly port: PortLayout }
  | { readonly kind: 'widget'; readonly node: string; readonly widget: WidgetLayout }
  | { readonly kind: 'code'; readonly node: string }
  | { readonly kind: 'convert'; readonly node: string }
  | { readonly kind: 'preview'; readonly node: string }
  | { readonly kind: 'header'; readonly node: string }
  | { readonly kind: 'node'; readonly node: string }
  | { readonly kind: 'wire'; readonly edge: Edge }
  | { readonly kind: 'empty' };

/** Screen-pixel tolerances. */
const SOCKET_PICK_PX = 9;
const WIRE_PICK_PX = 5;

/** Hit-tests `p` (world) against nodes drawn in `order` (last on top) and wires. */
export function hitTest(
  layouts: ReadonlyMap<string, NodeLayout>,
  order: readonly string[],
  edges: readonly Edge[],
  p: Point,
  zoom: number,
): Hit {
  // screen-sized when close, but never so wide far out that a socket swallows its node
  const socketR = Math.min(SOCKET_PICK_PX / zoom, 14);
  // sockets first: they straddle node edges and must win over the body beneath
  let bestSocket: { node: string; port: PortLayout; d: number } | null = null;
  for (let i = order.length - 1; i >= 0; i--) {
    const l = layouts.get(order[i]);
    if (!l || !nearRect(l, p, socketR)) continue;
    for (const port of [...l.outputs, ...l.inputs]) {
      const d = Math.hypot(port.socket.x - p.x, port.socket.y - p.y);
      if (d <= socketR && (!bestSocket || d < bestSocket.d)) bestSocket = { node: l.node.id, port, d };
    }
  }
  if (bestSocket) return { kind: 'socket', node: bestSocket.node, port: bestSocket.port };
  for (let i = order.length - 1; i >= 0; i--) {
    const l = layouts.get(order[i]);
    if (!l || !contains(l.rect, p)) continue;
    const id = l.node.id;
    if (detailAlpha(zoom) > 0.5) {
      // a widget takes the pointer once it can be seen (and read)
      const widget =
        widgetAlpha(zoom) > 0.3
          ? l.widgets.find((w) => w.kind !== 'label' && !implicitName(w.spec) && contains(w.rect, p))
          : undefined;
      if (widget) return { kind: 'widget', node: id, widget };
      if (l.code?.button && zoom * l.code.button.h >= 10 && contains(l.code.button, p))
        return { kind: 'convert', node: id };
      if (l.code && contains(l.code.rect, p)) return { kind: 'code', node: id };
    }
    if (contains(l.header, p)) return { kind: 'header', node: id };
    if (l.preview && contains(l.preview, p)) return { kind: 'preview', node: id };
    return { kind: 'node', node: id };
  }
  const wireR = WIRE_PICK_PX / zoom;
  for (const e of edges) {
    const a = socketOf(layouts, e.from.node, e.from.port, 'out');
    const b = socketOf(layouts, e.to.node, e.to.port, 'in');
    if (!a || !b) continue;
    const minX = Math.min(a.socket.x, b.socket.x) - 200,
      maxX = Math.max(a.socket.x, b.socket.x) + 200;
    if (p.x < minX || p.x > maxX) continue;
    if (distanceToWire(a.socket, b.socket, p) <= wireR) return { kind: 'wire', edge: e };
  }
  return { kind: 'empty' };
}

function nearRect(l: NodeLayout, p: Point, r: number): boolean {
  return p.x >= l.rect.x - r && p.x <= l.rect.x + l.rect.w + r && p.y >= l.rect.y - r && p.y <= l.rect.y + l.rect.h + r;
}

/** Ids of nodes whose rectangles overlap the world rectangle (box select). */
export function nodesInRect(
  layouts: ReadonlyMap<string, NodeLayout>,
  r: { x: number; y: number; w: number; h: number },
): string[] {
  const out: string[] = [];
  for (const l of layouts.values()) {
    const a = l.rect;
    if (a.x <= r.x + r.w && r.x <= a.x + a.w && a.y <= r.y + r.h && r.y <= a.y + a.h) out.push(l.node.id);
  }
  return out;
}
