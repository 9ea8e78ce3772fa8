/**
 * The one owner of a document's errors. Two sources feed it: one debounced compile of the
 * whole graph after each structural change (the compiler's errors, every node, on screen or
 * not), and the GLSL driver's errors of the previews compiled from the current document
 * (a preview waiting to compile again holds an older document's errors, which are left
 * out). The canvas, the code editors, the status bar and the embed API's 'error' event all
 * read it, so they cannot drift apart.
 */
import { compile } from '../compiler/compile';
import type { CompileResult } from '../compiler/types';
import type { Diagnostic } from '../graph/diagnostic';
import type { GraphDocument } from '../graph/types';
import { nodeKey, type NodeKey } from '../graph/nodeKey';

/** Where the errors of rendered previews come from (PreviewService). */
export interface PreviewErrors {
  currentDiagnostics(): readonly Diagnostic[];
}

/** Which source's errors changed: the graph's compile, or the previews' programs. */
export type DiagnosticsSource = 'compile' | 'previews';

/** Errors of one node: its graph's path and its id. */
interface NodeErrors {
  readonly path: readonly string[];
  readonly node: string;
  readonly list: Diagnostic[];
}

export class NodeDiagnostics {
  private compiled = new Map<NodeKey, NodeErrors>();
  private rendered = new Map<NodeKey, NodeErrors>();
  private timer: ReturnType<typeof setTimeout> | null = null;
  private readonly listeners = new Set<(source: DiagnosticsSource) => void>();
  private readonly compiledListeners = new Set<(result: CompileResult) => void>();
  private last: CompileResult | null = null;
  private disposed = false;

  constructor(
    private readonly doc: () => GraphDocument,
    private readonly previews: PreviewErrors | null,
    private readonly delayMs = 30,
  ) {
    this.schedule();
  }

  /** The last compile of the whole graph (null before the first). */
  get lastCompile(): CompileResult | null {
    return this.last;
  }

  /** Errors on a node of the graph at `path`: the compiler's, then the driver's it did not already say. */
  errorsOf(path: readonly string[], node: string): readonly Diagnostic[] {
    const key = nodeKey(path, node);
    const a = this.compiled.get(key)?.list ?? [];
    const b = this.rendered.get(key)?.list ?? [];
    if (b.length === 0) return a;
    const seen = new Set(a.map((d) => d.message));
    return [...a, ...b.filter((d) => !seen.has(d.message))];
  }

  /** The first error of a node inside the group instance at `path` (at any depth), or null. */
  firstInside(path: readonly string[]): Diagnostic | null {
    for (const map of [this.compiled, this.rendered]) {
      for (const e of map.values()) {
        if (e.path.length < path.length || !path.every((id, i) => e.path[i] === id)) continue;
        const d = this.errorsOf(e.path, e.node)[0];
        if (d) return d;
      }
    }
    return null;
  }

  /** Every node-attached error (the status bar counts them). */
  all(): Diagnostic[] {
    const seen = new Map<NodeKey, NodeErrors>([...this.compiled, ...this.rendered]);
    return [...seen.values()].flatMap((e) => this.errorsOf(e.path, e.node));
  }

  /** Listens to changes of the errors (and which source changed); returns the function that stops listening. */
  onChange(listener: (source: DiagnosticsSource) => void): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  /** Listens to each compile of the whole graph. */
  onCompiled(listener: (result: CompileResult) => void): () => void {
    this.compiledListeners.add(listener);
    return () => this.compiledListeners.delete(listener);
  }

  /** The document's structure changed: compile it again after a pause in the changes. */
  schedule(): void {
    if (this.timer) clearTimeout(this.timer);
    this.timer = setTimeout(() => {
      this.timer = null;
      if (!this.disposed) this.compileNow();
    }, this.delayMs);
  }

  /** Whether a compile is waiting for its pause. */
  get scheduled(): boolean {
    return this.timer !== null;
  }

  /** Previews rendered or were invalidated: their errors are read again. */
  previewsChanged(): void {
    const map = byNode(this.previews?.currentDiagnostics() ?? []);
    if (same(map, this.rendered)) return;
    this.rendered = map;
    this.emit('previews');
  }

  dispose(): void {
    this.disposed = true;
    if (this.timer) clearTimeout(this.timer);
    this.listeners.clear();
    this.compiledListeners.clear();
  }

  private compileNow(): void {
    const result = compile(this.doc());
    this.last = result;
    const map = byNode(result.diagnostics);
    const changed = !same(map, this.compiled);
    this.compiled = map;
    for (const l of [...this.compiledListeners]) l(result);
    // most edits leave the errors as they were: then nothing is drawn again (a pan's layer goes on)
    if (changed) this.emit('compile');
  }

  private emit(source: DiagnosticsSource): void {
    for (const l of [...this.listeners]) l(source);
  }
}

/** Errors attached to nodes, grouped by node, each message once per node. */
function byNode(list: readonly Diagnostic[]): Map<NodeKey, NodeErrors> {
  const map = new Map<NodeKey, NodeErrors>();
  for (const d of list) {
    if (d.severity !== 'error' || d.node === undefined) continue;
    const path = d.path ?? [];
    const key = nodeKey(path, d.node);
    let e = map.get(key);
    if (!e) map.set(key, (e = { path, node: d.node, list: [] }));
    if (!e.list.some((x) => x.message === d.message)) e.list.push(d);
  }
  return map;
}

/** Whether two maps of errors per node say the same. */
function same(a: ReadonlyMap<NodeKey, NodeErrors>, b: ReadonlyMap<NodeKey, NodeErrors>): boolean {
  if (a.size !== b.size) return false;
  for (const [key, e] of a) {
    const other = b.get(key);
    if (
      !other ||
      other.list.length !== e.list.length ||
      e.list.some((d, i) => JSON.stringify(d) !== JSON.stringify(other.list[i]))
    )
      return false;
  }
  return true;
}
