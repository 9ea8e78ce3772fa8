/** Orders and type-checks a set of nodes of one graph, reporting cycles and graph problems once. */
import type { Compilation } from './compilation';
import { topologicalOrder } from './order';
import type { IndexedGraph } from './indexedGraph';
import { typecheck, type TypeState } from './typecheck';

/** Type state of one graph plus what was already reported about it. */
export interface CheckedScope extends TypeState {
  readonly graph: IndexedGraph;
  /** Group instance path diagnostics name ([] for the root). */
  readonly path: readonly string[];
  readonly reported: Set<string>;
}

/** A fresh state for `graph`. */
export function checkedScope(graph: IndexedGraph, path: readonly string[]): CheckedScope {
  return { graph, path, typed: new Map(), failed: new Set(), reported: new Set() };
}

/** Orders `set` topologically and types it; returns the order (nodes on cycles left out). */
export function checkScope(
  c: Compilation,
  scope: CheckedScope,
  set: ReadonlySet<string>,
  sorted?: Parameters<typeof topologicalOrder>[2],
): readonly string[] {
  const { graph, path, reported } = scope;
  graph.problems.forEach((problem, i) => {
    const key = `problem:${i}`;
    if (reported.has(key) || !problem.nodes.some((id) => set.has(id))) return;
    reported.add(key);
    c.diagnostics.push({ ...problem.diagnostic, path });
  });
  const { order, cycles } = topologicalOrder(graph, set, sorted);
  for (const cycle of cycles) {
    const key = `cycle:${cycle.join('>')}`;
    if (reported.has(key)) continue;
    reported.add(key);
    const text = [...cycle, cycle[0]].map((id) => `"${id}"`).join(' -> ');
    for (const id of cycle) {
      scope.failed.add(id);
      c.error({
        code: 'cycle',
        node: id,
        path,
        jsonPath: [...graph.jsonBase, 'nodes', graph.nodeIndex(id)],
        message: `nodes ${text} form a cycle: a node cannot depend on its own output; delete one of these edges`,
      });
    }
  }
  typecheck(graph, order, path, scope, c.diagnostics);
  return order;
}
