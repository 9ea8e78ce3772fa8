/**
 * What genType stands for on each generic node of a graph, so a port label says "vec3"
 * where the compiler will use a vec3, not the GLSL term "genType". The rule is the
 * compiler's, and so is its code (compiler/typecheck.ts): the widest type wired into the
 * node's genType inputs, float when none is wired.
 */
import { genTypeOfWidth, genTypeWidth } from '../compiler/typecheck';
import type { Edge } from '../graph/types';
import type { NodeLayout, ShownType } from './layout';

type Concrete = Exclude<ShownType, 'genType'>;

const cache = new WeakMap<readonly Edge[], WeakMap<ReadonlyMap<string, NodeLayout>, Map<string, Concrete>>>();

/** The concrete type of genType on node `id` (null when it has no genType port). */
export function shownGenType(
  id: string,
  layouts: ReadonlyMap<string, NodeLayout>,
  edges: readonly Edge[],
): Concrete | null {
  let byLayouts = cache.get(edges);
  if (!byLayouts) cache.set(edges, (byLayouts = new WeakMap()));
  let known = byLayouts.get(layouts);
  if (!known) byLayouts.set(layouts, (known = new Map()));
  return resolve(id, layouts, edges, known, new Set());
}

function resolve(
  id: string,
  layouts: ReadonlyMap<string, NodeLayout>,
  edges: readonly Edge[],
  known: Map<string, Concrete>,
  visiting: Set<string>,
): Concrete | null {
  const l = layouts.get(id);
  if (!l || ![...l.inputs, ...l.outputs].some((p) => p.type === 'genType')) return null;
  const hit = known.get(id);
  if (hit) return hit;
  if (visiting.has(id)) return 'float'; // a cycle: the compiler reports it; the label needs only an answer
  visiting.add(id);
  let widest = 0;
  for (const e of edges) {
    if (e.to.node !== id || l.inputs.find((p) => p.name === e.to.port)?.type !== 'genType') continue;
    const from = layouts.get(e.from.node)?.outputs.find((p) => p.name === e.from.port);
    if (!from) continue;
    const type = from.type === 'genType' ? resolve(e.from.node, layouts, edges, known, visiting) : from.type;
    widest = Math.max(widest, genTypeWidth(type ?? 'float'));
  }
  visiting.delete(id);
  const type = genTypeOfWidth(widest);
  known.set(id, type);
  return type;
}
