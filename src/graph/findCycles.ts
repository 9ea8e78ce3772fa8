/** Cycle finding for directed graphs given as ids and successor lists. */

/**
 * One cycle per strongly connected component that has one (a self-loop counts), as
 * the ids along it in edge order, starting at the component's first id in `ids` order.
 * Iterative (Tarjan's algorithm with an explicit stack), so long chains cannot overflow.
 */
export function findCycles(ids: readonly string[], successors: (id: string) => readonly string[]): string[][] {
  const index = new Map<string, number>();
  const low = new Map<string, number>();
  const onStack = new Set<string>();
  const stack: string[] = [];
  const components: string[][] = [];
  let counter = 0;
  for (const root of ids) {
    if (index.has(root)) continue;
    const work: { id: string; next: number; succ: readonly string[] }[] = [];
    const enter = (id: string) => {
      index.set(id, counter);
      low.set(id, counter);
      counter++;
      stack.push(id);
      onStack.add(id);
      work.push({ id, next: 0, succ: successors(id) });
    };
    enter(root);
    while (work.length > 0) {
      const frame = work[work.length - 1];
      if (frame.next < frame.succ.length) {
        const w = frame.succ[frame.next++];
        if (!index.has(w)) enter(w);
        else if (onStack.has(w)) low.set(frame.id, Math.min(low.get(frame.id)!, index.get(w)!));
        continue;
      }
      work.pop();
      const parent = work[work.length - 1];
      if (parent) low.set(parent.id, Math.min(low.get(parent.id)!, low.get(frame.id)!));
      if (low.get(frame.id) === index.get(frame.id)) {
        const component: string[] = [];
        let w: string;
        do {
          w = stack.pop()!;
          onStack.delete(w);
          component.push(w);
        } while (w !== frame.id);
        components.push(component);
      }
    }
  }
  const order = new Map(ids.map((id, i) => [id, i]));
  const cycles: string[][] = [];
  for (const component of components) {
    const members = new Set(component);
    const start = component.reduce((a, b) => ((order.get(a) ?? 0) <= (order.get(b) ?? 0) ? a : b));
    if (component.length === 1 && !successors(start).includes(start)) continue;
    cycles.push(shortestCycle(start, members, successors));
  }
  return cycles.sort((a, b) => (order.get(a[0]) ?? 0) - (order.get(b[0]) ?? 0));
}

/** The shortest path from `start` back to itself inside one component (breadth-first). */
function shortestCycle(
  start: string,
  members: ReadonlySet<string>,
  successors: (id: string) => readonly string[],
): string[] {
  const previous = new Map<string, string>();
  const queue = [start];
  for (let head = 0; head < queue.length; head++) {
    const id = queue[head];
    for (const w of successors(id)) {
      if (!members.has(w)) continue;
      if (w === start) {
        const path = [id];
        for (let p = previous.get(id); p !== undefined; p = previous.get(p)) path.push(p);
        return path.reverse();
      }
      if (!previous.has(w) && w !== start) {
        previous.set(w, id);
        queue.push(w);
      }
    }
  }
  return [start];
}
