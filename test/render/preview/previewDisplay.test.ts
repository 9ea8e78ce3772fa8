// Node previews look right the first time: a fresh noise node's picture, rendered by the
// PreviewService on Mesa, is mid-grey on average with a clear pattern (signed values
// mapped from [-1, 1], several cells off the lattice planes), marked so; its 'raw'
// mode shows the values as they are (the negative half black).
import { afterAll, describe, expect, it } from 'vitest';
import type { GraphDocument, NodeInstance } from '../../../src/graph/types';
import { closeSharedDevice } from '../../../src/node/sharedDevice';
import { PreviewService, previewKey } from '../../../src/render/preview/PreviewService';
import type { PreviewSurface } from '../../../src/render/preview/PreviewSurface';
import { requireMesa } from '../../support/requireTools';

afterAll(() => closeSharedDevice());

const SIZE = 64;

/** A surface that keeps the last pixels put. */
class PixelSurface implements PreviewSurface {
  readonly source = {} as CanvasImageSource;
  pixels = new Uint8ClampedArray(0);
  put(pixels: Uint8ClampedArray): void {
    this.pixels = pixels.slice();
  }
}

function docOf(nodes: NodeInstance[], edges: GraphDocument['edges'] = []): GraphDocument {
  return { format: 'texgraph/1', nodes, edges, groups: {} };
}

/** The red and green channels of node `id`'s preview in [0, 1], and the range the image says it maps. */
function preview(
  doc: GraphDocument,
  id: string,
): { red: number[]; green: number[]; range: readonly [number, number] | null } {
  const surfaces: PixelSurface[] = [];
  const service = new PreviewService(requireMesa(), {
    surface: () => {
      const s = new PixelSurface();
      surfaces.push(s);
      return s;
    },
    cpuImages: true,
    schedule: () => {},
  });
  service.setDocument(doc);
  service.setVisible([{ key: previewKey([], id), path: [], node: id, size: SIZE, mode: 'slice' }]);
  service.flush();
  const image = service.get(previewKey([], id));
  const pixels = surfaces[0]?.pixels ?? new Uint8ClampedArray(0);
  service.dispose();
  const red: number[] = [];
  const green: number[] = [];
  for (let i = 0; i < pixels.length; i += 4) {
    red.push(pixels[i] / 255);
    green.push(pixels[i + 1] / 255);
  }
  return { red, green, range: image?.range ?? null };
}

const mean = (a: number[]) => a.reduce((s, v) => s + v, 0) / a.length;
const std = (a: number[]) => Math.sqrt(mean(a.map((v) => (v - mean(a)) ** 2)));

const NOISES = [
  'noise/perlin2',
  'noise/perlin3',
  'noise/perlin3_periodic',
  'noise/perlin4',
  'noise/simplex2',
  'noise/simplex3',
  'noise/simplex4',
  'noise/value3',
  'fractal/fbm',
];

describe('a fresh noise node preview', () => {
  it.each(NOISES)('%s: mid-grey on average with a clear pattern, marked as mapped from [-1, 1]', (type) => {
    const { red, range } = preview(docOf([{ id: 'n', type, position: [0, 0], params: {} }]), 'n');
    expect(red.length).toBe(SIZE * SIZE);
    expect(range).toEqual([-1, 1]);
    // mapped from [-1, 1]: about half of the picture above mid-grey, none of it clipped flat
    expect(mean(red)).toBeGreaterThan(0.35);
    expect(mean(red)).toBeLessThan(0.65);
    expect(std(red)).toBeGreaterThan(0.06);
    expect(red.filter((v) => v === 0).length).toBeLessThan(red.length * 0.02);
  });

  it("in 'raw' mode shows the values as they are: the negative half black, and no signed mark", () => {
    const node: NodeInstance = { id: 'n', type: 'noise/perlin3', position: [0, 0], params: {}, preview: 'raw' };
    const { red, range } = preview(docOf([node]), 'n');
    expect(range).toBe(null);
    const black = red.filter((v) => v === 0).length / red.length;
    expect(black).toBeGreaterThan(0.3);
    expect(black).toBeLessThan(0.7);
  });

  it('cellular noise, in [0, 1] already, is not mapped; ridged is mapped from [0, 2], mid-grey on average', () => {
    const cellular = preview(docOf([{ id: 'n', type: 'noise/cellular3', position: [0, 0], params: {} }]), 'n');
    expect(cellular.range).toBe(null);
    const ridged = preview(docOf([{ id: 'n', type: 'fractal/ridged', position: [0, 0], params: {} }]), 'n');
    expect(ridged.range).toEqual([0, 2]);
    // little of it white, where unmapped most of it is (above 1)
    expect(ridged.red.filter((v) => v === 1).length).toBeLessThan(ridged.red.length * 0.05);
    expect(mean(ridged.red)).toBeGreaterThan(0.3);
    expect(mean(ridged.red)).toBeLessThan(0.7);
  });

  it('shows 4 texture units across, [-1.5, 2.5] in x, at z = 0.3', () => {
    // a node with the position's x and z: x * 0.1 + 0.2 in red, z in green
    const doc = docOf(
      [
        { id: 'pos', type: 'input/position', position: [0, 0], params: {} },
        { id: 'xyz', type: 'vector/split3', position: [100, 0], params: {} },
        { id: 'k', type: 'math/multiply', position: [200, 0], params: { b: 0.1 } },
        { id: 'r', type: 'math/add', position: [300, 0], params: { b: 0.2 } },
        { id: 'rgb', type: 'vector/combine3', position: [400, 0], params: {} },
      ],
      [
        { id: 'e0', from: { node: 'pos', port: 'out' }, to: { node: 'xyz', port: 'v' } },
        { id: 'e1', from: { node: 'xyz', port: 'x' }, to: { node: 'k', port: 'a' } },
        { id: 'e2', from: { node: 'k', port: 'out' }, to: { node: 'r', port: 'a' } },
        { id: 'e3', from: { node: 'r', port: 'out' }, to: { node: 'rgb', port: 'x' } },
        { id: 'e4', from: { node: 'xyz', port: 'z' }, to: { node: 'rgb', port: 'y' } },
      ],
    );
    const { red, green } = preview(doc, 'rgb');
    expect(Math.min(...green)).toBeCloseTo(0.3, 2);
    expect(Math.max(...green)).toBeCloseTo(0.3, 2);
    const row = red.slice((SIZE / 2) * SIZE, (SIZE / 2 + 1) * SIZE);
    // x at the first and last pixel centres: -1.5 and 2.5 less half a pixel each side
    expect((row[0] - 0.2) / 0.1).toBeCloseTo(-1.5 + 2 / SIZE, 0);
    expect((row[SIZE - 1] - 0.2) / 0.1).toBeCloseTo(2.5 - 2 / SIZE, 0);
  });
});

describe('another document opened', () => {
  it('leaves the previous nodes’ previews uncompiled: no "not a node of the graph" errors', () => {
    const service = new PreviewService(requireMesa(), {
      surface: () => new PixelSurface(),
      cpuImages: true,
      schedule: () => {},
    });
    service.setDocument(docOf([{ id: 'old', type: 'noise/perlin3', position: [0, 0], params: {} }]));
    service.setVisible([{ key: previewKey([], 'old'), path: [], node: 'old', size: SIZE, mode: 'slice' }]);
    service.flush();
    // the next document, before the editor's next frame asks for its previews
    service.setDocument(docOf([{ id: 'new', type: 'noise/value3', position: [0, 0], params: {} }]));
    service.flush();
    expect(service.currentDiagnostics()).toEqual([]);
    service.dispose();
  });
});
