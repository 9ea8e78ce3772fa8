/**
 * The editor's document state: the current immutable document, changed only by
 * transactions (src/graph), with undo history. A gesture (a drag, a slider move, typing in
 * a code node) is one undo step: mark at its start, squash at its end, bail on Escape.
 * Read-only, it refuses every transaction, whoever dispatches it (tools, widgets, code
 * edits, the embed API). Listeners hear every change: the new and the previous document
 * and why it changed (ChangeOrigin).
 */
import { applyTransaction, type Transaction } from '../graph/transaction';
import type { OperationContext } from '../graph/operation';
import type { PortResolver } from '../graph/portResolver';
import type { GraphDocument } from '../graph/types';
import { UndoHistory } from '../graph/UndoHistory';
import { nodePortsOf } from './nodePorts';

/** Why a change was made, for listeners (autosave, previews, view). */
export type ChangeOrigin = 'edit' | 'undo' | 'redo' | 'bail' | 'load';

/** A change listener: the new and the previous document, and why it changed (not the transaction: undo, redo and load have none). */
export type StoreListener = (doc: GraphDocument, prev: GraphDocument, origin: ChangeOrigin) => void;

/** Port types for the graph layer's connect checks, from the same resolver the editor draws with. */
export const editorPortResolver: PortResolver = (node, scope, doc) => {
  const ports = nodePortsOf(doc, node, scope);
  return {
    inputs: ports.inputs.map((i) => ({ name: i.name, type: i.type, connectable: i.connectable })),
    outputs: ports.outputs,
  };
};

export class EditorStore {
  private current: GraphDocument;
  private readonly history = new UndoHistory();
  private readonly listeners = new Set<StoreListener>();
  private readonly context: OperationContext = { resolvePorts: editorPortResolver };
  private gestureDepth = 0;
  /** The last refused transaction's message (shown in the status bar). */
  lastError: string | null = null;

  /** Every transaction is refused (createEditor's readOnly option). */
  readonly readOnly: boolean;

  constructor(doc: GraphDocument, options: { readonly readOnly?: boolean } = {}) {
    this.current = doc;
    this.readOnly = options.readOnly ?? false;
  }

  get doc(): GraphDocument {
    return this.current;
  }

  subscribe(listener: StoreListener): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  private emit(prev: GraphDocument, origin: ChangeOrigin): void {
    for (const l of this.listeners) l(this.current, prev, origin);
  }

  /** Applies a transaction; false (and lastError) when the graph layer refuses it, changing nothing. */
  dispatch(tr: Transaction): boolean {
    if (this.readOnly) {
      this.lastError = 'this editor is read-only';
      return false;
    }
    if (tr.ops.length === 0) return true;
    const result = applyTransaction(this.current, { origin: 'editor', ...tr }, this.context);
    if (!result.ok) {
      this.lastError = result.error.message;
      return false;
    }
    this.lastError = null;
    const prev = this.current;
    this.current = result.doc;
    this.history.record(tr, result.inverse);
    this.emit(prev, 'edit');
    return true;
  }

  /** Starts a gesture: everything until endGesture becomes one undo step. Nests. */
  beginGesture(): void {
    if (this.gestureDepth++ === 0) this.history.mark();
  }

  /** Ends a gesture, squashing its transactions into one undo step. */
  endGesture(label?: string): void {
    if (this.gestureDepth === 0) return;
    if (--this.gestureDepth === 0) this.history.squash(label);
  }

  /** Abandons the gesture: the document goes back to what it was at beginGesture. */
  cancelGesture(): void {
    if (this.gestureDepth === 0) return;
    this.gestureDepth = 0;
    const undo = this.history.bail();
    if (undo) this.applyInverse(undo, 'bail');
  }

  get inGesture(): boolean {
    return this.gestureDepth > 0;
  }

  private applyInverse(tr: Transaction, origin: ChangeOrigin): boolean {
    const result = applyTransaction(this.current, tr, this.context);
    if (!result.ok) {
      this.lastError = result.error.message;
      return false;
    }
    const prev = this.current;
    this.current = result.doc;
    this.emit(prev, origin);
    return true;
  }

  undo(): boolean {
    if (this.gestureDepth > 0) this.endGesture();
    const step = this.history.undo(this.current, this.context);
    if (!step) return false;
    const prev = this.current;
    this.current = step;
    this.emit(prev, 'undo');
    return true;
  }

  redo(): boolean {
    const step = this.history.redo(this.current, this.context);
    if (!step) return false;
    const prev = this.current;
    this.current = step;
    this.emit(prev, 'redo');
    return true;
  }

  get canUndo(): boolean {
    return this.history.canUndo;
  }

  get canRedo(): boolean {
    return this.history.canRedo;
  }

  /** Replaces the whole document (open a file, an example): a fresh history. */
  load(doc: GraphDocument): void {
    const prev = this.current;
    this.current = doc;
    this.history.clear();
    this.gestureDepth = 0;
    this.emit(prev, 'load');
  }
}
