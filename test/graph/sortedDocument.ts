/** A document with every node and edge list sorted by id: equal for documents that differ only in list order. */
import type { GraphDocument } from '../../src/graph/types';

const byId = <T extends { id: string }>(list: readonly T[]) =>
  [...list].sort((a, b) => (a.id < b.id ? -1 : a.id > b.id ? 1 : 0));

export function sortedDocument(d: GraphDocument): GraphDocument {
  const groups = Object.fromEntries(
    Object.entries(d.groups).map(([id, g]) => [id, { ...g, nodes: byId(g.nodes), edges: byId(g.edges) }]),
  );
  return { ...d, nodes: byId(d.nodes), edges: byId(d.edges), groups };
}
