/**
 * "My nodes": groups saved as reusable nodes, kept in IndexedDB across reloads (a
 * database of their own, so the autosave's schema never has to change for them), listed
 * in the palette, exported and imported as a JSON file. Saving a group that came from a
 * saved node saves over it with the next version; documents using an older version are
 * offered the update (GroupInspector) and otherwise keep theirs.
 */
import type { GraphDocument, GroupDefinition } from '../graph/types';
import { groupClosure } from '../editor/scopes/groupClosure';
import { SAVED_NODES_FORMAT, savedNodeProblem, type SavedNode } from '../editor/scopes/savedNode';
import { openDatabase, requestResult, transactionDone } from './idb';
import { isPlaceholderNode } from '../session/placeholderNode';

const DB_NAME = 'texgraph-my-nodes';
const STORE = 'nodes';

function openDb(): Promise<IDBDatabase> {
  return openDatabase(DB_NAME, 1, (db) => {
    if (!db.objectStoreNames.contains(STORE)) db.createObjectStore(STORE, { keyPath: 'id' });
  });
}

/** What an import did. */
export interface ImportReport {
  readonly added: number;
  readonly updated: number;
  readonly kept: number;
  readonly problems: readonly string[];
  /** Nodes of types this version does not know, inside imported saved nodes: kept as placeholders. */
  readonly warnings: readonly string[];
}

/** The saved nodes of one browser profile. */
export class MyNodes {
  private nodes = new Map<string, SavedNode>();
  private db: Promise<IDBDatabase> | null = null;
  private readonly listeners = new Set<() => void>();
  private seq = 0;
  /** Resolves once the saved nodes are read (tests wait on it). */
  readonly ready: Promise<void>;

  constructor() {
    this.ready = this.load();
  }

  private database(): Promise<IDBDatabase> {
    this.db ??= openDb();
    return this.db;
  }

  private async load(): Promise<void> {
    try {
      const db = await this.database();
      const tx = db.transaction(STORE, 'readonly');
      const all = (await requestResult(tx.objectStore(STORE).getAll())) as unknown[];
      for (const n of all) if (savedNodeProblem(n) === null) this.nodes.set((n as SavedNode).id, n as SavedNode);
      this.emit();
    } catch {
      // no IndexedDB (private mode): My nodes live for this page only
    }
  }

  /** Every saved node, by name. */
  get all(): SavedNode[] {
    return [...this.nodes.values()].sort((a, b) => a.name.localeCompare(b.name) || a.id.localeCompare(b.id));
  }

  get(id: string): SavedNode | undefined {
    return this.nodes.get(id);
  }

  /** Calls `listener` after every change. */
  onChange(listener: () => void): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  private emit(): void {
    for (const l of this.listeners) l();
  }

  private async put(nodes: readonly SavedNode[]): Promise<void> {
    for (const n of nodes) this.nodes.set(n.id, n);
    this.emit();
    try {
      const db = await this.database();
      const tx = db.transaction(STORE, 'readwrite');
      for (const n of nodes) tx.objectStore(STORE).put(n);
      await transactionDone(tx);
    } catch {
      // kept in memory; the next successful write stores it
    }
  }

  /** Saves a group of `doc` (over the saved node it came from, as its next version); returns the saved node. */
  async save(def: GroupDefinition, doc: GraphDocument): Promise<SavedNode> {
    const previous = def.origin ? this.nodes.get(def.origin.id) : undefined;
    const id = previous?.id ?? `mynode-${Date.now().toString(36)}-${(this.seq++).toString(36)}`;
    const { origin: _origin, ...plain } = def;
    void _origin;
    const groups = { ...groupClosure(doc.groups, plain.nodes), [def.id]: plain };
    const node: SavedNode = {
      id,
      name: def.name,
      version: (previous?.version ?? 0) + 1,
      savedAt: Date.now(),
      root: def.id,
      groups,
    };
    await this.put([node]);
    return node;
  }

  /** Forgets a saved node (documents using it keep their copy). */
  async remove(id: string): Promise<void> {
    this.nodes.delete(id);
    this.emit();
    try {
      const db = await this.database();
      const tx = db.transaction(STORE, 'readwrite');
      tx.objectStore(STORE).delete(id);
      await transactionDone(tx);
    } catch {
      // nothing stored to forget
    }
  }

  /** Every saved node as a file's text. */
  exportText(): string {
    return JSON.stringify({ format: SAVED_NODES_FORMAT, nodes: this.all }, null, 1);
  }

  /** Adds the nodes of an exported file: new ones are added, newer versions replace older ones, the rest are kept. */
  async importText(text: string): Promise<ImportReport> {
    let value: unknown;
    try {
      value = JSON.parse(text);
    } catch (e) {
      return {
        added: 0,
        updated: 0,
        kept: 0,
        warnings: [],
        problems: [
          `the file is not JSON (${e instanceof Error ? e.message : String(e)}): choose a file exported with “Export My nodes”`,
        ],
      };
    }
    const file = value as { format?: unknown; nodes?: unknown };
    if (
      typeof value !== 'object' ||
      value === null ||
      file.format !== SAVED_NODES_FORMAT ||
      !Array.isArray(file.nodes)
    ) {
      return {
        added: 0,
        updated: 0,
        kept: 0,
        warnings: [],
        problems: [
          `the file is not a texgraph nodes file (format "${SAVED_NODES_FORMAT}"): choose a file exported with “Export My nodes”`,
        ],
      };
    }
    const problems: string[] = [];
    const incoming: SavedNode[] = [];
    let added = 0,
      updated = 0,
      kept = 0;
    file.nodes.forEach((n, i) => {
      const problem = savedNodeProblem(n);
      if (problem) return void problems.push(`node ${i + 1}: ${problem}`);
      const node = n as SavedNode;
      const have = this.nodes.get(node.id);
      if (!have) added++;
      else if (node.version > have.version) updated++;
      else return void kept++;
      incoming.push(node);
    });
    await this.put(incoming);
    const warnings = incoming.flatMap((n) =>
      Object.values(n.groups).flatMap((g) =>
        g.nodes
          .filter((x) => typeof x === 'object' && x !== null && typeof x.type === 'string' && isPlaceholderNode(x))
          .map(
            (x) =>
              `“${n.name}”: node "${x.id}" in group "${g.id}" has unknown type "${x.type}": kept as a placeholder, saved unchanged`,
          ),
      ),
    );
    return { added, updated, kept, problems, warnings };
  }
}
