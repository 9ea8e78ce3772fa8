/**
 * How deep group definitions nest: a group holding no groups is 1 deep, one holding a
 * 1-deep group is 2, and so on. Iterative, so a hostile document nesting 100,000 groups
 * cannot overflow the stack; a group that contains itself counts the cycle once.
 */
import type { GraphDocument } from './types';
import { GROUP_TYPE } from './types';
import { groupDefinition } from './scopeGraph';

/** How deep groups may nest: far beyond what anyone draws, and shallow enough for the recursive passes of the compiler and the editor. */
export const MAX_GROUP_DEPTH = 64;

const cache = new WeakMap<GraphDocument, { readonly id: string; readonly depth: number } | null>();

/** The definitions each group instance in definition `id` refers to (existing ones, each once). */
function innerGroups(doc: GraphDocument, id: string): string[] {
  const out: string[] = [];
  for (const node of groupDefinition(doc, id)?.nodes ?? []) {
    if (
      node.type === GROUP_TYPE &&
      node.group !== undefined &&
      groupDefinition(doc, node.group) &&
      !out.includes(node.group)
    )
      out.push(node.group);
  }
  return out;
}

/** The most deeply nesting group definition and its depth; null when the document has no groups. Cached per (immutable) document. */
export function deepestGroup(doc: GraphDocument): { readonly id: string; readonly depth: number } | null {
  const hit = cache.get(doc);
  if (hit !== undefined) return hit;
  const depth = new Map<string, number>();
  const onStack = new Set<string>();
  let deepest: { id: string; depth: number } | null = null;
  for (const start of Object.keys(doc.groups)) {
    if (depth.has(start)) continue;
    const work: { id: string; children: string[]; next: number }[] = [
      { id: start, children: innerGroups(doc, start), next: 0 },
    ];
    onStack.add(start);
    while (work.length) {
      const top = work[work.length - 1];
      if (top.next < top.children.length) {
        const child = top.children[top.next++];
        if (!depth.has(child) && !onStack.has(child)) {
          onStack.add(child);
          work.push({ id: child, children: innerGroups(doc, child), next: 0 });
        }
        continue;
      }
      work.pop();
      onStack.delete(top.id);
      let below = 0;
      for (const c of top.children) below = Math.max(below, depth.get(c) ?? 0);
      depth.set(top.id, 1 + below);
      if (!deepest || 1 + below > deepest.depth) deepest = { id: top.id, depth: 1 + below };
    }
  }
  cache.set(doc, deepest);
  return deepest;
}
