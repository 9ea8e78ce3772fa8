/**
 * Evaluation order: topological, ties broken by node id (plain code-unit order, which is
 * what Array.prototype.sort() without a comparator uses: locale-independent), so the same
 * structure always gives the same order whatever the order of the JSON arrays.
 */
import { incomingOf, type IndexedGraph } from './indexedGraph';

/** The order of `set` and the cycles that prevent ordering the rest. */
export interface Ordering {
  readonly order: readonly string[];
  /** Each cycle as node ids in edge direction, starting at its smallest id. */
  readonly cycles: readonly (readonly string[])[];
}

/**
 * Orders the nodes of `set` so every node comes after the nodes feeding it. `sorted` may
 * pass `set` already sorted by id with each id's rank (the caller numbers nodes that way).
 */
export function topologicalOrder(
  graph: IndexedGraph,
  set: ReadonlySet<string>,
  sorted?: { readonly ids: readonly string[]; readonly rank: ReadonlyMap<string, number> },
): Ordering {
  const ids = sorted?.ids ?? [...set].sort();
  let rank = sorted?.rank;
  if (!rank) {
    const map = new Map<string, number>();
    for (let i = 0; i < ids.length; i++) map.set(ids[i], i);
    rank = map;
  }
  // Work on ranks: the heap then compares small integers, and rank order is id order.
  const pending = new Int32Array(ids.length);
  const downstream: number[][] = new Array<number[]>(ids.length);
  for (let i = 0; i < ids.length; i++) {
    const incoming = graph.incoming.get(ids[i]);
    if (!incoming) continue;
    for (let e = 0; e < incoming.length; e++) {
      const from = rank.get(incoming[e].from.node);
      if (from === undefined) continue;
      pending[i]++;
      (downstream[from] ??= []).push(i);
    }
  }
  const ready = new MinHeap();
  for (let i = 0; i < ids.length; i++) if (pending[i] === 0) ready.push(i);
  const order: string[] = [];
  while (ready.size) {
    const i = ready.pop();
    order.push(ids[i]);
    const next = downstream[i];
    if (next) for (const j of next) if (--pending[j] === 0) ready.push(j);
  }
  if (order.length === ids.length) return { order, cycles: [] };
  return {
    order,
    cycles: findCycles(
      graph,
      ids.filter((_, i) => pending[i] > 0),
    ),
  };
}

/** Cycles among nodes that could not be ordered (each such node is on or behind a cycle). */
function findCycles(graph: IndexedGraph, stuck: readonly string[]): string[][] {
  const inStuck = new Set(stuck);
  const done = new Set<string>();
  const cycles: string[][] = [];
  for (const start of stuck) {
    if (done.has(start)) continue;
    // Walk upstream until a node repeats: every stuck node has a stuck predecessor.
    const trail: string[] = [];
    const position = new Map<string, number>();
    let id: string | undefined = start;
    while (id !== undefined && !position.has(id) && !done.has(id)) {
      position.set(id, trail.length);
      trail.push(id);
      id = incomingOf(graph, id)
        .map((e) => e.from.node)
        .filter((n) => inStuck.has(n))
        .sort()[0];
    }
    if (id !== undefined && position.has(id)) {
      const cycle = trail.slice(position.get(id)).reverse();
      const first = cycle.indexOf([...cycle].sort()[0]);
      cycles.push([...cycle.slice(first), ...cycle.slice(0, first)]);
    }
    for (const t of trail) done.add(t);
  }
  return cycles;
}

class MinHeap {
  private readonly items: number[] = [];
  get size(): number {
    return this.items.length;
  }
  push(value: number): void {
    const a = this.items;
    a.push(value);
    let i = a.length - 1;
    while (i > 0) {
      const parent = (i - 1) >> 1;
      if (a[parent] <= value) break;
      a[i] = a[parent];
      i = parent;
    }
    a[i] = value;
  }
  pop(): number {
    const a = this.items;
    const top = a[0];
    const last = a.pop() as number;
    if (a.length) {
      let i = 0;
      for (;;) {
        const l = 2 * i + 1;
        if (l >= a.length) break;
        const r = l + 1;
        const c = r < a.length && a[r] < a[l] ? r : l;
        if (a[c] >= last) break;
        a[i] = a[c];
        i = c;
      }
      a[i] = last;
    }
    return top;
  }
}
