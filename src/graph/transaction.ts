/** Transactions: the unit of change (and of undo). Applying one is atomic. */
import type { GraphDocument } from './types';
import type { Operation, OperationContext, OperationError } from './operation';
import { applyOperation } from './applyOperation';

/** A list of operations applied together, e.g. one drag or one paste. */
export interface Transaction {
  readonly ops: readonly Operation[];
  /** What the user did, for menus ("Undo Move nodes"). */
  readonly label?: string;
  /** Who made it ('editor', 'undo', 'redo', 'remote', ...), so listeners can tell changes apart. */
  readonly origin?: string;
}

/** The new document and the transaction that undoes it, or (changing nothing) the original document and the first error. */
export type TransactionResult =
  | { readonly ok: true; readonly doc: GraphDocument; readonly inverse: Transaction }
  | { readonly ok: false; readonly doc: GraphDocument; readonly error: OperationError & { readonly op: number } };

/** Applies every operation in order; if one fails, none applies. */
export function applyTransaction(
  doc: GraphDocument,
  tr: Transaction,
  context: OperationContext = {},
): TransactionResult {
  let current = doc;
  const inverses: Operation[][] = [];
  const ops = Array.isArray(tr?.ops) ? tr.ops : [];
  for (let i = 0; i < ops.length; i++) {
    const result = applyOperation(current, ops[i], context);
    if (!result.ok)
      return {
        ok: false,
        doc,
        error: { ...result.error, message: `operation ${i + 1} of ${ops.length}: ${result.error.message}`, op: i },
      };
    current = result.doc;
    inverses.push(result.inverse);
  }
  const inverse: Transaction = {
    ops: inverses.reverse().flat(),
    ...(tr.label !== undefined ? { label: tr.label } : {}),
    ...(tr.origin !== undefined ? { origin: tr.origin } : {}),
  };
  return { ok: true, doc: current, inverse };
}
