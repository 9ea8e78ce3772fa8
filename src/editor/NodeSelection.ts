/** The graph editor's selection: the selected nodes, the active one (the inspector's), and the graph they are in. */
import type { GraphDocument } from '../graph/types';
import { graphAtPath, ROOT_PATH, samePath, validPrefix, type ScopePath } from './scopes/scopePath';

export class NodeSelection {
  private sel = new Set<string>();
  private activeId: string | null = null;
  private where: ScopePath = ROOT_PATH;

  get ids(): ReadonlySet<string> {
    return this.sel;
  }

  get active(): string | null {
    return this.activeId;
  }

  /** The graph the selection is in (group instance ids from the root). */
  get path(): ScopePath {
    return this.where;
  }

  /**
   * Selects `ids` of the graph at `path`. The active node stays while it is still selected
   * there, else it is the last id; `active` overrides. True when anything changed.
   */
  set(ids: Iterable<string>, active: string | null | undefined, path: ScopePath): boolean {
    const next = new Set(ids);
    const samePlace = samePath(path, this.where);
    const act =
      active !== undefined
        ? active
        : samePlace && next.has(this.activeId ?? '')
          ? this.activeId
          : ([...next].at(-1) ?? null);
    const same =
      samePlace && next.size === this.sel.size && [...next].every((id) => this.sel.has(id)) && act === this.activeId;
    this.sel = next;
    this.activeId = act;
    this.where = path;
    return !same;
  }

  /** What is left of the selection in `doc` (an undo of an add, a delete, a group gone); null when all of it is there. */
  keptIn(doc: GraphDocument): { readonly ids: string[]; readonly path: ScopePath } | null {
    const path = validPrefix(doc, this.where);
    const ids = new Set((graphAtPath(doc, path)?.nodes ?? []).map((n) => n.id));
    if (samePath(path, this.where) && [...this.sel].every((id) => ids.has(id))) return null;
    return { ids: [...this.sel].filter((id) => ids.has(id) && samePath(path, this.where)), path };
  }

  /** The selection as the graph at `path` sees it: empty in any other graph. */
  in(path: ScopePath): ReadonlySet<string> {
    return samePath(path, this.where) ? this.sel : new Set<string>();
  }

  /** The node ids of the graph at `path` in drawing order: selected nodes on top, so a dragged node is never hidden. */
  drawOrder(ids: readonly string[], path: ScopePath): string[] {
    if (this.sel.size === 0 || !samePath(path, this.where)) return [...ids];
    return [...ids.filter((id) => !this.sel.has(id)), ...ids.filter((id) => this.sel.has(id))];
  }
}
