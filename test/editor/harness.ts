/** A browser-free editor harness for tool tests: a small document, its layout and a recording EditorActions. */
import { connectProblem } from '../../src/editor/connectProblem';
import type { GraphDocument, NodeInstance, ParamValue, PortRef } from '../../src/graph/types';
import type { Camera } from '../../src/editor/camera';
import { screenToWorld } from '../../src/editor/camera';
import type { Point } from '../../src/editor/geometry';
import { hitTest } from '../../src/editor/hitTest';
import { layoutGraph, type NodeLayout } from '../../src/editor/layout';
import type { EditorActions, ToolContext, ToolPointer } from '../../src/editor/tools/Tool';

export const NOISE_CODE = 'float wave(vec3 p, float scale) {\n  return sin(p.x * scale);\n}';
export const TINT_CODE = 'vec3 tint(float x, vec3 color) {\n  return color * x;\n}';

export function codeNode(
  id: string,
  code: string,
  x: number,
  y: number,
  params: Record<string, ParamValue> = {},
): NodeInstance {
  return { id, type: 'code', code, position: [x, y], params };
}

export function makeDoc(nodes: NodeInstance[], edges: GraphDocument['edges'] = []): GraphDocument {
  return { format: 'texgraph/1', nodes, edges, groups: {} };
}

/** A recorded call on the actions. */
export type Call = [string, ...unknown[]];

export class Harness implements ToolContext {
  cam: Camera = { x: 0, y: 0, zoom: 1, width: 1000, height: 800 };
  sel = new Set<string>();
  calls: Call[] = [];
  palette: unknown[] = [];
  edits: unknown[] = [];
  notices: [string, string][] = [];
  private laid: Map<string, NodeLayout>;
  private gestureStart: GraphDocument | null = null;

  constructor(public doc: GraphDocument) {
    this.laid = layoutGraph(doc, doc.nodes, doc.edges);
  }

  private apply(doc: GraphDocument): void {
    this.doc = doc;
    this.laid = layoutGraph(doc, doc.nodes, doc.edges, this.laid);
  }

  readonly actions: EditorActions = {
    beginGesture: () => {
      this.calls.push(['begin']);
      this.gestureStart = this.doc;
    },
    endGesture: () => {
      this.calls.push(['end']);
      this.gestureStart = null;
    },
    cancelGesture: () => {
      this.calls.push(['cancel']);
      if (this.gestureStart) this.apply(this.gestureStart);
      this.gestureStart = null;
    },
    setPositions: (pos) => {
      this.calls.push(['setPositions', new Map(pos)]);
      this.apply({
        ...this.doc,
        nodes: this.doc.nodes.map((n) => (pos.has(n.id) ? { ...n, position: pos.get(n.id)! } : n)),
      });
    },
    connect: (from: PortRef, to: PortRef) => {
      this.calls.push(['connect', from, to]);
      const edges = this.doc.edges.filter((e) => !(e.to.node === to.node && e.to.port === to.port));
      this.apply({ ...this.doc, edges: [...edges, { id: `e${this.doc.edges.length + 1}`, from, to }] });
    },
    disconnect: (id: string) => {
      this.calls.push(['disconnect', id]);
      this.apply({ ...this.doc, edges: this.doc.edges.filter((e) => e.id !== id) });
    },
    setParam: (node, param, value) => {
      this.calls.push(['setParam', node, param, value]);
      this.apply({
        ...this.doc,
        nodes: this.doc.nodes.map((n) => (n.id === node ? { ...n, params: { ...n.params, [param]: value } } : n)),
      });
    },
    setSetting: (node, name, value) => {
      this.calls.push(['setSetting', node, name, value]);
    },
  };

  readonly ui = {
    openPalette: (...args: unknown[]) => void this.palette.push(args),
    editWidget: (...args: unknown[]) => void this.edits.push(args),
    hover: () => {},
    notify: (message: string, kind: string) => void this.notices.push([message, kind]),
  };

  camera(): Camera {
    return this.cam;
  }
  setCamera(c: Camera): void {
    this.cam = c;
  }
  layouts(): ReadonlyMap<string, NodeLayout> {
    return this.laid;
  }
  hit(world: Point) {
    return hitTest(
      this.laid,
      this.doc.nodes.map((n) => n.id),
      this.doc.edges,
      world,
      this.cam.zoom,
    );
  }
  selection(): ReadonlySet<string> {
    return this.sel;
  }
  setSelection(ids: Iterable<string>): void {
    this.sel = new Set(ids);
  }
  edgesInto(node: string, port: string) {
    return this.doc.edges.filter((e) => e.to.node === node && e.to.port === port);
  }
  connectProblem(from: PortRef, to: PortRef): string | null {
    return connectProblem(this.laid, this.doc.edges, from, to);
  }

  redraw(): void {}

  /** A pointer event at a screen point. */
  at(screen: Point, extra: Partial<ToolPointer> = {}): ToolPointer {
    return {
      screen,
      world: screenToWorld(this.cam, screen),
      button: 0,
      shift: false,
      ctrl: false,
      alt: false,
      time: 0,
      ...extra,
    };
  }
}
