/** Document-wide properties: the saved view, the name and the mesh. */
import * as v from 'valibot';
import type { DocumentMesh, GraphDocument, ViewState } from './types';
import { DocumentMeshSchema, ViewSchema } from './schema';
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

/** Sets (or clears) the document's mesh reference and its texture transform. */
export function setMesh(doc: GraphDocument, mesh: DocumentMesh | undefined): OperationResult {
  if (mesh !== undefined) {
    const checked = v.safeParse(DocumentMeshSchema, mesh);
    if (!checked.success)
      return failed(
        'invalid-value',
        `cannot set the mesh: ${checked.issues.map((i) => `${v.getDotPath(i) ?? 'mesh'}: ${i.message}`).join('; ')}`,
      );
  }
  const { mesh: old, ...rest } = doc;
  return applied(mesh === undefined ? rest : { ...rest, mesh }, [{ kind: 'setMesh', mesh: old }]);
}
