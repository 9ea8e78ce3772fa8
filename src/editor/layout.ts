/**
 * Node geometry in world units: header, output rows, preview, input rows with their
 * widgets, and the code box. Everything the drawing, hit-testing and overlays need, so
 * they agree on where things are. Pure: no DOM.
 */
import type { Edge, GraphDocument, NodeInstance, ParamValue, PortType, Scope } from '../graph/types';
import { CODE_TYPE, GROUP_TYPE, OUTPUT_TYPE } from '../graph/types';
import { nodeDefinition } from '../nodes/library';
import type { InputPort } from '../nodes/ports';
import { shaderSources } from '../nodes/shaderSources.generated';
import type { InputSpec, SettingSpec, Widget } from '../nodes/types';
import type { Point, Rect } from './geometry';
import { nodePortsOf } from '../session/nodePorts';
import { nodeColor, nodeTitle } from './nodeStyle';
import { codeConversionProblem } from './codeConversion';
import {
  isPlaceholderNode,
  PLACEHOLDER_COLOR,
  placeholderBoxHeight,
  placeholderRows,
} from '../session/placeholderNode';

export const NODE_WIDTH = 176;
export const HEADER_H = 26;
export const ROW_H = 22;
export const PAD = 10;
export const SOCKET_R = 5.5;
export const PREVIEW_SIZE = NODE_WIDTH - 2 * PAD;
/** Code box: the base font (world units) and the most height it takes; longer code is drawn smaller. */
export const CODE_FONT = 3.4;
export const CODE_LINE = 1.45;
export const CODE_MAX_H = 150;
const CODE_MIN_FONT = 1.1;
/** A group node's frame (its inner graph, drawn small): the least and most height it takes. */
export const GROUP_FRAME_MIN_H = 72;
export const GROUP_FRAME_MAX_H = 156;
const MONO_ADVANCE = 0.62; // monospace glyph advance per font size unit

/** The type a port shows: concrete, or genType (resolved per instance by the compiler). */
export type ShownType = PortType | 'genType';

/** A port's row and socket. */
export interface PortLayout {
  readonly name: string;
  readonly side: 'in' | 'out';
  readonly type: ShownType;
  readonly row: Rect;
  readonly socket: Point;
}

/** How a widget edits its value. */
export type WidgetKind = Widget | 'label';

/** A parameter widget: an unconnected input's value, a parameter or a structural setting. */
export interface WidgetLayout {
  readonly param: string;
  readonly kind: WidgetKind;
  /** 'param' edits node.params[param]; 'setting' edits node.settings[param]. */
  readonly target: 'param' | 'setting';
  readonly label: string;
  readonly rect: Rect;
  readonly spec: InputSpec;
  readonly value: ParamValue;
  /** Components of a vector widget. */
  readonly size: number;
  readonly setting?: SettingSpec;
}

/** Everything about one node's geometry. */
export interface NodeLayout {
  readonly node: NodeInstance;
  readonly rect: Rect;
  readonly header: Rect;
  readonly title: string;
  readonly color: string;
  readonly outputs: readonly PortLayout[];
  readonly inputs: readonly PortLayout[];
  readonly widgets: readonly WidgetLayout[];
  readonly preview: Rect | null;
  /** Code box and its text (the library function or the code node's own), font in world units. */
  readonly code: {
    readonly rect: Rect;
    readonly text: string;
    readonly font: number;
    readonly editable: boolean;
    /** Library nodes: the "edit as code" button that converts the node into an editable code node. */
    readonly button: Rect | null;
  } | null;
  /** Group nodes: the frame the inner graph is drawn in (where other nodes have their code box). */
  readonly inner?: Rect | null;
  /** Placeholders (unknown types, placeholderNode.ts): the box that names the type and lists the stored values. */
  readonly placeholder?: {
    readonly rect: Rect;
    readonly rows: readonly { readonly name: string; readonly value: string }[];
  } | null;
}

/** What laying out a graph needs beyond its nodes: which scope it is, and the extent of each group's inner graph. */
export interface LayoutContext {
  readonly scope?: Scope;
  /** The bounds of a group definition's inner graph (its node rectangles), null when it has none or is unknown. */
  readonly innerBounds?: (group: string) => Rect | null;
}

/** The input port types a socket can show (arrays and ramps have no socket). */
function shownType(t: InputPort['type']): ShownType | null {
  return t === 'ramp' || t === 'float[16]' || t === 'vec4[16]' ? null : t;
}

/** Which widget edits an input when it is unconnected. */
export function widgetKindOf(input: InputPort, value: ParamValue): WidgetKind | null {
  if (input.spec.widget) return input.spec.widget;
  switch (input.type) {
    case 'ramp':
      return 'ramp';
    case 'float[16]':
    case 'vec4[16]':
      return null;
    case 'bool':
      return 'toggle';
    case 'int':
      return input.spec.options ? 'enum' : 'number';
    case 'vec2':
    case 'vec3':
      return 'vector';
    case 'vec4':
      return 'color';
    case 'genType':
      return Array.isArray(value) ? 'vector' : 'slider';
    default:
      return input.spec.min !== undefined || input.spec.softMin !== undefined ? 'slider' : 'number';
  }
}

function vectorSize(input: InputPort, value: ParamValue): number {
  if (Array.isArray(value)) return value.length;
  return input.type === 'vec2' ? 2 : input.type === 'vec3' ? 3 : input.type === 'vec4' ? 4 : 1;
}

/** The code a node shows in its code box: its own for code nodes, the library function text otherwise. */
export function nodeCodeText(node: NodeInstance): { text: string; editable: boolean } | null {
  if (node.type === CODE_TYPE) return { text: node.code ?? '', editable: true };
  const def = nodeDefinition(node.type);
  const text = def ? shaderSources[def.shader] : undefined;
  return text === undefined ? null : { text: text.replace(/\s+$/, ''), editable: false };
}

/** The font that fits `text` into the code box width and height. */
export function codeFontFor(text: string, width: number): number {
  const lines = text.split('\n');
  const cols = Math.max(24, ...lines.map((l) => l.replace(/\t/g, '    ').length));
  return Math.max(
    CODE_MIN_FONT,
    Math.min(CODE_FONT, width / (cols * MONO_ADVANCE), CODE_MAX_H / (Math.max(1, lines.length) * CODE_LINE)),
  );
}

/** Lays out one node; `connected` holds the names of its inputs that have an incoming edge. */
export function layoutNode(
  doc: GraphDocument,
  node: NodeInstance,
  connected: ReadonlySet<string>,
  context: LayoutContext = {},
): NodeLayout {
  const ports = nodePortsOf(doc, node, context.scope);
  const [x, y] = node.position;
  const w = NODE_WIDTH;
  let cy = y + HEADER_H;
  const outputs: PortLayout[] = [];
  const inputs: PortLayout[] = [];
  const widgets: WidgetLayout[] = [];
  const innerW = w - 2 * PAD;
  cy += 4;
  // the graph output's return value is what the preview shows; it is not a port to wire onwards
  const shownOutputs = node.type === OUTPUT_TYPE ? [] : ports.outputs;
  for (const out of shownOutputs) {
    const row = { x, y: cy, w, h: ROW_H };
    outputs.push({ name: out.name, side: 'out', type: out.type, row, socket: { x: x + w, y: cy + ROW_H / 2 } });
    cy += ROW_H;
  }
  let preview: Rect | null = null;
  const unknown = isPlaceholderNode(node);
  if (node.preview !== 'off' && ports.outputs.length > 0 && !unknown) {
    preview = { x: x + PAD, y: cy + 4, w: innerW, h: innerW };
    cy += innerW + 10;
  }
  for (const setting of nodeDefinition(node.type)?.settings ?? []) {
    const value = node.settings?.[setting.name] ?? setting.default;
    widgets.push({
      param: setting.name,
      kind: 'enum',
      target: 'setting',
      label: setting.label,
      rect: { x: x + PAD, y: cy + 2, w: innerW, h: ROW_H - 4 },
      spec: {},
      value,
      size: 1,
      setting,
    });
    cy += ROW_H;
  }
  for (const input of ports.inputs) {
    const value = node.params[input.name] ?? input.default;
    const type = shownType(input.type);
    const isConnected = connected.has(input.name);
    const socketed = input.connectable && type !== null;
    const kind = isConnected ? 'label' : widgetKindOf(input, value);
    if (kind === null) continue;
    const top = cy;
    const label = input.name;
    const base = {
      param: input.name,
      target: 'param' as const,
      label,
      spec: input.spec,
      value,
      size: vectorSize(input, value),
    };
    if (kind === 'vector' || kind === 'ramp') {
      // a label row, then the fields or the ramp bar on their own row
      widgets.push({
        ...base,
        kind,
        rect: { x: x + PAD, y: cy + ROW_H, w: innerW, h: kind === 'ramp' ? ROW_H + 4 : ROW_H - 4 },
      });
      cy += ROW_H * 2 + (kind === 'ramp' ? 8 : 0);
    } else {
      widgets.push({ ...base, kind, rect: { x: x + PAD, y: cy + 2, w: innerW, h: ROW_H - 4 } });
      cy += ROW_H;
    }
    if (socketed)
      inputs.push({
        name: input.name,
        side: 'in',
        type,
        row: { x, y: top, w, h: cy - top },
        socket: { x, y: top + ROW_H / 2 },
      });
  }
  let placeholder: NodeLayout['placeholder'] = null;
  if (unknown) {
    const rows = placeholderRows(node);
    placeholder = { rect: { x: x + PAD, y: cy + 4, w: innerW, h: placeholderBoxHeight(rows.length) }, rows };
    cy += placeholder.rect.h + 10;
  }
  let code: NodeLayout['code'] = null;
  const codeText = nodeCodeText(node);
  if (codeText) {
    const font = codeFontFor(codeText.text, innerW - 8);
    const lines = Math.max(1, codeText.text.split('\n').length);
    const h = Math.min(CODE_MAX_H, lines * font * CODE_LINE) + 8;
    const rect = { x: x + PAD, y: cy + 6, w: innerW, h };
    // only where Edit as code works (not the output, nor nodes that read the shader inputs)
    const button =
      codeText.editable || codeConversionProblem(node) !== null
        ? null
        : { x: rect.x + rect.w - 34, y: rect.y + 2, w: 32, h: 7 };
    code = { rect, text: codeText.text, font, editable: codeText.editable, button };
    cy += h + 12;
  }
  let inner: Rect | null = null;
  if (node.type === GROUP_TYPE) {
    // the frame takes the inner graph's proportions, within limits
    const bounds = node.group !== undefined ? context.innerBounds?.(node.group) : null;
    const aspect = bounds ? (bounds.h + 100) / Math.max(1, bounds.w + 100) : 0.5;
    const h = Math.max(GROUP_FRAME_MIN_H, Math.min(GROUP_FRAME_MAX_H, innerW * aspect));
    inner = { x: x + PAD, y: cy + 6, w: innerW, h };
    cy += h + 12;
  }
  const rect = { x, y, w, h: Math.max(cy + 6 - y, HEADER_H + 20) };
  const color = unknown && node.color === undefined ? PLACEHOLDER_COLOR : nodeColor(node);
  return {
    node,
    rect,
    header: { x, y, w, h: HEADER_H },
    title: nodeTitle(doc, node),
    color,
    outputs,
    inputs,
    widgets,
    preview,
    code,
    inner,
    placeholder,
  };
}

/** Lays out every node of a graph (root or group inner graph), keyed by node id. */
export function layoutGraph(
  doc: GraphDocument,
  nodes: readonly NodeInstance[],
  edges: readonly Edge[],
  previous?: ReadonlyMap<string, NodeLayout>,
  context: LayoutContext = {},
): Map<string, NodeLayout> {
  const connected = new Map<string, Set<string>>();
  for (const e of edges) {
    let set = connected.get(e.to.node);
    if (!set) connected.set(e.to.node, (set = new Set()));
    set.add(e.to.port);
  }
  const out = new Map<string, NodeLayout>();
  for (const node of nodes) {
    const set = connected.get(node.id) ?? new Set<string>();
    const old = previous?.get(node.id);
    // re-use the layout when neither the node nor its connected inputs changed (500-node graphs);
    // a group node also depends on its definition (ports) and its inner graph's extent (frame)
    const group =
      node.type === GROUP_TYPE && node.group !== undefined
        ? { def: doc.groups[node.group], bounds: context.innerBounds?.(node.group) ?? null }
        : null;
    // a placeholder's outputs come from the wires leaving it, which the connected set does not see
    if (
      old &&
      old.node === node &&
      !old.placeholder &&
      sameSet(connectedOf(old), set) &&
      sameGroup(groupOf.get(old) ?? null, group)
    )
      out.set(node.id, old);
    else {
      const l = withConnected(layoutNode(doc, node, set, context), set);
      if (group) groupOf.set(l, group);
      out.set(node.id, l);
    }
  }
  return out;
}

const connectedSets = new WeakMap<NodeLayout, ReadonlySet<string>>();
const groupOf = new WeakMap<NodeLayout, { readonly def: unknown; readonly bounds: Rect | null }>();
function sameGroup(
  a: { readonly def: unknown; readonly bounds: Rect | null } | null,
  b: { readonly def: unknown; readonly bounds: Rect | null } | null,
): boolean {
  if (a === null || b === null) return a === b;
  const r = a.bounds,
    q = b.bounds;
  return (
    a.def === b.def &&
    (r === q || (r !== null && q !== null && r.x === q.x && r.y === q.y && r.w === q.w && r.h === q.h))
  );
}
function withConnected(l: NodeLayout, set: ReadonlySet<string>): NodeLayout {
  connectedSets.set(l, set);
  return l;
}
function connectedOf(l: NodeLayout): ReadonlySet<string> {
  return connectedSets.get(l) ?? new Set();
}
function sameSet(a: ReadonlySet<string>, b: ReadonlySet<string>): boolean {
  if (a.size !== b.size) return false;
  for (const v of a) if (!b.has(v)) return false;
  return true;
}

/** The socket position of a node's port, or null when the node or port is absent. */
export function socketOf(
  layouts: ReadonlyMap<string, NodeLayout>,
  node: string,
  port: string,
  side: 'in' | 'out',
): PortLayout | null {
  const l = layouts.get(node);
  if (!l) return null;
  return (side === 'in' ? l.inputs : l.outputs).find((p) => p.name === port) ?? null;
}
