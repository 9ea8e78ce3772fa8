import type { GraphDocument } from '../graph/types';

/** Whether a change altered structure (nodes, edges, code, settings, groups) rather than only values or positions. */
export function structureChanged(a: GraphDocument, b: GraphDocument): boolean {
  if (a.nodes.length !== b.nodes.length || a.edges !== b.edges || a.groups !== b.groups) return true;
  for (let i = 0; i < a.nodes.length; i++) {
    const x = a.nodes[i],
      y = b.nodes[i];
    if (x === y) continue;
    if (x.id !== y.id || x.type !== y.type || x.code !== y.code || x.settings !== y.settings || x.group !== y.group)
      return true;
  }
  return false;
}
