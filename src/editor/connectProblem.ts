import type { Edge, PortRef } from '../graph/types';
import { portCompatible } from '../graph/portCompatible';
import type { NodeLayout } from './layout';

/** Why a wire from `from` to `to` is not allowed in a graph (its layouts and edges), or null. */
export function connectProblem(
  layouts: ReadonlyMap<string, NodeLayout>,
  edges: readonly Edge[],
  from: PortRef,
  to: PortRef,
): string | null {
  if (from.node === to.node) return 'a node cannot feed itself';
  const out = layouts.get(from.node)?.outputs.find((p) => p.name === from.port);
  const inp = layouts.get(to.node)?.inputs.find((p) => p.name === to.port);
  if (!out || !inp) return 'no such port';
  if (!portCompatible(out.type, inp.type)) return `a ${out.type} cannot feed a ${inp.type} input`;
  if (reaches(edges, to.node, from.node)) return 'that wire would make a cycle';
  return null;
}

/** Whether `target` is downstream of `start` (following edges forward). */
function reaches(edges: readonly Edge[], start: string, target: string): boolean {
  const next = new Map<string, string[]>();
  for (const e of edges) next.set(e.from.node, [...(next.get(e.from.node) ?? []), e.to.node]);
  const stack = [start];
  const seen = new Set<string>();
  while (stack.length) {
    const n = stack.pop()!;
    if (n === target) return true;
    if (seen.has(n)) continue;
    seen.add(n);
    stack.push(...(next.get(n) ?? []));
  }
  return false;
}
