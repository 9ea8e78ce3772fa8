/**
 * Operations: the only way a document changes. Each is plain data addressing one scope
 * (the root graph or a group definition); applying one gives the new document and the
 * operations that undo it (see applyOperation.ts).
 */
import type {
  DocumentMesh,
  Edge,
  GroupDefinition,
  InterfacePort,
  NodeInstance,
  ParamValue,
  Scope,
  ViewState,
} from './types';
import type { PortResolver } from './portResolver';

/** Node preview modes. */
export type PreviewMode = NonNullable<NodeInstance['preview']>;

/** One change to a document. Optional values left out (undefined) mean "remove / back to the default". */
export type Operation =
  /** Insert a node (at `index` in the scope's node list, default: the end). */
  | { readonly kind: 'addNode'; readonly scope: Scope; readonly node: NodeInstance; readonly index?: number }
  /** Delete a node and every edge touching it. */
  | { readonly kind: 'removeNode'; readonly scope: Scope; readonly node: string }
  /** Replace a node by one with the same id, all fields at once. */
  | { readonly kind: 'replaceNode'; readonly scope: Scope; readonly node: NodeInstance }
  | {
      readonly kind: 'moveNode';
      readonly scope: Scope;
      readonly node: string;
      readonly position: readonly [number, number];
    }
  /** Wire an output to an input, replacing the edge already into that input; refuses cycles. */
  | { readonly kind: 'connect'; readonly scope: Scope; readonly edge: Edge }
  /** Insert an edge as it is, at `index` (default: the end); used to restore edges exactly. */
  | { readonly kind: 'addEdge'; readonly scope: Scope; readonly edge: Edge; readonly index?: number }
  | { readonly kind: 'disconnect'; readonly scope: Scope; readonly edge: string }
  | {
      readonly kind: 'setParam';
      readonly scope: Scope;
      readonly node: string;
      readonly name: string;
      readonly value?: ParamValue;
    }
  | {
      readonly kind: 'setSetting';
      readonly scope: Scope;
      readonly node: string;
      readonly name: string;
      readonly value?: string;
    }
  | { readonly kind: 'setCode'; readonly scope: Scope; readonly node: string; readonly code?: string }
  | { readonly kind: 'relabel'; readonly scope: Scope; readonly node: string; readonly label?: string }
  | { readonly kind: 'recolour'; readonly scope: Scope; readonly node: string; readonly color?: string }
  | { readonly kind: 'setPreview'; readonly scope: Scope; readonly node: string; readonly preview?: PreviewMode }
  | { readonly kind: 'addGroup'; readonly group: GroupDefinition }
  /** Delete a group definition that no node uses. */
  | { readonly kind: 'removeGroup'; readonly group: string }
  | { readonly kind: 'renameGroup'; readonly group: string; readonly name: string }
  /**
   * Move nodes of a scope into a new group definition and put an instance in their
   * place. Wires crossing the border become interface ports. Needs a PortResolver
   * (for the interface port types) in the OperationContext.
   */
  | {
      readonly kind: 'group';
      readonly scope: Scope;
      readonly nodes: readonly string[];
      /** Id of the new definition (default: a fresh "group<n>"). */
      readonly group?: string;
      /** Id of the new instance node (default: a fresh "group<n>" in the scope). */
      readonly instance?: string;
      readonly name?: string;
    }
  /** Replace a group instance by the nodes and wires inside it; the definition goes when nothing else uses it. */
  | { readonly kind: 'ungroup'; readonly scope: Scope; readonly node: string }
  /** Replace a group definition by another with the same id, all fields at once. */
  | { readonly kind: 'replaceGroup'; readonly group: GroupDefinition }
  /** Add a port to a group's interface (at `index` on its side, default: the end). */
  | {
      readonly kind: 'addInterfacePort';
      readonly group: string;
      readonly side: 'input' | 'output';
      readonly port: InterfacePort;
      readonly index?: number;
    }
  /** Remove an interface port with every wire on it (inside and at each instance) and the instances' values for it. */
  | {
      readonly kind: 'removeInterfacePort';
      readonly group: string;
      readonly side: 'input' | 'output';
      readonly name: string;
    }
  /** Rename an interface port; its wires and the instances' values follow. */
  | {
      readonly kind: 'renameInterfacePort';
      readonly group: string;
      readonly side: 'input' | 'output';
      readonly name: string;
      readonly to: string;
    }
  /** Move an interface port to `index` on its side. */
  | {
      readonly kind: 'moveInterfacePort';
      readonly group: string;
      readonly side: 'input' | 'output';
      readonly name: string;
      readonly index: number;
    }
  | { readonly kind: 'setView'; readonly view?: ViewState }
  /** Sets (or clears, when absent) the document's mesh and its texture transform. */
  | { readonly kind: 'setMesh'; readonly mesh?: DocumentMesh }
  | { readonly kind: 'rename'; readonly name?: string };

/** Why an operation could not be applied. */
export interface OperationError {
  /** Stable machine-readable code, e.g. 'missing-node', 'duplicate-id', 'cycle'. */
  readonly code: string;
  readonly message: string;
}

/** What some operations need beyond the document. */
export interface OperationContext {
  /** Port types: required by 'group', and when present 'connect' checks ports and types. */
  readonly resolvePorts?: PortResolver;
}
