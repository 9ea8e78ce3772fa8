/**
 * Live previews for every node (critique 6.1.3 of the design document), kept cheap:
 * - one program per preview target at most, shared through the ProgramCache by source;
 * - a parameter edit updates uniforms only (0 compiles, 0 links);
 * - a structural edit recompiles only targets downstream of it, and a target whose
 *   compiled source did not change costs no GL work;
 * - work runs in animation frames within a time budget, visible previews only;
 * - each preview is drawn into a small framebuffer and copied into a cached 2D canvas that
 *   the editor draws while panning and zooming;
 * - on a GLSL error a preview keeps its last good image and reports diagnostics on the node.
 */
import { OUTPUT_TYPE, type GraphDocument } from '../../graph/types';
import { nodeKey } from '../../graph/nodeKey';
import type { CompileResult, CompileTarget, Diagnostic, UniformBinding } from '../../compiler/types';
import type { Device, DeviceStats, MeshHandle, TargetFormat, TargetHandle, UniformInput } from '../Device';
import { DEFAULT_CAMERA } from '../OrbitCamera';
import { headlight } from '../headlight';
import { shapeMesh, type Shape } from '../shapes/shapeMesh';
import { viewUniforms, viewVertexShader, type PixelRect, type SurfaceView } from '../surfaceView';
import { uniformInputs } from '../uniformInputs';
import { documentChange, type DocumentChange } from './documentChange';
import { litFragment } from './litFragment';
import { plotPixels } from './plotPixels';
import type { PreviewCompiler } from './PreviewCompiler';
import { createCanvasSurface, flipRows, type PreviewSurface, type SurfaceFactory } from './PreviewSurface';
import { ProgramCache, type CachedProgram } from './ProgramCache';
import { ProgramSlot } from './ProgramSlot';
import { GpuPacer, type FenceDevice } from './GpuPacer';
import { targetAffected } from './targetAffected';
import { usesTime } from './usesTime';
import { defaultPreviewCompiler } from './defaultPreviewCompiler';
import { markOnce } from './markOnce';
import {
  NO_DISPLAY,
  NODE_SLICE,
  previewDisplay,
  rangeFragment,
  sameRange,
  type PreviewDisplay,
} from './previewDisplay';

/** Identifies one preview: a node's output port at a group path (a NodeKey for its first output). */
export type PreviewKey = string;

/** The key of the preview of `node` (its `port`, or its first output) inside the groups `path`. */
export function previewKey(path: readonly string[], node: string, port?: string): PreviewKey {
  return `${nodeKey(path, node)}${port ? `:${port}` : ''}`;
}

/** How a preview shows its value. */
export type PreviewMode = 'slice' | 'sphere' | 'plot';

/** A cached preview image for the editor to draw. */
export interface PreviewImage {
  /** Draw with ctx.drawImage; the same object is re-used and repainted in place. */
  readonly source: CanvasImageSource;
  readonly width: number;
  readonly height: number;
  /** Bumps when the pixels change. */
  readonly version: number;
  /** True while a newer render is pending or the last compile failed. */
  readonly stale: boolean;
  /** Errors of the last failed compile (the image stays the last good one). */
  readonly diagnostics: readonly Diagnostic[];
  /** The range the picture maps to black..white (previewDisplay.ts), which the editor marks; null: values as they are. */
  readonly range: readonly [number, number] | null;
}

/** One preview the canvas shows this frame; `size` in device pixels. */
export interface PreviewRequest {
  readonly key: PreviewKey;
  readonly path: readonly string[];
  readonly node: string;
  readonly port?: string;
  readonly size: number;
  readonly mode: PreviewMode;
}

/** A context-loss-aware device (WebGL2Device); a plain Device works without those hooks. */
export interface PreviewDevice extends Device, FenceDevice {
  readonly floatTargets?: boolean;
  readonly lost?: boolean;
  onContextEvent?(listener: (event: 'lost' | 'restored') => void): () => void;
  /** Whether the default framebuffer may be used as scratch space and snapshotted (see WebGL2Device.snapshot). */
  readonly canvasIsScratch?: boolean;
  ensureCanvasSize?(width: number, height: number): void;
  snapshot?(rect: readonly [number, number, number, number]): Promise<ImageBitmap>;
}

/** Options of a PreviewService. */
export interface PreviewServiceOptions {
  /** Milliseconds of preview work per animation frame (at least one step always runs); default 6. */
  readonly budgetMsPerFrame?: number;
  /** Previews smaller than this (device pixels) are not rendered; default 12. */
  readonly minSize?: number;
  /** Largest render size; requests are rounded up to a power of two up to this; default 256. */
  readonly maxSize?: number;
  /** The compiler functions; the project's compiler by default. */
  readonly compiler?: PreviewCompiler;
  /** Where images are kept; 2D canvases by default. */
  readonly surface?: SurfaceFactory;
  /**
   * Images as CPU pixels (read back into CPU canvases) instead of GPU snapshots: for an
   * editor whose canvas rasterizes on the CPU (render/canvasRaster.ts); default false.
   */
  readonly cpuImages?: boolean;
  /** Runs a callback before the next frame; requestAnimationFrame by default. */
  readonly schedule?: (callback: () => void) => void;
  /** Milliseconds clock; performance.now by default. */
  readonly now?: () => number;
  /** Previews kept (images and programs) while not visible; default 512. */
  readonly maxEntries?: number;
  /** Milliseconds of GPU work one frame may queue (measured with fences); default 8. */
  readonly gpuBudgetMsPerFrame?: number;
}

interface Compiled {
  result: CompileResult;
  readonly vertexSource: string;
  readonly fragmentSource: string;
  readonly program: CachedProgram;
  uniforms: Record<string, UniformInput>;
  /** Bindings whose parameters changed since the uniforms were last computed. */
  readonly stale: Set<UniformBinding>;
  readonly time: boolean;
  readonly channels: number;
  /** The range the fragment source maps from while tg_previewRange.z is 1 (rangeFragment); null: not wrapped. */
  readonly range: readonly [number, number] | null;
}

interface Entry {
  readonly key: PreviewKey;
  readonly path: readonly string[];
  readonly node: string;
  readonly port?: string;
  mode: PreviewMode;
  size: number;
  visible: boolean;
  lastSeen: number;
  /** The latest compile and the last good one (drawn). */
  readonly slot: ProgramSlot<Compiled>;
  needsCompile: boolean;
  needsRender: boolean;
  needsUniforms: boolean;
  diagnostics: readonly Diagnostic[];
  surface: PreviewSurface | null;
  width: number;
  height: number;
  version: number;
  /** Sequence number of the last render issued, and of the last one shown (snapshots arrive asynchronously). */
  issued: number;
  shown: number;
  readout: { version: number; px: number; py: number; value: number[] | null } | null;
  display: PreviewDisplay;
}

const CHANNELS: Readonly<Record<string, number>> = { float: 1, int: 1, bool: 1, vec2: 2, vec3: 3, vec4: 4 };
/** Alpha a float read-back is cleared to, to tell "no surface here" (sphere background) from a value. */
const NO_SURFACE = -65504;

/** The per-node preview scheduler and image cache; see the file comment. */
export class PreviewService {
  private readonly device: PreviewDevice;
  private readonly cache: ProgramCache;
  private readonly compiler: PreviewCompiler;
  private readonly budget: number;
  private readonly minSize: number;
  private readonly maxSize: number;
  private readonly maxEntries: number;
  private readonly makeSurface: SurfaceFactory;
  private readonly cpuImages: boolean;
  private readonly schedule: (callback: () => void) => void;
  private readonly now: () => number;
  private readonly entries = new Map<PreviewKey, Entry>();
  private readonly listeners = new Set<(keys: readonly PreviewKey[]) => void>();
  private readonly meshes = new Map<Shape, MeshHandle>();
  private readonly targets = new Map<string, TargetHandle>();
  private readonly changed = new Set<PreviewKey>();
  private idleWaiters: (() => void)[] = [];
  /** Snapshots issued and not yet arrived. */
  private snapshots = 0;
  private frameTiming = { frames: 0, lastMs: 0, maxMs: 0, totalMs: 0 };
  private recentFrames: number[] = [];
  private doc: GraphDocument | null = null;
  private time = 0;
  private frameNo = 0;
  private scheduled = false;
  private disposed = false;
  private readonly unsubscribe: (() => void) | null;
  private readonly pacer: GpuPacer;
  private upstream: {
    edges: GraphDocument['edges'];
    into: Map<string, string[]> | null;
    counts: Map<string, number>;
  } | null = null;

  constructor(device: PreviewDevice, options: PreviewServiceOptions = {}) {
    this.device = device;
    this.cache = new ProgramCache(device);
    this.compiler = options.compiler ?? defaultPreviewCompiler;
    this.budget = options.budgetMsPerFrame ?? 6;
    this.minSize = options.minSize ?? 12;
    this.maxSize = options.maxSize ?? 256;
    this.maxEntries = options.maxEntries ?? 512;
    this.cpuImages = options.cpuImages ?? false;
    this.makeSurface = options.surface ?? (() => createCanvasSurface({ cpu: this.cpuImages }));
    this.schedule =
      options.schedule ??
      ((cb) => (typeof requestAnimationFrame === 'function' ? requestAnimationFrame(() => cb()) : setTimeout(cb, 16)));
    this.now = options.now ?? (() => performance.now());
    this.unsubscribe = device.onContextEvent?.((event) => this.onContextEvent(event)) ?? null;
    this.pacer = new GpuPacer(device, this.now, { gpuBudgetMs: options.gpuBudgetMsPerFrame });
  }

  /** Device counters plus how many linked programs the cache holds. */
  get stats(): DeviceStats & { readonly cachedPrograms: number } {
    return { ...this.device.stats, cachedPrograms: this.cache.size };
  }

  /** Time spent in preview frames (work per animation frame, for the debug overlay and benchmarks). */
  get timing(): {
    readonly frames: number;
    readonly lastMs: number;
    readonly maxMs: number;
    readonly totalMs: number;
    readonly recentMs: readonly number[];
  } {
    return { ...this.frameTiming, recentMs: [...this.recentFrames] };
  }

  /** Restarts the frame timing counters. */
  resetTiming(): void {
    this.frameTiming = { frames: 0, lastMs: 0, maxMs: 0, totalMs: 0 };
    this.recentFrames = [];
  }

  /** Whether any visible preview still has work queued (compiles, renders, programs finishing). */
  get busy(): boolean {
    return this.hasWork();
  }

  /** Called after every transaction: structural changes recompile affected targets, parameter changes update uniforms. */
  setDocument(doc: GraphDocument): void {
    if (doc === this.doc) return;
    const change = documentChange(this.doc, doc);
    this.doc = doc;
    for (const entry of this.entries.values()) {
      const display = previewDisplay(doc, entry.path, entry.node);
      if (!display) {
        // a node deleted, moved into a group (Ctrl+G), or of another document: its entry
        // would compile to "not a node of the graph" and count as an error
        this.drop(entry);
        continue;
      }
      const was = entry.display;
      entry.display = display;
      if (!sameRange(display.range, was.range) || display.output !== was.output) entry.needsCompile = true;
      else if (display.raw !== was.raw) entry.needsRender = true;
      if (!entry.slot.current && !entry.slot.good) entry.needsCompile = true;
      else if (targetAffected(doc, change, entry)) entry.needsCompile = true;
      else if (change.params && this.markStaleUniforms(entry, change)) {
        entry.needsUniforms = true;
        entry.needsRender = true;
      }
    }
    this.kick();
  }

  /** Compiles every preview again from the same document (the compiler's answer changed: held code may now run); linked programs come from the cache. */
  recompile(): void {
    for (const entry of this.entries.values()) entry.needsCompile = true;
    this.kick();
  }

  /** The previews on screen this frame; others keep their images and are not rendered. */
  setVisible(requests: readonly PreviewRequest[]): void {
    this.frameNo++;
    const seen = new Set<PreviewKey>();
    for (const request of requests) {
      if (request.size < this.minSize || seen.has(request.key)) continue;
      seen.add(request.key);
      let entry = this.entries.get(request.key);
      if (!entry) {
        entry = this.createEntry(request);
        this.entries.set(request.key, entry);
      }
      const size = this.renderSize(request.size);
      if (entry.mode !== request.mode) {
        const rebuild = (entry.mode === 'sphere') !== (request.mode === 'sphere');
        entry.mode = request.mode;
        if (rebuild && entry.slot.current) this.useResult(entry, entry.slot.current.result);
        entry.needsRender = true;
      }
      if (entry.size !== size) {
        entry.size = size;
        entry.needsRender = true;
      }
      entry.visible = true;
      entry.lastSeen = this.frameNo;
    }
    for (const entry of this.entries.values()) if (!seen.has(entry.key)) entry.visible = false;
    this.evict();
    this.kick();
  }

  /** Sets tg_time for previews whose shader reads it (they re-render). */
  setTime(seconds: number): void {
    if (seconds === this.time) return;
    this.time = seconds;
    for (const entry of this.entries.values()) if (entry.slot.good?.time) entry.needsRender = true;
    this.kick();
  }

  /** The cached image of a preview, or null before its first render. */
  get(key: PreviewKey): PreviewImage | null {
    const entry = this.entries.get(key);
    if (!entry) return null;
    const failed = entry.diagnostics.length > 0;
    if (!entry.surface && !failed) return null;
    // A failed first compile has no image yet; the editor still gets a drawable (empty) source.
    entry.surface ??= this.makeSurface();
    return {
      source: entry.surface.source,
      width: entry.width,
      height: entry.height,
      version: entry.version,
      stale:
        failed ||
        entry.needsCompile ||
        entry.needsRender ||
        entry.slot.current !== entry.slot.good ||
        entry.issued !== entry.shown,
      diagnostics: entry.diagnostics,
      range: entry.slot.good?.range && !entry.display.raw && entry.mode !== 'plot' ? entry.slot.good.range : null,
    };
  }

  /**
   * The value under the cursor, from a float read of one pixel of the preview: `u` left to
   * right, `v` top to bottom, both in [0, 1]. As many numbers as the output type has
   * components; null where nothing is drawn (outside the sphere) or before the first render.
   */
  valueAt(key: PreviewKey, u: number, v: number): number[] | null {
    const entry = this.entries.get(key);
    const state = entry?.slot.good;
    if (!entry || !state || this.device.lost || state.program.state !== 'ready' || !state.program.program) return null;
    const size = entry.size;
    const px = Math.min(size - 1, Math.max(0, Math.floor(u * size)));
    // Image row from the top -> GL row from the bottom.
    const row =
      entry.mode === 'plot' ? Math.floor(size / 2) : size - 1 - Math.min(size - 1, Math.max(0, Math.floor(v * size)));
    if (entry.readout && entry.readout.version === entry.version && entry.readout.px === px && entry.readout.py === row)
      return entry.readout.value;
    const float = this.device.floatTargets !== false;
    const format: TargetFormat = float ? 'rgba32f' : 'rgba8';
    const target = this.target(1, 1, format);
    const mode = entry.mode === 'sphere' ? 'sphere' : 'slice';
    this.drawState(entry, state, target, mode, size, [px, row, 1, 1], false, false);
    const pixel = this.device.readPixels(target);
    const scale = float ? 1 : 1 / 255;
    const value =
      pixel[3] * scale === NO_SURFACE ? null : Array.from(pixel.subarray(0, state.channels), (x) => x * scale);
    entry.readout = { version: entry.version, px, py: row, value };
    return value;
  }

  /** Errors of the previews compiled from the current document (one waiting to compile again holds an older one's). */
  currentDiagnostics(): Diagnostic[] {
    const list: Diagnostic[] = [];
    for (const entry of this.entries.values()) if (!entry.needsCompile) list.push(...entry.diagnostics);
    return list;
  }

  /** Previews updated -> the editor redraws them; returns the unsubscribe function. */
  onChange(listener: (keys: readonly PreviewKey[]) => void): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  /** Resolves once no visible preview has work left (tests, exports). */
  whenIdle(): Promise<void> {
    if (!this.hasWork() && !this.scheduled && this.snapshots === 0) return Promise.resolve();
    return new Promise((resolve) => this.idleWaiters.push(resolve));
  }

  /** Does all queued work now, ignoring the frame budget (programs compiling in the background may remain). */
  flush(): void {
    for (let guard = 0; guard < 10_000 && this.step(() => true); guard++);
    this.emitChanges();
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.unsubscribe?.();
    this.cache.dispose();
    for (const entry of this.entries.values()) entry.surface?.dispose?.();
    for (const mesh of this.meshes.values()) this.device.deleteMesh(mesh);
    for (const target of this.targets.values()) this.device.deleteTarget(target);
    this.meshes.clear();
    this.targets.clear();
    this.entries.clear();
    this.listeners.clear();
    for (const resolve of this.idleWaiters) resolve();
    this.idleWaiters = [];
  }

  private createEntry(request: PreviewRequest): Entry {
    return {
      key: request.key,
      path: request.path,
      node: request.node,
      port: request.port,
      mode: request.mode,
      size: this.renderSize(request.size),
      visible: true,
      lastSeen: this.frameNo,
      slot: new ProgramSlot<Compiled>(this.cache),
      needsCompile: true,
      needsRender: true,
      needsUniforms: false,
      diagnostics: [],
      surface: null,
      width: 0,
      height: 0,
      version: 0,
      issued: 0,
      shown: 0,
      readout: null,
      display: (this.doc && previewDisplay(this.doc, request.path, request.node)) ?? NO_DISPLAY,
    };
  }

  private renderSize(size: number): number {
    // Powers of two: zooming re-renders only when a preview doubles or halves on screen.
    const p = 2 ** Math.ceil(Math.log2(Math.max(1, size)));
    return Math.max(16, Math.min(this.maxSize, p));
  }

  /** Notes which of the entry's uniforms a parameter-only change reaches; true when any. */
  private markStaleUniforms(entry: Entry, change: DocumentChange): boolean {
    const hit = (b: UniformBinding) => {
      if (b.group !== undefined) return change.groups.get(b.group)?.params.has(b.node) ?? false;
      if (b.path.length === 0) return change.root.params.has(b.node);
      for (const g of change.groups.values()) if (g.params.has(b.node)) return true;
      return false;
    };
    let any = false;
    for (const state of entry.slot.stages()) {
      for (const b of state.result.uniforms) {
        if (!hit(b)) continue;
        state.stale.add(b);
        any = true;
      }
    }
    return any;
  }

  /** Recomputes only the uniforms parameter edits reached (the rest keep their values). */
  private refreshUniforms(state: Compiled, doc: GraphDocument): void {
    if (state.stale.size === 0) return;
    const fresh = this.compiler.uniformValues(doc, { uniforms: [...state.stale] });
    state.stale.clear();
    state.uniforms = { ...state.uniforms, ...uniformInputs(fresh) };
  }

  private kick(): void {
    if (this.scheduled || this.disposed) return;
    if (!this.hasWork()) {
      if (this.snapshots === 0) this.resolveIdle();
      return;
    }
    this.scheduled = true;
    this.schedule(() => this.frame());
  }

  private frame(): void {
    this.scheduled = false;
    if (this.disposed) return;
    if (this.device.lost) return; // resumed by the 'restored' event
    const start = this.now();
    const deadline = start + this.budget;
    // New renders wait until the GPU has done the last frame's, and fit its measured pace.
    const gpuReady = this.pacer.ready();
    const canRender = (units: number) => {
      if (!gpuReady || !this.pacer.fits(units)) return false;
      this.pacer.add(units);
      return true;
    };
    // At least one step per frame, so a single slow compile still makes progress.
    let first = true;
    while (first || this.now() < deadline) {
      first = false;
      if (!this.step(canRender)) break;
    }
    this.pacer.endFrame();
    const spent = this.now() - start;
    const t = this.frameTiming;
    this.frameTiming = {
      frames: t.frames + 1,
      lastMs: spent,
      maxMs: Math.max(t.maxMs, spent),
      totalMs: t.totalMs + spent,
    };
    this.recentFrames.push(spent);
    if (this.recentFrames.length > 256) this.recentFrames.shift();
    this.emitChanges();
    this.kick();
  }

  /** One unit of work: a program settling, a render or a compile. False when nothing is left to do now. */
  private step(canRender: (units: number) => boolean): boolean {
    // Every entry, hidden ones too: a program still compiling holds back the next (see below).
    for (const entry of this.entries.values()) {
      if (entry.slot.poll()) {
        this.settle(entry);
        return true;
      }
    }
    for (const entry of this.entries.values()) {
      if (entry.visible && entry.needsRender && !entry.needsCompile && entry.slot.good) {
        if (!canRender(entry.mode === 'plot' ? entry.size : entry.size * entry.size)) break;
        this.render(entry);
        return true;
      }
    }
    // Cheapest first: a preview with fewer nodes upstream compiles, links and (on a software
    // GPU, which compiles each program at its first draw) draws sooner, so pictures appear
    // from the inputs onwards instead of all waiting behind the biggest shader.
    // Without background compiles, one program at a time: it is drawn as soon as it links.
    if (!this.cache.backgroundCompile && this.cache.pendingCount > 0) return false;
    let next: Entry | null = null;
    let best = Number.POSITIVE_INFINITY;
    for (const entry of this.entries.values()) {
      if (!entry.visible || !entry.needsCompile || !this.doc) continue;
      const cost = this.upstreamCount(entry);
      if (cost < best) {
        best = cost;
        next = entry;
      }
    }
    if (next && this.doc) {
      this.compileEntry(next, this.doc);
      return true;
    }
    return false;
  }

  /** How many root-graph nodes feed an entry's node (a group's inner previews count their instance's); cached per edge list. */
  private upstreamCount(entry: Entry): number {
    const doc = this.doc;
    if (!doc) return 0;
    if (this.upstream?.edges !== doc.edges) this.upstream = { edges: doc.edges, into: null, counts: new Map() };
    const u = this.upstream;
    const node = entry.path.length > 0 ? entry.path[0] : entry.node;
    let count = u.counts.get(node);
    if (count !== undefined) return count + (entry.path.length > 0 ? 1 : 0);
    if (!u.into) {
      u.into = new Map();
      for (const e of doc.edges) {
        const list = u.into.get(e.to.node);
        if (list) list.push(e.from.node);
        else u.into.set(e.to.node, [e.from.node]);
      }
    }
    const seen = new Set<string>([node]);
    const stack = [node];
    while (stack.length) {
      for (const from of u.into.get(stack.pop()!) ?? []) {
        if (seen.has(from)) continue;
        seen.add(from);
        stack.push(from);
      }
    }
    count = seen.size - 1;
    u.counts.set(node, count);
    return count + (entry.path.length > 0 ? 1 : 0);
  }

  private hasWork(): boolean {
    if (this.disposed) return false;
    for (const entry of this.entries.values()) {
      if (!entry.visible) continue;
      if (entry.needsCompile && this.doc) return true;
      if (entry.needsRender && entry.slot.good) return true;
      if (entry.slot.pending) return true;
    }
    return false;
  }

  private compileEntry(entry: Entry, doc: GraphDocument): void {
    entry.needsCompile = false;
    markOnce('tg:preview-compile');
    // The output node's preview is the graph output itself (what the main preview and the CLI show).
    const isOutput = entry.path.length === 0 && doc.nodes.some((n) => n.id === entry.node && n.type === OUTPUT_TYPE);
    const target: CompileTarget = isOutput
      ? { kind: 'output' }
      : { kind: 'node', node: entry.node, port: entry.port, path: entry.path };
    const result = this.compiler.compile(doc, { target });
    const errors = result.diagnostics.filter((d) => d.severity === 'error');
    if (errors.length > 0 || result.source === '') {
      entry.diagnostics = errors.length > 0 ? errors : [noSourceDiagnostic(entry)];
      this.changed.add(entry.key);
      return;
    }
    this.useResult(entry, result);
  }

  /** Points the entry at a compiled result: the same program when the sources are unchanged. */
  private useResult(entry: Entry, result: CompileResult): void {
    const view = this.view(entry, entry.mode === 'sphere' ? 'sphere' : 'slice');
    const vertexSource = viewVertexShader(view);
    const range = entry.display.range;
    const source = range ? rangeFragment(result.source) : result.source;
    const fragmentSource = entry.mode === 'sphere' ? litFragment(source) : source;
    const current = entry.slot.current;
    if (current && current.vertexSource === vertexSource && current.fragmentSource === fragmentSource) {
      current.result = result;
      current.uniforms = uniformInputs(result.uniforms);
      current.stale.clear();
      if (entry.slot.good === current) entry.needsRender = true;
      if (current.program.state === 'ready') this.clearDiagnostics(entry);
      return;
    }
    const compiled: Compiled = {
      result,
      vertexSource,
      fragmentSource,
      program: this.cache.acquire(vertexSource, fragmentSource),
      uniforms: uniformInputs(result.uniforms),
      stale: new Set(),
      time: usesTime(result.source),
      channels: CHANNELS[result.outputType ?? 'vec4'] ?? 4,
      range,
    };
    entry.slot.adopt(compiled);
    if (compiled.program.state !== 'pending') this.settle(entry);
  }

  /** The current program finished: it becomes the good one, or its error is reported. */
  private settle(entry: Entry): void {
    const current = entry.slot.current;
    const state = entry.slot.settle();
    if (!current) return;
    if (state === 'ready') {
      markOnce('tg:preview-linked');
      entry.needsRender = true;
      this.clearDiagnostics(entry);
      return;
    }
    if (state === 'failed') {
      const error = current.program.error;
      const log = error?.log ?? 'the program failed without a log';
      const mapped = error?.stage === 'fragment' ? this.compiler.mapGlslLog(log, current.result) : [];
      entry.diagnostics =
        mapped.length > 0
          ? mapped
          : [
              {
                severity: 'error',
                code: 'glsl',
                message: `The ${error?.stage ?? 'link'} stage failed to compile: ${log.trim()}`,
                node: entry.node,
                path: entry.path,
              },
            ];
      this.changed.add(entry.key);
    }
  }

  private clearDiagnostics(entry: Entry): void {
    if (entry.diagnostics.length === 0) return;
    entry.diagnostics = [];
    this.changed.add(entry.key);
  }

  private render(entry: Entry): void {
    const state = entry.slot.good!;
    entry.needsRender = false;
    markOnce('tg:preview-draw');
    if (entry.needsUniforms && this.doc) {
      entry.needsUniforms = false;
      this.refreshUniforms(state, this.doc);
      if (entry.slot.current && entry.slot.current !== state) this.refreshUniforms(entry.slot.current, this.doc);
    }
    const size = entry.size;
    let pixels: Uint8ClampedArray;
    if (entry.mode === 'plot') {
      const float = this.device.floatTargets !== false;
      const target = this.target(size, 1, float ? 'rgba32f' : 'rgba8');
      // The plot is the slice's middle row: value against texture x.
      this.drawState(entry, state, target, 'slice', size, [0, Math.floor(size / 2), size, 1], false, false);
      const read = this.device.readPixels(target);
      const values = read instanceof Float32Array ? read : Float32Array.from(read, (x) => x / 255);
      pixels = plotPixels(values, state.channels, size, size);
    } else if (!this.cpuImages && this.device.canvasIsScratch && this.device.snapshot && this.device.ensureCanvasSize) {
      // Draw into the scratch drawing buffer and snapshot it on the GPU: no read-back, so
      // this frame never waits for the GPU (or for the page's compositing queued before us).
      this.device.ensureCanvasSize(this.maxSize, this.maxSize);
      this.drawState(entry, state, null, entry.mode, size, [0, 0, size, size], true, !entry.display.raw);
      this.showSnapshot(entry, this.device.snapshot([0, 0, size, size]), size);
      return;
    } else {
      const target = this.target(size, size, 'rgba8');
      this.drawState(entry, state, target, entry.mode, size, [0, 0, size, size], true, !entry.display.raw);
      pixels = flipRows(this.device.readPixels(target) as Uint8Array, size, size);
    }
    if (!entry.surface) entry.surface = this.makeSurface();
    entry.surface.put(pixels, size, size);
    entry.issued = entry.shown = entry.issued + 1;
    markOnce('tg:preview-shown');
    entry.width = size;
    entry.height = size;
    entry.version++;
    this.changed.add(entry.key);
  }

  /** Shows a snapshot when it arrives, unless a newer render of the entry overtook it. */
  private showSnapshot(entry: Entry, snapshot: Promise<ImageBitmap>, size: number): void {
    const seq = ++entry.issued;
    this.snapshots++;
    const done = () => {
      this.snapshots--;
      if (!this.disposed) this.emitChanges();
      if (!this.hasWork() && !this.scheduled && this.snapshots === 0) this.resolveIdle();
    };
    snapshot.then(
      (bitmap) => {
        if (this.disposed || seq < entry.shown || this.entries.get(entry.key) !== entry) {
          bitmap.close();
        } else {
          if (!entry.surface) entry.surface = this.makeSurface();
          if (entry.surface.putBitmap) entry.surface.putBitmap(bitmap);
          entry.shown = seq;
          markOnce('tg:preview-shown');
          entry.width = size;
          entry.height = size;
          entry.version++;
          this.changed.add(entry.key);
        }
        done();
      },
      // A context lost between draw and snapshot: the restore re-renders everything.
      () => {
        if (seq > entry.shown) entry.shown = seq;
        done();
      },
    );
  }

  /** `mapRange`: the picture mapped from the output's range (false: its values, for plots and readouts). */
  private drawState(
    entry: Entry,
    state: Compiled,
    target: TargetHandle | null,
    mode: 'slice' | 'sphere',
    size: number,
    tile: PixelRect,
    lit: boolean,
    mapRange: boolean,
  ): void {
    const view = this.view(entry, mode);
    const uniforms: Record<string, UniformInput> = { ...state.uniforms, ...viewUniforms(view, size, size, tile) };
    if (state.range)
      uniforms.tg_previewRange = { type: 'vec3', value: [state.range[0], state.range[1], mapRange ? 1 : 0] };
    if (mode === 'sphere') {
      uniforms.tg_lighting = { type: 'float', value: lit ? 1 : 0 };
      uniforms.tg_lightDirection = { type: 'vec3', value: headlight(DEFAULT_CAMERA) };
    }
    this.device.draw({
      program: state.program.program!,
      mesh: this.mesh(view.shape),
      target,
      uniforms,
      clear: target?.format === 'rgba32f' ? [0, 0, 0, NO_SURFACE] : [0, 0, 0, 0],
      // Scratch drawing buffer: the image goes in its bottom-left corner.
      viewport: target ? undefined : [0, 0, tile[2], tile[3]],
      depthTest: mode === 'sphere',
    });
  }

  private view(entry: Entry, mode: 'slice' | 'sphere'): SurfaceView {
    if (mode === 'sphere') return { shape: 'sphere', camera: DEFAULT_CAMERA, time: this.time };
    if (entry.display.output) return { shape: 'slice', time: this.time };
    return { shape: 'slice', time: this.time, sliceRect: NODE_SLICE.rect, sliceDepth: NODE_SLICE.depth };
  }

  private mesh(shape: Shape): MeshHandle {
    let mesh = this.meshes.get(shape);
    if (!mesh) {
      mesh = this.device.createMesh(shapeMesh(shape));
      this.meshes.set(shape, mesh);
    }
    return mesh;
  }

  /** Targets are shared by size: every render reads back before the next one draws. */
  private target(width: number, height: number, format: TargetFormat): TargetHandle {
    const key = `${width}x${height}:${format}`;
    let target = this.targets.get(key);
    if (!target) {
      target = this.device.createTarget(width, height, format);
      this.targets.set(key, target);
    }
    return target;
  }

  private evict(): void {
    if (this.entries.size <= this.maxEntries) return;
    const hidden = [...this.entries.values()].filter((e) => !e.visible).sort((a, b) => a.lastSeen - b.lastSeen);
    for (let i = 0; i < hidden.length && this.entries.size > this.maxEntries; i++) this.drop(hidden[i]);
  }

  /** Forgets a preview: its programs go back to the cache, its surface is freed. */
  private drop(entry: Entry): void {
    entry.slot.release();
    entry.surface?.dispose?.();
    this.entries.delete(entry.key);
  }

  private onContextEvent(event: 'lost' | 'restored'): void {
    if (event === 'lost') {
      for (const entry of this.entries.values()) if (entry.surface) this.changed.add(entry.key);
      this.emitChanges();
      return;
    }
    // Restored: ready programs come back by themselves; unfinished ones start again.
    this.pacer.reset();
    this.cache.forgetUnfinished();
    for (const entry of this.entries.values()) {
      if (entry.slot.restored()) entry.needsCompile = true;
      entry.needsRender = true;
    }
    this.kick();
  }

  private emitChanges(): void {
    if (this.changed.size === 0) return;
    const keys = [...this.changed];
    this.changed.clear();
    for (const listener of [...this.listeners]) listener(keys);
  }

  private resolveIdle(): void {
    const waiters = this.idleWaiters;
    this.idleWaiters = [];
    for (const resolve of waiters) resolve();
  }
}

function noSourceDiagnostic(entry: Entry): Diagnostic {
  return {
    severity: 'error',
    code: 'no-source',
    message: `The compiler produced no shader for node "${entry.node}" and gave no reason; check that the node has an output.`,
    node: entry.node,
    path: entry.path,
  };
}
