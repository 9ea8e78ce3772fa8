import { describe, expect, it } from 'vitest';
import { worldToScreen } from '../../src/editor/camera';
import { nodesInRect } from '../../src/editor/hitTest';
import { HEADER_H, NODE_WIDTH } from '../../src/editor/layout';
import { wirePoint } from '../../src/editor/wires';
import { codeNode, Harness, makeDoc, NOISE_CODE, TINT_CODE } from './harness';

function setup() {
  const doc = makeDoc(
    [codeNode('a', NOISE_CODE, 0, 0), codeNode('b', TINT_CODE, 400, 40)],
    [{ id: 'e1', from: { node: 'a', port: 'out' }, to: { node: 'b', port: 'x' } }],
  );
  return new Harness(doc);
}

describe('hitTest', () => {
  it('finds ports from the code node signature, outputs on the right edge and inputs on the left', () => {
    const h = setup();
    const a = h.layouts().get('a')!;
    expect(a.outputs.map((p) => [p.name, p.type])).toEqual([['out', 'float']]);
    expect(a.inputs.map((p) => [p.name, p.type])).toEqual([
      ['p', 'vec3'],
      ['scale', 'float'],
    ]);
    expect(a.outputs[0].socket.x).toBe(NODE_WIDTH);
    expect(a.inputs[0].socket.x).toBe(0);
  });

  it('hits a socket within a few screen pixels, at any zoom', () => {
    const h = setup();
    const s = h.layouts().get('a')!.outputs[0].socket;
    for (const zoom of [0.5, 1, 4]) {
      h.cam = { ...h.cam, zoom };
      const screen = worldToScreen(h.cam, s);
      const hit = h.hit(h.at({ x: screen.x + 6, y: screen.y - 3 }).world);
      expect(hit.kind).toBe('socket');
      const far = h.hit(h.at({ x: screen.x + 14, y: screen.y }).world);
      expect(far.kind).not.toBe('socket');
    }
  });

  it('tells header, widget and body apart', () => {
    const h = setup();
    const l = h.layouts().get('a')!;
    expect(h.hit({ x: 20, y: HEADER_H / 2 }).kind).toBe('header');
    const scale = l.widgets.find((w) => w.param === 'scale')!;
    const hit = h.hit({ x: scale.rect.x + 5, y: scale.rect.y + 5 });
    expect(hit).toMatchObject({ kind: 'widget', node: 'a' });
    // a connected input shows a label, not a widget
    const b = h.layouts().get('b')!;
    expect(b.widgets.find((w) => w.param === 'x')?.kind).toBe('label');
  });

  it('hides widgets from picking when zoomed far out (they are not drawn)', () => {
    const h = setup();
    h.cam = { ...h.cam, zoom: 0.2 };
    const scale = h
      .layouts()
      .get('a')!
      .widgets.find((w) => w.param === 'scale')!;
    expect(h.hit({ x: scale.rect.x + scale.rect.w / 2, y: scale.rect.y + 5 }).kind).toBe('node');
  });

  it('hits the wire along its curve and not away from it', () => {
    const h = setup();
    const from = h.layouts().get('a')!.outputs[0].socket;
    const to = h.layouts().get('b')!.inputs[0].socket;
    const mid = wirePoint(from, to, 0.5);
    expect(h.hit(mid)).toMatchObject({ kind: 'wire', edge: { id: 'e1' } });
    expect(h.hit({ x: mid.x, y: mid.y + 30 }).kind).toBe('empty');
  });

  it('topmost node wins where nodes overlap', () => {
    const h = new Harness(makeDoc([codeNode('under', NOISE_CODE, 0, 0), codeNode('over', NOISE_CODE, 20, 10)]));
    expect(h.hit({ x: 60, y: 60 })).toMatchObject({ node: 'over' });
  });

  it('box selects overlapping nodes only', () => {
    const h = setup();
    expect(nodesInRect(h.layouts(), { x: -10, y: -10, w: 50, h: 50 })).toEqual(['a']);
    expect(nodesInRect(h.layouts(), { x: -10, y: -10, w: 1000, h: 100 }).sort()).toEqual(['a', 'b']);
  });
});
