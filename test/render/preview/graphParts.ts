/** Nodes for the preview tests' small documents. */
import type { NodeInstance } from '../../../src/graph/types';

/** A node at the origin with `params` (and GLSL `code` for a code node). */
export const node = (id: string, type: string, params: NodeInstance['params'] = {}, code?: string): NodeInstance => ({
  id,
  type,
  position: [0, 0],
  params,
  code,
});
