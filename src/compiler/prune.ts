/** Pruning: only what a target depends on is compiled. */
import { incomingOf, type IndexedGraph } from './indexedGraph';

/** The nodes `starts` depend on (the starts included), following edges upstream. */
export function upstream(graph: IndexedGraph, starts: Iterable<string>): Set<string> {
  const seen = new Set<string>();
  const stack: string[] = [];
  for (const id of starts) {
    if (graph.byId.has(id) && !seen.has(id)) {
      seen.add(id);
      stack.push(id);
    }
  }
  while (stack.length) {
    const id = stack.pop() as string;
    const incoming = incomingOf(graph, id);
    for (let e = 0; e < incoming.length; e++) {
      const from = incoming[e].from.node;
      if (!seen.has(from) && graph.byId.has(from)) {
        seen.add(from);
        stack.push(from);
      }
    }
  }
  return seen;
}
