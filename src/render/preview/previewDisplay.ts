/**
 * How a node's preview shows its value, so that a fresh node looks right at once:
 * - outputs whose range is not [0, 1] (NodeDefinition.previewRange: noise's [-1, 1], whose
 *   negative half the plain picture clips to black) are mapped from it to black..white; the
 *   node's 'raw' preview mode shows the values as they are (the hover readout always does);
 * - every node but the output shows 4 x 4 texture units at z = 0.3 (NODE_SLICE): several
 *   noise cells, off the lattice planes z = 0, 1, ... where gradient noise is 0 at every
 *   lattice point and looks flat. The output node's preview is the texture itself ([0, 1]^2
 *   at z = 0, as the main preview and the CLI show it).
 */
import { OUTPUT_TYPE, type GraphDocument, type NodeInstance } from '../../graph/types';
import { groupDefinition } from '../../graph/scopeGraph';
import { nodeDefinition } from '../../nodes/library';

/** The texture-space rectangle [x, y, width, height] and depth of a node preview's slice. */
export const NODE_SLICE: { readonly rect: readonly [number, number, number, number]; readonly depth: number } = {
  rect: [-1.5, -1.5, 4, 4],
  depth: 0.3,
};

/** What a preview shows, from the document. */
export interface PreviewDisplay {
  /** The node is the root graph's output: its preview is the texture as exported. */
  readonly output: boolean;
  /** The range its program maps to black..white while `raw` is false; null: shown as it is. */
  readonly range: readonly [number, number] | null;
  /** Its preview mode is 'raw'. */
  readonly raw: boolean;
}

/** The node `id` inside the group instances `path` (root first), or undefined. */
export function nodeAtPath(doc: GraphDocument, path: readonly string[], id: string): NodeInstance | undefined {
  let nodes: readonly NodeInstance[] = doc.nodes;
  for (const instance of path) {
    const group = nodes.find((n) => n.id === instance)?.group;
    const def = group === undefined ? undefined : groupDefinition(doc, group);
    if (!def) return undefined;
    nodes = def.nodes;
  }
  return nodes.find((n) => n.id === id);
}

/** A preview shown as it is. */
export const NO_DISPLAY: PreviewDisplay = { output: false, range: null, raw: false };

/** The same range (both null, or equal ends). */
export function sameRange(a: PreviewDisplay['range'], b: PreviewDisplay['range']): boolean {
  return a === b || (a !== null && b !== null && a[0] === b[0] && a[1] === b[1]);
}

/** The corner mark of a picture mapped from `range`: "±1" for [-1, 1], "0–2" for [0, 2]. */
export function rangeMark(range: readonly [number, number]): string {
  return range[0] === -range[1] ? `±${range[1]}` : `${range[0]}–${range[1]}`;
}

/** How the preview of `id` at `path` shows its value; null when the document has no such node. */
export function previewDisplay(doc: GraphDocument, path: readonly string[], id: string): PreviewDisplay | null {
  const node = nodeAtPath(doc, path, id);
  if (!node) return null;
  const declared = nodeDefinition(node.type)?.previewRange;
  const range = (typeof declared === 'function' ? declared(node.settings ?? {}) : declared) ?? null;
  return { output: path.length === 0 && node.type === OUTPUT_TYPE, range, raw: node.preview === 'raw' };
}

const MAIN = /\bvoid\s+main\s*\(\s*(?:void\s*)?\)/;

/**
 * The fragment shader with its colour mapped from the range `tg_previewRange` (lo, hi)
 * to [0, 1] while `tg_previewRange.z` is 1 (0: the values as they are, for raw previews,
 * plots and readouts, in the same program). `main` is renamed in place and a new one
 * appended, so driver log lines still match the compiler's node lines (as litFragment does).
 */
export function rangeFragment(source: string): string {
  if (!MAIN.test(source)) return source;
  return `${source.replace(MAIN, 'void tg_rawMain()')}
uniform vec3 tg_previewRange;
void main() {
  tg_rawMain();
  if (tg_previewRange.z > 0.5) tg_fragColor.rgb = (tg_fragColor.rgb - tg_previewRange.x) / (tg_previewRange.y - tg_previewRange.x);
}
`;
}
