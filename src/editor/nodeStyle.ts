/** A node's title and colour as shown: the user's label and colour win, else the definition title and category colour (critique 6.1.1). */
import type { GraphDocument, NodeInstance } from '../graph/types';
import { CODE_TYPE, GROUP_INPUT_TYPE, GROUP_OUTPUT_TYPE, GROUP_TYPE } from '../graph/types';
import { categories, nodeDefinition } from '../nodes/library';
import type { NodeCategory } from '../nodes/types';

/** The category a node belongs to, for its default colour. */
export function nodeCategory(node: NodeInstance): NodeCategory {
  if (node.type === CODE_TYPE) return 'code';
  if (node.type === GROUP_TYPE || node.type.startsWith('group/')) return 'group';
  return nodeDefinition(node.type)?.category ?? 'code';
}

/** The colour of a category ("#rrggbb"). */
export function categoryColor(category: NodeCategory): string {
  return categories.find((c) => c.id === category)?.color ?? '#6b6b6b';
}

/** The node's display colour. */
export function nodeColor(node: NodeInstance): string {
  return node.color ?? categoryColor(nodeCategory(node));
}

/** The title of the node's type (without the user's label). */
export function typeTitle(doc: GraphDocument, node: NodeInstance): string {
  if (node.type === CODE_TYPE) return 'Code';
  if (node.type === GROUP_TYPE)
    return (
      (node.group !== undefined && Object.hasOwn(doc.groups, node.group) ? doc.groups[node.group].name : undefined) ??
      'Group'
    );
  if (node.type === GROUP_INPUT_TYPE) return 'Group inputs';
  if (node.type === GROUP_OUTPUT_TYPE) return 'Group outputs';
  return nodeDefinition(node.type)?.title ?? node.type;
}

/** The node's display title. */
export function nodeTitle(doc: GraphDocument, node: NodeInstance): string {
  return node.label !== undefined && node.label !== '' ? node.label : typeTitle(doc, node);
}
