/**
 * What a port's value stands for, so the hover readout labels its components by meaning:
 * x/y/z for positions and directions, u/v for texture coordinates, r/g/b/a for colours.
 * A port's GLSL type alone cannot tell a vec3 position from a vec3 colour, so the meaning
 * comes from the node's kind, and generic math nodes (genType) take it from what flows in.
 */
import type { Edge, NodeInstance } from '../graph/types';
import { nodeDefinition } from '../nodes/library';

/** What a port's components stand for. */
export type PortMeaning = 'color' | 'vector' | 'uv';

/** The nodes and wires of one graph (the root or a group's inner graph). */
export interface MeaningGraph {
  readonly nodes: readonly NodeInstance[];
  readonly edges: readonly Edge[];
}

const COLOR_NAME = /colou?r|rgb|albedo|tint/i;

// How deep a chain of generic math nodes is followed upstream: far enough for real graphs,
// bounded so a cycle (or a huge chain) costs nothing while the pointer moves.
const MAX_DEPTH = 32;

/** The meaning of `port` (the first output when absent) of node `nodeId` in `graph`; null when nothing says. */
export function portMeaning(graph: MeaningGraph, nodeId: string, port?: string, depth = 0): PortMeaning | null {
  const node = graph.nodes.find((n) => n.id === nodeId);
  if (!node || depth > MAX_DEPTH) return null;
  if (port && COLOR_NAME.test(port)) return 'color';
  const def = nodeDefinition(node.type);
  if (!def) return node.label && COLOR_NAME.test(node.label) ? 'color' : null;
  if (def.category === 'color' || def.type === 'input/color' || def.type === 'output/surface') return 'color';
  if (def.type === 'input/uv') return 'uv';
  if (def.category === 'input' || def.category === 'coord' || def.category === 'vector') return 'vector';
  if (def.category !== 'math') return null;
  // generic math keeps the meaning of its inputs: position + offset is still a position
  for (const e of graph.edges) {
    if (e.to.node !== nodeId) continue;
    const upstream = portMeaning(graph, e.from.node, e.from.port, depth + 1);
    if (upstream) return upstream;
  }
  return null;
}

/** Component labels for a value of `count` components (none for a scalar); without a meaning, 3 or 4 components read as a colour (what a preview shows). */
export function componentLabels(meaning: PortMeaning | null, count: number): readonly string[] {
  if (count <= 1) return [''];
  const names =
    meaning === 'uv' && count === 2
      ? ['u', 'v']
      : meaning === 'vector' || (meaning === null && count === 2)
        ? ['x', 'y', 'z', 'w']
        : ['r', 'g', 'b', 'a'];
  return names.slice(0, count);
}
