/**
 * Programs keyed by a hash of (vertex source, fragment source). The compiler's source
 * depends only on graph structure, so a parameter edit finds its program here and costs
 * no compile and no link. Unused programs stay a while (undo, toggling a setting back)
 * and are evicted oldest first beyond `maxUnused`.
 */
import type { Device, ProgramError, ProgramHandle, ProgramResult } from '../Device';
import { hashSources } from './hashSources';

/** A device that can finish compiles in the background (WebGL2Device with KHR_parallel_shader_compile). */
export interface ParallelCompileDevice extends Device {
  beginProgram(vertexSource: string, fragmentSource: string): { readonly id: number };
  pollProgram(pending: { readonly id: number }): ProgramResult | null;
  /** False when the driver cannot compile in the background (no KHR_parallel_shader_compile): then polling blocks. */
  readonly parallelCompile?: boolean;
  fence?(): WebGLSync | null;
  fenceDone?(sync: WebGLSync): boolean;
}

/** The state of one cached program. */
export type CachedProgramState = 'pending' | 'ready' | 'failed';

/** One entry: shared by every preview whose sources are the same. */
export interface CachedProgram {
  readonly key: string;
  readonly vertexSource: string;
  readonly fragmentSource: string;
  readonly state: CachedProgramState;
  /** Set when state is 'ready'. */
  readonly program: ProgramHandle | null;
  /** Set when state is 'failed': the driver's log for the failing stage. */
  readonly error: ProgramError | null;
}

interface Entry {
  key: string;
  vertexSource: string;
  fragmentSource: string;
  state: CachedProgramState;
  program: ProgramHandle | null;
  error: ProgramError | null;
  pending: { readonly id: number } | null;
  /** Without background compiles: a fence after the link, so the status is asked for only once the GPU got there. */
  fence: WebGLSync | null;
  refs: number;
  lastUsed: number;
}

/** Options of a ProgramCache. */
export interface ProgramCacheOptions {
  /** How many programs no preview uses are kept for reuse; default 64. */
  readonly maxUnused?: number;
}

function isParallel(device: Device): device is ParallelCompileDevice {
  const d = device as Partial<ParallelCompileDevice>;
  return typeof d.beginProgram === 'function' && typeof d.pollProgram === 'function';
}

/** Reference-counted programs by source hash; see the file comment. */
export class ProgramCache {
  private readonly entries = new Map<string, Entry>();
  private readonly maxUnused: number;
  private clock = 0;

  constructor(
    private readonly device: Device,
    options: ProgramCacheOptions = {},
  ) {
    this.maxUnused = options.maxUnused ?? 64;
  }

  /**
   * Whether programs compile in the background (KHR_parallel_shader_compile or a device
   * without polling). Without it, a scheduler should start one program at a time: each
   * waits behind every compile queued before it on the GPU, so queueing all of them delays
   * the first picture until the last has compiled.
   */
  get backgroundCompile(): boolean {
    return !isParallel(this.device) || this.device.parallelCompile !== false;
  }

  /** Programs in use that were started and have not finished yet. */
  get pendingCount(): number {
    let n = 0;
    for (const e of this.entries.values()) if (e.state === 'pending' && e.refs > 0) n++;
    return n;
  }

  /** Programs that linked and are held (used or kept for reuse). */
  get size(): number {
    let n = 0;
    for (const e of this.entries.values()) if (e.state === 'ready') n++;
    return n;
  }

  /** The program for these sources, started when new; counts as one use until `release`. */
  acquire(vertexSource: string, fragmentSource: string): CachedProgram {
    const entry = this.lookup(vertexSource, fragmentSource) ?? this.start(vertexSource, fragmentSource);
    entry.refs++;
    entry.lastUsed = ++this.clock;
    this.poll(entry);
    return entry;
  }

  /** Advances a pending program; returns its state. */
  update(program: CachedProgram): CachedProgramState {
    const entry = this.entries.get(program.key);
    if (!entry) return program.state;
    this.poll(entry);
    return entry.state;
  }

  /** Ends one use; the program is kept for reuse until evicted. */
  release(program: CachedProgram): void {
    const entry = this.entries.get(program.key);
    if (!entry || entry.refs === 0) return;
    entry.refs--;
    entry.lastUsed = ++this.clock;
    if (entry.refs === 0) this.evict();
  }

  /**
   * Drops entries that never finished (a context loss fails them without any fault in the
   * sources) so the next acquire starts them again. Ready programs survive: the device
   * rebuilds them.
   */
  forgetUnfinished(): void {
    for (const [key, entry] of this.entries) {
      if (entry.state === 'pending' || (entry.state === 'failed' && entry.error?.log.includes('context is lost'))) {
        this.entries.delete(key);
      }
    }
  }

  /** Deletes every program. */
  dispose(): void {
    for (const entry of this.entries.values()) if (entry.program) this.device.deleteProgram(entry.program);
    this.entries.clear();
  }

  private lookup(vertexSource: string, fragmentSource: string): Entry | undefined {
    const base = hashSources(vertexSource, fragmentSource);
    // A hash collision is astronomically unlikely but cheap to rule out: compare the sources.
    for (let i = 0; ; i++) {
      const entry = this.entries.get(i === 0 ? base : `${base}#${i}`);
      if (!entry) return undefined;
      if (entry.vertexSource === vertexSource && entry.fragmentSource === fragmentSource) return entry;
    }
  }

  private start(vertexSource: string, fragmentSource: string): Entry {
    const base = hashSources(vertexSource, fragmentSource);
    let key = base;
    for (let i = 1; this.entries.has(key); i++) key = `${base}#${i}`;
    const entry: Entry = {
      key,
      vertexSource,
      fragmentSource,
      state: 'pending',
      program: null,
      error: null,
      pending: null,
      fence: null,
      refs: 0,
      lastUsed: 0,
    };
    if (isParallel(this.device)) {
      entry.pending = this.device.beginProgram(vertexSource, fragmentSource);
      // Asking for the link status of a program the GPU process has not reached blocks the page
      // until it has (SwiftShader compiles the shaders queued before it first): wait for a fence.
      if (this.device.parallelCompile === false && this.device.fence) entry.fence = this.device.fence();
    } else this.settle(entry, this.device.createProgram(vertexSource, fragmentSource));
    this.entries.set(key, entry);
    return entry;
  }

  private poll(entry: Entry): void {
    if (entry.state !== 'pending' || !entry.pending || !isParallel(this.device)) return;
    if (entry.fence && this.device.fenceDone) {
      if (!this.device.fenceDone(entry.fence)) return;
      entry.fence = null;
    }
    const result = this.device.pollProgram(entry.pending);
    if (result) this.settle(entry, result);
  }

  private settle(entry: Entry, result: ProgramResult): void {
    entry.pending = null;
    if (result.ok) {
      entry.state = 'ready';
      entry.program = result.program;
    } else {
      entry.state = 'failed';
      entry.error = result.error;
    }
  }

  private evict(): void {
    const unused = [...this.entries.values()].filter((e) => e.refs === 0).sort((a, b) => a.lastUsed - b.lastUsed);
    for (let i = 0; i < unused.length - this.maxUnused; i++) {
      const entry = unused[i];
      if (entry.program) this.device.deleteProgram(entry.program);
      this.entries.delete(entry.key);
    }
  }
}
