/** Document-wide properties: the saved view and the name. */
import * as v from 'valibot';
import type { GraphDocument, ViewState } from './types';
import { ViewSchema } from './schema';
import { applied, failed, type OperationResult } from './operationResult';

/** Sets (or clears) the saved editor view. */
export function setView(doc: GraphDocument, view: ViewState | undefined): OperationResult {
  if (view !== undefined && !v.is(ViewSchema, view))
    return failed('invalid-value', 'cannot set the view: it needs finite x and y and a positive zoom');
  const { view: old, ...rest } = doc;
  return applied(view === undefined ? rest : { ...rest, view }, [{ kind: 'setView', view: old }]);
}

/** Sets (or clears) the document name. */
export function renameDocument(doc: GraphDocument, name: string | undefined): OperationResult {
  if (name !== undefined && typeof name !== 'string')
    return failed('invalid-value', 'cannot rename the document: the name must be a string');
  const { name: old, ...rest } = doc;
  return applied(name === undefined ? rest : { ...rest, name }, [{ kind: 'rename', name: old }]);
}
