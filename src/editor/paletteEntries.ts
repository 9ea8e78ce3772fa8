/** What the palette offers: every library node plus a blank code node, with the input a dropped wire would connect to. */
import { portCompatible } from '../graph/portCompatible';
import { libraryNodes } from '../nodes/library';
import { definitionPorts, portsOfSignature } from '../nodes/ports';
import { parseFunctions } from '../nodes/signature';
import type { NodeCategory } from '../nodes/types';
import type { SavedNode } from './scopes/savedNode';

/** The code a new code node starts with. */
export const DEFAULT_CODE = `// A code node: edit this function. Its "in" parameters are the
// node's inputs, its return value (and "out" parameters) its outputs.
float wave(vec3 p, float frequency) {
    return 0.5 + 0.5 * sin(p.x * frequency);
}`;

/** One palette entry. */
export interface PaletteEntry {
  readonly type: string;
  readonly title: string;
  readonly category: NodeCategory;
  readonly keywords: readonly string[];
  readonly description: string;
  /** For code entries: the node's initial code. */
  readonly code?: string;
  /** For "My nodes" entries: the saved group it inserts. */
  readonly saved?: SavedNode;
}

let cached: PaletteEntry[] | null = null;

/** Every entry, in palette order. */
export function paletteEntries(): readonly PaletteEntry[] {
  if (!cached) {
    cached = [
      ...libraryNodes.map((d) => ({
        type: d.type,
        title: d.title,
        category: d.category,
        keywords: d.keywords,
        description: d.description,
      })),
      {
        type: 'code',
        title: 'Code',
        category: 'code' as const,
        keywords: ['glsl', 'custom', 'function', 'shader', 'script'],
        description: 'Your own GLSL function: its parameters become ports. Zoom in to edit it.',
        code: DEFAULT_CODE,
      },
    ];
  }
  return cached;
}

/** The connectable inputs of an entry, in order, with their declared types. */
export function entryInputs(entry: PaletteEntry): { name: string; type: string }[] {
  try {
    if (entry.saved)
      return entry.saved.groups[entry.saved.root]?.inputs.map((p) => ({ name: p.name, type: p.type })) ?? [];
    if (entry.code !== undefined) {
      const parsed = parseFunctions(entry.code);
      const sig = parsed.ok ? parsed.functions[parsed.functions.length - 1] : undefined;
      return sig
        ? portsOfSignature(sig)
            .inputs.filter((i) => i.connectable)
            .map((i) => ({ name: i.name, type: i.type }))
        : [];
    }
    const def = libraryNodes.find((d) => d.type === entry.type);
    return def
      ? definitionPorts(def)
          .inputs.filter((i) => i.connectable)
          .map((i) => ({ name: i.name, type: i.type }))
      : [];
  } catch {
    return [];
  }
}

/** The first input of `entry` an output of type `fromType` can feed, or null. */
export function compatibleInput(entry: PaletteEntry, fromType: string): string | null {
  return entryInputs(entry).find((i) => portCompatible(fromType, i.type))?.name ?? null;
}

/** The palette entry of a saved node ("My nodes"). */
export function savedEntry(saved: SavedNode): PaletteEntry {
  const def = saved.groups[saved.root];
  const ports = def
    ? `${def.inputs.map((p) => p.name).join(', ') || 'no inputs'} → ${def.outputs.map((p) => p.name).join(', ') || 'no outputs'}`
    : '';
  return {
    type: 'group',
    title: saved.name,
    category: 'group',
    keywords: ['my nodes', 'saved', 'group', 'reusable'],
    description: `${saved.description ?? 'Your saved group'} (${ports}; version ${saved.version}).`,
    saved,
  };
}
