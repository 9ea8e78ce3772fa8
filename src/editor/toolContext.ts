/**
 * What the pointer tools see of the graph editor (tools/Tool.ts, ToolContext): the graph
 * under the pointer when they start, in its units, with its selection and operations.
 * While a gesture runs the group frames hold still (Scene.freeze), so a node dragged to
 * a group's edge does not move the frame under the pointer.
 */
import type { EditorStore } from '../session/EditorStore';
import type { Edge, NodeInstance, PortRef, Scope } from '../graph/types';
import type { Camera } from './camera';
import { editorActions } from './editorActions';
import type { Point } from './geometry';
import type { Hit } from './hitTest';
import type { NodeSelection } from './NodeSelection';
import type { Scene } from './scopes/Scene';
import type { ScopePath } from './scopes/scopePath';
import type { EditorActions, EditorUi, ToolContext } from './tools/Tool';

/** What the tool context uses of the graph editor (Editor implements it). */
export interface ToolHost {
  readonly store: EditorStore;
  readonly scene: Scene;
  readonly camera: Camera;
  readonly selected: NodeSelection;
  /** The graph a tool works in (ToolTarget). */
  readonly toolPath: ScopePath;
  setCamera(c: Camera): void;
  setSelection(ids: Iterable<string>, active: string | null | undefined, path: ScopePath): void;
  hitAt(world: Point, path: ScopePath): Hit;
  graphAt(path: ScopePath): { readonly nodes: readonly NodeInstance[]; readonly edges: readonly Edge[] };
  scopeOf(path: ScopePath): Scope;
  connectProblem(from: PortRef, to: PortRef, path: ScopePath): string | null;
  redraw(): void;
}

export function toolContext(host: ToolHost, ui: EditorUi): ToolContext {
  const path = () => host.toolPath;
  return {
    camera: () => host.scene.convert(host.camera, path()),
    setCamera: (c) => host.setCamera(c),
    layouts: () => host.scene.layouts(path()),
    hit: (world) => host.hitAt(world, path()),
    selection: () => host.selected.in(path()),
    setSelection: (ids, active) => host.setSelection(ids, active, path()),
    actions: frozenDuringGestures(
      host,
      editorActions(
        host.store,
        () => host.scopeOf(path()),
        () => host.graphAt(path()).edges,
      ),
    ),
    ui,
    edgesInto: (node, port) => host.graphAt(path()).edges.filter((e) => e.to.node === node && e.to.port === port),
    connectProblem: (from, to) => host.connectProblem(from, to, path()),
    redraw: () => host.redraw(),
  };
}

/** Tools' actions whose gestures hold the group frames still; at the end the camera is placed again in the frames as they are now. */
function frozenDuringGestures(host: ToolHost, actions: EditorActions): EditorActions {
  const thaw = () => {
    host.scene.freeze(false);
    host.setCamera(host.camera);
  };
  return {
    ...actions,
    beginGesture: () => {
      host.scene.freeze(true);
      actions.beginGesture();
    },
    endGesture: () => {
      actions.endGesture();
      if (!host.store.inGesture) thaw();
    },
    cancelGesture: () => {
      actions.cancelGesture();
      thaw();
    },
  };
}
