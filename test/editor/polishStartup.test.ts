/**
 * Start-up scheduling on a GPU without background compiles (SwiftShader in Chromium): link
 * status is asked for only once a fence after the link has passed (asking earlier blocks
 * the page behind every compile queued before), one program is in flight at a time, and
 * previews with fewer nodes upstream go first, each drawn as soon as it links.
 */
import { describe, expect, it } from 'vitest';
import type { Edge, GraphDocument, NodeInstance } from '../../src/graph/types';
import type { DrawParams, ProgramResult } from '../../src/render/Device';
import { PreviewService, previewKey } from '../../src/render/preview/PreviewService';
import type { PreviewSurface } from '../../src/render/preview/PreviewSurface';
import { ProgramCache } from '../../src/render/preview/ProgramCache';
import { FakeCompiler } from '../render/preview/FakeCompiler';
import { FakeDevice } from '../render/preview/FakeDevice';

/** A device on a serial "GPU": a link is done once the GPU has worked through it; fences pass in order. */
class SerialGpu extends FakeDevice {
  parallelCompile = false;
  readonly log: string[] = [];
  private readonly results = new Map<number, ProgramResult>();
  private readonly fences = new Map<object, number>();
  private reached = 0;
  private issued = 0;
  /** Status queries for links the GPU had not reached: each would block the page. */
  blockingPolls = 0;

  beginProgram(vs: string, fs: string): { readonly id: number } {
    const id = ++this.issued;
    this.results.set(id, this.createProgram(vs, fs));
    this.log.push(`link ${[...fs.matchAll(/\/\/ (\w+)/g)].at(-1)?.[1] ?? ''}`);
    return { id };
  }

  pollProgram(p: { readonly id: number }): ProgramResult | null {
    if (p.id > this.reached) this.blockingPolls++;
    this.reached = Math.max(this.reached, p.id);
    return this.results.get(p.id)!;
  }

  fence(): WebGLSync {
    const f = {} as WebGLSync;
    this.fences.set(f, this.issued);
    return f;
  }

  fenceDone(f: WebGLSync): boolean {
    return this.reached >= (this.fences.get(f) ?? 0);
  }

  override draw(params: DrawParams): void {
    super.draw(params);
    this.log.push('draw');
  }

  /** The GPU works through one more queued link. */
  tick(): void {
    if (this.reached < this.issued) this.reached++;
  }
}

describe('program cache on a serial GPU', () => {
  it('waits for the fence before asking for the link status, so the page never blocks', () => {
    const gpu = new SerialGpu();
    const cache = new ProgramCache(gpu);
    expect(cache.backgroundCompile).toBe(false);
    const a = cache.acquire('vs', 'fs // a');
    const b = cache.acquire('vs', 'fs // b');
    expect([a.state, b.state]).toEqual(['pending', 'pending']);
    expect(cache.pendingCount).toBe(2);
    expect(cache.update(b)).toBe('pending');
    gpu.tick();
    expect(cache.update(a)).toBe('ready');
    expect(cache.update(b)).toBe('pending');
    gpu.tick();
    expect(cache.update(b)).toBe('ready');
    expect(gpu.blockingPolls).toBe(0);
    expect(cache.pendingCount).toBe(0);
  });

  it('polls a device with background compiles directly', () => {
    const gpu = new SerialGpu();
    gpu.parallelCompile = true;
    const cache = new ProgramCache(gpu);
    expect(cache.backgroundCompile).toBe(true);
    expect(cache.acquire('vs', 'fs // a').state).toBe('ready');
  });
});

const node = (id: string): NodeInstance => ({ id, type: 'math/add', position: [0, 0], params: {} });
const edge = (from: string, to: string): Edge => ({
  id: `${from}-${to}`,
  from: { node: from, port: 'out' },
  to: { node: to, port: 'a' },
});

describe('preview start-up order on a serial GPU', () => {
  it('compiles previews with fewer nodes upstream first, one at a time, each drawn as soon as it links', () => {
    const gpu = new SerialGpu();
    // a chain a -> b -> c -> d, listed end first: insertion order would compile d first
    const doc: GraphDocument = {
      format: 'texgraph/1',
      nodes: [node('d'), node('c'), node('b'), node('a')],
      edges: [edge('a', 'b'), edge('b', 'c'), edge('c', 'd')],
      groups: {},
    };
    const frames: (() => void)[] = [];
    const surface = (): PreviewSurface => ({ source: {} as CanvasImageSource, put() {} });
    const service = new PreviewService(gpu, {
      compiler: new FakeCompiler(),
      budgetMsPerFrame: 1000,
      surface,
      schedule: (cb) => frames.push(cb),
    });
    service.setDocument(doc);
    service.setVisible(
      ['d', 'c', 'b', 'a'].map((id) => ({
        key: previewKey([], id),
        path: [],
        node: id,
        size: 64,
        mode: 'slice' as const,
      })),
    );
    for (let i = 0; i < 60 && frames.length; i++) {
      frames.shift()!();
      gpu.tick();
    }
    // inputs first, and each preview drawn before the next link is queued behind it
    expect(gpu.log).toEqual(['link a', 'draw', 'link b', 'draw', 'link c', 'draw', 'link d', 'draw']);
    expect(gpu.blockingPolls).toBe(0);
    expect(['a', 'b', 'c', 'd'].every((id) => (service.get(previewKey([], id))?.version ?? 0) > 0)).toBe(true);
  });
});
