/** Applying one operation: the new document and the operations that undo it, or an error value. */
import type { GraphDocument } from './types';
import type { Operation, OperationContext } from './operation';
import { addNode, moveNode, removeNode } from './nodeOperations';
import { addEdge, connect, disconnect } from './edgeOperations';
import { recolour, relabel, replaceNode, setCode, setParam, setPreview, setSetting } from './nodeProperties';
import { addGroup, removeGroup, renameGroup } from './groupDefinitions';
import { groupNodes } from './groupNodes';
import { ungroupNode } from './ungroupNode';
import {
  addInterfacePort,
  moveInterfacePort,
  removeInterfacePort,
  renameInterfacePort,
  replaceGroup,
} from './interfaceOperations';
import { renameDocument, setMesh, setView } from './documentProperties';
import { failed, type OperationResult } from './operationResult';

export type { OperationResult } from './operationResult';

/** Applies one operation; never throws, a bad operation (missing node, clashing id, ...) gives `{ ok: false, error }`. */
export function applyOperation(doc: GraphDocument, op: Operation, context: OperationContext = {}): OperationResult {
  try {
    return dispatch(doc, op, context);
  } catch (error) {
    // Only a malformed operation object (wrong field types from untyped callers) gets here.
    return failed(
      'invalid-operation',
      `cannot apply ${describe(op)}: ${error instanceof Error ? error.message : String(error)}`,
    );
  }
}

function dispatch(doc: GraphDocument, op: Operation, context: OperationContext): OperationResult {
  switch (op.kind) {
    case 'addNode':
      return addNode(doc, op.scope, op.node, op.index);
    case 'removeNode':
      return removeNode(doc, op.scope, op.node);
    case 'replaceNode':
      return replaceNode(doc, op.scope, op.node);
    case 'moveNode':
      return moveNode(doc, op.scope, op.node, op.position);
    case 'connect':
      return connect(doc, op.scope, op.edge, context);
    case 'addEdge':
      return addEdge(doc, op.scope, op.edge, op.index);
    case 'disconnect':
      return disconnect(doc, op.scope, op.edge);
    case 'setParam':
      return setParam(doc, op.scope, op.node, op.name, op.value);
    case 'setSetting':
      return setSetting(doc, op.scope, op.node, op.name, op.value);
    case 'setCode':
      return setCode(doc, op.scope, op.node, op.code);
    case 'relabel':
      return relabel(doc, op.scope, op.node, op.label);
    case 'recolour':
      return recolour(doc, op.scope, op.node, op.color);
    case 'setPreview':
      return setPreview(doc, op.scope, op.node, op.preview);
    case 'addGroup':
      return addGroup(doc, op.group);
    case 'removeGroup':
      return removeGroup(doc, op.group);
    case 'renameGroup':
      return renameGroup(doc, op.group, op.name);
    case 'group':
      return groupNodes(doc, op, context);
    case 'ungroup':
      return ungroupNode(doc, op.scope, op.node);
    case 'replaceGroup':
      return replaceGroup(doc, op.group);
    case 'addInterfacePort':
      return addInterfacePort(doc, op.group, op.side, op.port, op.index);
    case 'removeInterfacePort':
      return removeInterfacePort(doc, op.group, op.side, op.name);
    case 'renameInterfacePort':
      return renameInterfacePort(doc, op.group, op.side, op.name, op.to);
    case 'moveInterfacePort':
      return moveInterfacePort(doc, op.group, op.side, op.name, op.index);
    case 'setView':
      return setView(doc, op.view);
    case 'rename':
      return renameDocument(doc, op.name);
    case 'setMesh':
      return setMesh(doc, op.mesh);
    default:
      return failed('unknown-operation', `unknown operation ${describe(op)}`);
  }
}

function describe(op: unknown): string {
  const kind = typeof op === 'object' && op !== null ? (op as { kind?: unknown }).kind : undefined;
  return typeof kind === 'string' ? `"${kind}"` : 'without a kind';
}
