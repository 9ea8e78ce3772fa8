/** EditorActions over the store: each tool request becomes one transaction of graph operations. */
import { newId } from '../graph/newId';
import type { Operation } from '../graph/operation';
import type { Scope } from '../graph/types';
import type { EditorStore } from '../session/EditorStore';
import type { EditorActions } from './tools/Tool';

/** Builds the tools' actions for a store and a scope (the root graph, or a group's inner graph). */
export function editorActions(
  store: EditorStore,
  scope: () => Scope,
  edgesOf: () => readonly { id: string }[],
): EditorActions {
  const run = (ops: Operation[], label: string) => store.dispatch({ ops, label });
  return {
    beginGesture: () => store.beginGesture(),
    endGesture: () => store.endGesture(),
    cancelGesture: () => store.cancelGesture(),
    setPositions: (positions) => {
      const s = scope();
      run(
        [...positions].map(([node, position]) => ({ kind: 'moveNode' as const, scope: s, node, position })),
        'Move nodes',
      );
    },
    connect: (from, to) => {
      const id = newId(
        edgesOf().map((e) => e.id),
        'e',
      );
      run([{ kind: 'connect', scope: scope(), edge: { id, from, to } }], 'Connect');
    },
    disconnect: (edge) => run([{ kind: 'disconnect', scope: scope(), edge }], 'Disconnect'),
    setParam: (node, name, value) => run([{ kind: 'setParam', scope: scope(), node, name, value }], 'Change parameter'),
    setSetting: (node, name, value) =>
      run([{ kind: 'setSetting', scope: scope(), node, name, value }], 'Change setting'),
  };
}
