import { describe, expect, it } from 'vitest';
import type { Edge, GraphDocument, NodeInstance } from '../../../src/graph/types';
import { PreviewService, previewKey, type PreviewRequest } from '../../../src/render/preview/PreviewService';
import type { PreviewSurface } from '../../../src/render/preview/PreviewSurface';
import { FakeCompiler } from './FakeCompiler';
import { FakeDevice } from './FakeDevice';
import { node } from './graphParts';

const edge = (from: string, to: string, port = 'a'): Edge => ({
  id: `${from}-${to}-${port}`,
  from: { node: from, port: 'out' },
  to: { node: to, port },
});

// noise -> mix -> out ; side -> sideSink (not upstream of mix)
const doc0: GraphDocument = {
  format: 'texgraph/1',
  nodes: [
    node('noise', 'noise/perlin3', { scale: 2 }),
    node('mix', 'math/add', { b: 0.5 }),
    node('side', 'code', {}, 'float f() { return 1.0; }'),
    node('sideSink', 'math/add'),
    node('out', 'output/surface'),
  ],
  edges: [edge('noise', 'mix'), edge('mix', 'out', 'color'), edge('side', 'sideSink')],
  groups: {},
};
const edit = (doc: GraphDocument, id: string, f: (n: NodeInstance) => NodeInstance): GraphDocument => ({
  ...doc,
  nodes: doc.nodes.map((n) => (n.id === id ? f(n) : n)),
});
const request = (id: string, size = 64, mode: PreviewRequest['mode'] = 'slice'): PreviewRequest => ({
  key: previewKey([], id),
  path: [],
  node: id,
  size,
  mode,
});
const ALL = ['noise', 'mix', 'side', 'sideSink', 'out'].map((id) => request(id));

class RecordingSurface implements PreviewSurface {
  readonly source = {} as CanvasImageSource;
  puts = 0;
  bitmaps = 0;
  put(): void {
    this.puts++;
  }
  putBitmap(): void {
    this.bitmaps++;
  }
}

/** A device whose drawing buffer can be snapshotted (as WebGL2Device's can in a browser). */
class SnapshotDevice extends FakeDevice {
  readonly canvasIsScratch = true;
  snapshots = 0;
  reads = 0;
  ensureCanvasSize(): void {}
  snapshot(): Promise<ImageBitmap> {
    this.snapshots++;
    return Promise.resolve({ close() {} } as ImageBitmap);
  }
  override readPixels(t: Parameters<FakeDevice['readPixels']>[0]): Uint8Array | Float32Array {
    this.reads++;
    return super.readPixels(t);
  }
}

function setUp(options: { budget?: number; costMs?: number } = {}) {
  const device = new FakeDevice();
  const compiler = new FakeCompiler();
  let clock = 0;
  const frames: (() => void)[] = [];
  // Each compile "takes" costMs, so the frame budget can be tested deterministically.
  const timed = Object.assign(Object.create(compiler) as FakeCompiler, {
    compile: (...args: Parameters<FakeCompiler['compile']>) => {
      clock += options.costMs ?? 0;
      return compiler.compile(...args);
    },
  });
  const service = new PreviewService(device, {
    compiler: timed,
    budgetMsPerFrame: options.budget ?? 1000,
    surface: () => new RecordingSurface(),
    schedule: (cb) => frames.push(cb),
    now: () => clock,
  });
  const runFrames = () => {
    let n = 0;
    for (; frames.length > 0 && n < 1000; n++) frames.shift()!();
    return n;
  };
  return { device, compiler, service, runFrames, frames };
}

describe('PreviewService images', () => {
  const render = async (cpuImages: boolean) => {
    const device = new SnapshotDevice();
    const surfaces: RecordingSurface[] = [];
    const frames: (() => void)[] = [];
    const service = new PreviewService(device, {
      compiler: new FakeCompiler(),
      cpuImages,
      surface: () => (surfaces.push(new RecordingSurface()), surfaces.at(-1)!),
      schedule: (cb) => frames.push(cb),
    });
    service.setDocument(doc0);
    service.setVisible([request('noise'), request('mix')]);
    while (frames.length > 0) frames.shift()!();
    await service.whenIdle();
    return { device, surfaces, service };
  };

  it('keeps GPU snapshots by default: no read-back', async () => {
    const { device, surfaces, service } = await render(false);
    expect(device.snapshots).toBe(2);
    expect(device.reads).toBe(0);
    expect(surfaces.reduce((n, s) => n + s.bitmaps, 0)).toBe(2);
    expect(service.get(previewKey([], 'noise'))?.version).toBe(1);
  });

  it('reads pixels back into CPU surfaces for a CPU-rasterized editor (cpuImages)', async () => {
    const { device, surfaces, service } = await render(true);
    expect(device.snapshots).toBe(0);
    expect(device.reads).toBe(2);
    expect(surfaces.reduce((n, s) => n + s.puts, 0)).toBe(2);
    expect(surfaces.reduce((n, s) => n + s.bitmaps, 0)).toBe(0);
    expect(service.get(previewKey([], 'mix'))?.version).toBe(1);
  });
});

describe('PreviewService', () => {
  it('renders every visible preview once, one program per target', () => {
    const { device, service, runFrames } = setUp();
    service.setDocument(doc0);
    service.setVisible(ALL);
    runFrames();
    for (const r of ALL) expect(service.get(r.key)?.version).toBe(1);
    expect(device.links).toBe(5);
    expect(service.stats.cachedPrograms).toBe(5);
    expect(service.busy).toBe(false);
  });

  it('updates uniforms on a parameter edit: 0 compiles, 0 links, only the affected previews redraw', () => {
    const { device, compiler, service, runFrames } = setUp();
    service.setDocument(doc0);
    service.setVisible(ALL);
    runFrames();
    const before = device.stats;
    const calls = compiler.calls.length;
    service.setDocument(edit(doc0, 'noise', (n) => ({ ...n, params: { scale: 7 } })));
    runFrames();
    expect(device.stats.programLinks - before.programLinks).toBe(0);
    expect(device.stats.shaderCompiles - before.shaderCompiles).toBe(0);
    expect(compiler.calls.length).toBe(calls);
    // noise, mix and out use u_noise_scale; side and sideSink do not.
    expect(ALL.map((r) => service.get(r.key)?.version)).toEqual([2, 2, 1, 1, 2]);
    const last = device.drawsLog[device.drawsLog.length - 1];
    expect(last.uniforms.u_noise_scale?.value).toBe(7);
    // Untouched parameters keep their uniforms without being recomputed.
    expect(last.uniforms.u_mix_b?.value).toBe(0.5);
    expect(compiler.recomputed.every((b) => b.node === 'noise')).toBe(true);
    expect(compiler.recomputed.length).toBe(3);
  });

  it('recompiles only targets downstream of a structural edit, and relinks only changed sources', () => {
    const { device, compiler, service, runFrames } = setUp();
    service.setDocument(doc0);
    service.setVisible(ALL);
    runFrames();
    compiler.calls.length = 0;
    const links = device.links;
    service.setDocument(edit(doc0, 'side', (n) => ({ ...n, code: 'float f() { return 2.0; }' })));
    runFrames();
    expect(compiler.calls.sort()).toEqual(['side', 'sideSink']);
    expect(device.links - links).toBe(2);
    expect(service.get(previewKey([], 'mix'))?.version).toBe(1);
  });

  it('does no GL work when a recompiled source is unchanged', () => {
    const { device, service, runFrames } = setUp();
    service.setDocument(doc0);
    service.setVisible(ALL);
    runFrames();
    const links = device.links;
    // A wire removed and added back: structural, but the same source in the end.
    service.setDocument({ ...doc0, edges: doc0.edges.filter((e) => e.to.node !== 'sideSink') });
    service.setDocument(doc0);
    runFrames();
    expect(device.links).toBe(links);
  });

  it('keeps the last good image and reports the error when the GLSL fails; recovers when fixed', () => {
    const { device, service, runFrames } = setUp();
    service.setDocument(doc0);
    service.setVisible(ALL);
    runFrames();
    const key = previewKey([], 'sideSink');
    const good = service.get(key)!;
    service.setDocument(edit(doc0, 'side', (n) => ({ ...n, code: 'float f() { return 1.0 #error }' })));
    runFrames();
    const broken = service.get(key)!;
    expect(broken.version).toBe(good.version);
    expect(broken.source).toBe(good.source);
    expect(broken.stale).toBe(true);
    expect(broken.diagnostics[0]?.node).toBe('side');
    expect(broken.diagnostics[0]?.message).toContain('syntax error');
    // Unrelated previews are untouched and clean.
    expect(service.get(previewKey([], 'out'))?.diagnostics).toEqual([]);
    const links = device.links;
    service.setDocument(doc0);
    runFrames();
    const fixed = service.get(key)!;
    expect(fixed.diagnostics).toEqual([]);
    expect(fixed.stale).toBe(false);
    expect(fixed.version).toBe(good.version + 1);
    // The good program was still cached: fixing the error costs no link.
    expect(device.links).toBe(links);
  });

  it('does not render previews that are off screen or too small, and renders them when they come into view', () => {
    const { service, runFrames } = setUp();
    service.setDocument(doc0);
    service.setVisible([request('noise'), request('mix', 8)]);
    runFrames();
    expect(service.get(previewKey([], 'noise'))?.version).toBe(1);
    expect(service.get(previewKey([], 'mix'))).toBeNull();
    expect(service.get(previewKey([], 'out'))).toBeNull();
    service.setVisible([request('out')]);
    runFrames();
    expect(service.get(previewKey([], 'out'))?.version).toBe(1);
  });

  it('spreads compiles over frames within the budget', () => {
    const { service, runFrames, frames } = setUp({ budget: 6, costMs: 5 });
    service.setDocument(doc0);
    service.setVisible(ALL);
    expect(frames.length).toBe(1);
    frames.shift()!();
    // 5 ms per compile and a 6 ms budget: two compiles fit (the second starts before the deadline), not five.
    const compiled = ALL.filter((r) => service.get(r.key) !== null).length;
    expect(compiled).toBeLessThanOrEqual(2);
    expect(compiled).toBeGreaterThanOrEqual(1);
    expect(runFrames()).toBeGreaterThanOrEqual(2);
    expect(ALL.every((r) => service.get(r.key)?.version === 1)).toBe(true);
  });

  it('re-renders when the size bucket changes, not on every zoom step', () => {
    const { service, runFrames } = setUp();
    service.setDocument(doc0);
    service.setVisible([request('noise', 40)]);
    runFrames();
    service.setVisible([request('noise', 50)]); // same 64 px bucket
    runFrames();
    expect(service.get(previewKey([], 'noise'))?.version).toBe(1);
    service.setVisible([request('noise', 100)]);
    runFrames();
    const image = service.get(previewKey([], 'noise'))!;
    expect(image.version).toBe(2);
    expect(image.width).toBe(128);
  });

  it('builds a separate lit program for sphere mode, and switching back reuses the slice program', () => {
    const { device, service, runFrames } = setUp();
    service.setDocument(doc0);
    service.setVisible([request('noise')]);
    runFrames();
    service.setVisible([request('noise', 64, 'sphere')]);
    runFrames();
    const sphereDraw = device.drawsLog[device.drawsLog.length - 1];
    expect(sphereDraw.uniforms.tg_lighting?.value).toBe(1);
    expect(sphereDraw.depthTest).toBe(true);
    const links = device.links;
    expect(links).toBe(2);
    service.setVisible([request('noise')]);
    runFrames();
    expect(device.links).toBe(links);
  });

  it('reports a graph error without an image and without GL work', () => {
    const { device, service, runFrames } = setUp();
    service.setDocument(doc0);
    service.setVisible([request('ghost')]);
    runFrames();
    const image = service.get(previewKey([], 'ghost'))!;
    expect(image.diagnostics[0]?.code).toBe('unknown-node');
    expect(image.version).toBe(0);
    expect(device.links).toBe(0);
  });

  it('forgets the preview of a node that leaves the graph (deleted, or moved into a group): no error is left behind', () => {
    const { service, runFrames } = setUp();
    service.setDocument(doc0);
    service.setVisible(ALL);
    runFrames();
    expect(service.get(previewKey([], 'side'))?.version).toBeGreaterThan(0);
    // the next frame's requests come after the document: compiling 'side' first would say "no node side"
    service.setDocument({ ...doc0, nodes: doc0.nodes.filter((n) => n.id !== 'side'), edges: doc0.edges.slice(0, 2) });
    runFrames();
    expect(service.currentDiagnostics()).toEqual([]);
    expect(service.get(previewKey([], 'side'))).toBeNull();
    // undo: the node is back, and so is its preview when it is drawn again
    service.setDocument(doc0);
    service.setVisible(ALL);
    runFrames();
    expect(service.get(previewKey([], 'side'))?.version).toBeGreaterThan(0);
    expect(service.currentDiagnostics()).toEqual([]);
  });

  it('notifies listeners with the keys that changed', () => {
    const { service, runFrames } = setUp();
    const seen: string[][] = [];
    service.onChange((keys) => seen.push([...keys]));
    service.setDocument(doc0);
    service.setVisible([request('noise'), request('side')]);
    runFrames();
    expect(seen.flat().sort()).toEqual([previewKey([], 'noise'), previewKey([], 'side')].sort());
  });
});
