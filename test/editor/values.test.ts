import { colorToCss } from '../../src/editor/draw/canvasUtil';
import { describe, expect, it } from 'vitest';
import { copyNodes, instantiate, parseClipboard } from '../../src/editor/clipboard';
import { parseNumberEntry } from '../../src/editor/widgets/WidgetPopups';
import { hexToRgb, hsvToRgb, rgbToHex, rgbToHsv } from '../../src/editor/widgets/colorSpace';
import { evalRamp } from '../../src/editor/widgets/RampEditor';
import { codeTextAlpha, detailAlpha, HEADER_TITLE_ZOOM, titleInHeader } from '../../src/editor/semanticZoom';
import { codeNode, NOISE_CODE, TINT_CODE } from './harness';

describe('typed entry', () => {
  it('accepts numbers and arithmetic, rejects anything else', () => {
    expect(parseNumberEntry('2.5')).toBe(2.5);
    expect(parseNumberEntry(' -3 ')).toBe(-3);
    expect(parseNumberEntry('1/4 + 2*3')).toBe(6.25);
    expect(parseNumberEntry('(1+2)*-2')).toBe(-6);
    expect(parseNumberEntry('1e-2')).toBe(0.01);
    expect(parseNumberEntry('0,5')).toBe(0.5);
    for (const bad of ['', 'abc', '1+', '2**3', 'alert(1)', '1/0']) expect(parseNumberEntry(bad)).toBeNull();
  });
});

describe('colour conversions', () => {
  it('shows a graph colour as stored: sRGB-encoded, so a swatch matches the preview (#808080 is 0.5)', () => {
    expect(colorToCss([0.5, 0.5, 0.5, 1])).toBe('rgba(128, 128, 128, 1)');
    expect(colorToCss([1, 0, 0.25, 0.5])).toBe('rgba(255, 0, 64, 0.5)');
    expect(colorToCss([2, -1, 0])).toBe('rgba(255, 0, 0, 1)');
  });
  it('HSV round-trips and hex parses', () => {
    expect(hsvToRgb(0, 1, 1)).toEqual([1, 0, 0]);
    expect(hsvToRgb(1 / 3, 1, 1).map((v) => Math.round(v * 1000) / 1000)).toEqual([0, 1, 0]);
    const [h, s, v] = rgbToHsv(0.2, 0.4, 0.8);
    expect(hsvToRgb(h, s, v).map((x) => Math.round(x * 1e6) / 1e6)).toEqual([0.2, 0.4, 0.8]);
    expect(hexToRgb('#ff8000')).toEqual([1, 128 / 255, 0]);
    expect(hexToRgb('#f80')).toEqual([1, 136 / 255, 0]);
    expect(hexToRgb('nope')).toBeNull();
    expect(rgbToHex([1, 128 / 255, 0])).toBe('#ff8000');
  });
});

describe('ramp evaluation (new stops take the colour already there)', () => {
  const ramp = {
    interpolation: 'linear' as const,
    stops: [
      { pos: 1, color: [1, 1, 1, 1] as const },
      { pos: 0, color: [0, 0, 0, 1] as const },
    ],
  };
  it('interpolates between sorted stops and clamps outside them', () => {
    expect(evalRamp(ramp, 0.25)).toEqual([0.25, 0.25, 0.25, 1]);
    expect(evalRamp(ramp, -1)).toEqual([0, 0, 0, 1]);
    expect(evalRamp({ ...ramp, interpolation: 'constant' }, 0.9)).toEqual([0, 0, 0, 1]);
    expect(evalRamp({ ...ramp, interpolation: 'smooth' }, 0.25)[0]).toBeCloseTo(0.15625, 9);
  });
});

describe('clipboard', () => {
  it('copies the selection with its inner edges and pastes it with fresh ids at a point', () => {
    const nodes = [
      codeNode('a', NOISE_CODE, 100, 100),
      codeNode('b', TINT_CODE, 300, 150),
      codeNode('c', TINT_CODE, 0, 0),
    ];
    const edges = [
      { id: 'e1', from: { node: 'a', port: 'out' }, to: { node: 'b', port: 'x' } },
      { id: 'e2', from: { node: 'a', port: 'out' }, to: { node: 'c', port: 'x' } },
    ];
    const data = parseClipboard(JSON.stringify(copyNodes(nodes, edges, new Set(['a', 'b']))))!;
    expect(data.nodes.map((n) => n.id)).toEqual(['a', 'b']);
    expect(data.edges.map((e) => e.id)).toEqual(['e1']);
    const pasted = instantiate(data, ['a', 'b', 'c'], ['e1', 'e2'], [1000, 2000]);
    const ids = pasted.nodes.map((n) => n.id);
    expect(ids.some((id) => ['a', 'b', 'c'].includes(id))).toBe(false);
    expect(pasted.nodes[0].position).toEqual([1000, 2000]);
    expect(pasted.nodes[1].position).toEqual([1200, 2050]);
    expect(pasted.edges).toEqual([
      {
        id: expect.not.stringMatching(/^e[12]$/),
        from: { node: ids[0], port: 'out' },
        to: { node: ids[1], port: 'x' },
      },
    ]);
    expect(parseClipboard('{"format":"other"}')).toBeNull();
    expect(parseClipboard('not json')).toBeNull();
  });
});

describe('semantic zoom', () => {
  it('is continuous: no level jumps between nearby zooms', () => {
    for (const f of [detailAlpha, (z: number) => codeTextAlpha(3.4, z)]) {
      for (let z = 0.08; z < 16; z *= 1.01) expect(Math.abs(f(z * 1.01) - f(z))).toBeLessThan(0.12);
    }
  });
  it('shows cards far away, details close up and code text only when readable', () => {
    expect(detailAlpha(0.2)).toBe(0);
    expect(titleInHeader(0.2, true)).toBe(false); // above the card
    expect(detailAlpha(1)).toBe(1);
    expect(titleInHeader(1, true)).toBe(true);
    expect(titleInHeader(1, false)).toBe(false); // a title the header would cut stays above the card, whole
    expect(codeTextAlpha(3.4, 1)).toBe(0); // 3.4 px on screen: unreadable, drawn as silhouettes
    expect(codeTextAlpha(3.4, 3)).toBe(1);
  });
  it('puts a title in one place at each zoom: the header from HEADER_TITLE_ZOOM, above the card below it', () => {
    expect(titleInHeader(HEADER_TITLE_ZOOM * 0.99, true)).toBe(false);
    expect(titleInHeader(HEADER_TITLE_ZOOM, true)).toBe(true);
  });
});
