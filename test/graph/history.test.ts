import { describe, expect, it } from 'vitest';
import { UndoHistory } from '../../src/graph/history';
import { applyTransaction, type Transaction } from '../../src/graph/transaction';
import type { GraphDocument } from '../../src/graph/types';
import { ROOT } from '../../src/graph/scopeGraph';
import { node, noiseGraph } from './builders';

/** Applies and records a transaction, as an editor would. */
function commit(history: UndoHistory, d: GraphDocument, tr: Transaction): GraphDocument {
  const r = applyTransaction(d, tr);
  if (!r.ok) throw new Error(r.error.message);
  history.record(tr, r.inverse);
  return r.doc;
}

const move = (x: number): Transaction => ({
  ops: [{ kind: 'moveNode', scope: ROOT, node: 'noise', position: [x, 0] }],
  label: 'Move',
});
const xOf = (d: GraphDocument) => d.nodes.find((n) => n.id === 'noise')?.position[0];

describe('UndoHistory', () => {
  it('undoes and redoes steps in order', () => {
    const h = new UndoHistory();
    const d0 = noiseGraph();
    const d1 = commit(h, d0, { ops: [{ kind: 'addNode', scope: ROOT, node: node('v', 'input/value') }], label: 'Add' });
    const d2 = commit(h, d1, move(50));
    expect(h.canUndo).toBe(true);
    expect(h.canRedo).toBe(false);
    expect(h.undoLabel()).toBe('Move');
    const u1 = h.undo(d2)!;
    expect(u1).toEqual(d1);
    const u0 = h.undo(u1)!;
    expect(u0).toEqual(d0);
    expect(h.undo(u0)).toBeNull();
    expect(h.canRedo).toBe(true);
    expect(h.redo(u0)).toEqual(d1);
    expect(h.redo(d1)).toEqual(d2);
    expect(h.redo(d2)).toBeNull();
  });

  it('a new step clears redo', () => {
    const h = new UndoHistory();
    const d1 = commit(h, noiseGraph(), move(10));
    const u = h.undo(d1)!;
    commit(h, u, move(20));
    expect(h.canRedo).toBe(false);
  });

  it('squash merges a drag into one step', () => {
    const h = new UndoHistory();
    const d0 = commit(h, noiseGraph(), { ops: [{ kind: 'relabel', scope: ROOT, node: 'noise', label: 'N' }] });
    h.mark();
    let d = d0;
    for (const x of [10, 20, 30, 40]) d = commit(h, d, move(x));
    h.squash('Drag');
    expect(xOf(d)).toBe(40);
    expect(h.undoLabel()).toBe('Drag');
    const back = h.undo(d)!;
    expect(back).toEqual(d0);
    expect(h.redo(back)).toEqual(d);
    // The relabel before the mark is still its own step.
    expect(h.undo(h.undo(d)!)!.nodes[1].label).toBeUndefined();
  });

  it('bail reverts to the mark and forgets the gesture', () => {
    const h = new UndoHistory();
    const d0 = commit(h, noiseGraph(), move(5));
    h.mark();
    let d = d0;
    for (const x of [10, 20]) d = commit(h, d, move(x));
    const reverted = h.bail(d);
    expect(reverted).toEqual(d0);
    expect(h.undo(reverted!)).toEqual(noiseGraph());
    expect(h.canUndo).toBe(false);
  });

  it('bail() without a document hands back the reverting transaction', () => {
    const h = new UndoHistory();
    const d0 = noiseGraph();
    h.mark();
    const d = commit(h, commit(h, d0, move(1)), move(2));
    const tr = h.bail();
    expect(tr).not.toBeNull();
    const r = applyTransaction(d, tr!);
    expect(r.ok && r.doc).toEqual(d0);
    expect(h.canUndo).toBe(false);
    expect(h.bail()).toBeNull();
  });

  it('keeps at most `limit` steps', () => {
    const h = new UndoHistory({ limit: 3 });
    let d = noiseGraph();
    for (const x of [1, 2, 3, 4, 5]) d = commit(h, d, move(x));
    let steps = 0;
    for (let u = h.undo(d); u; u = h.undo(u)) {
      steps++;
      d = u;
    }
    expect(steps).toBe(3);
    expect(xOf(d)).toBe(2);
  });

  it('ignores empty transactions', () => {
    const h = new UndoHistory();
    h.record({ ops: [] }, { ops: [] });
    expect(h.canUndo).toBe(false);
  });
});

describe('UndoHistory: a step that no longer applies', () => {
  it('returns null and drops the step so earlier ones stay reachable', () => {
    const h = new UndoHistory();
    const d0 = noiseGraph();
    const d1 = commit(h, d0, move(10));
    const d2 = commit(h, d1, { ops: [{ kind: 'addNode', scope: ROOT, node: node('v', 'input/value') }] });
    // The node the last step added disappears outside the history.
    const changed = applyTransaction(d2, { ops: [{ kind: 'removeNode', scope: ROOT, node: 'v' }] });
    if (!changed.ok) throw new Error(changed.error.message);
    expect(h.undo(changed.doc)).toBeNull();
    expect(h.undo(changed.doc)).toEqual(d0);
  });
});
