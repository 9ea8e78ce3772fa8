import { describe, expect, it } from 'vitest';
import { worldToScreen } from '../../../src/editor/camera';
import { ToolManager } from '../../../src/editor/tools/ToolManager';
import { codeNode, Harness, makeDoc, NOISE_CODE, TINT_CODE } from '../harness';

function setup(edges = true) {
  const doc = makeDoc(
    [
      codeNode('a', NOISE_CODE, 0, 0, { scale: 2 }),
      codeNode('b', TINT_CODE, 400, 40),
      codeNode('c', TINT_CODE, 400, 500),
    ],
    edges ? [{ id: 'e1', from: { node: 'a', port: 'out' }, to: { node: 'b', port: 'x' } }] : [],
  );
  const h = new Harness(doc);
  const tm = new ToolManager(h, {
    renameNode: (n) => h.calls.push(['rename', n]),
    convertToCode: (n) => h.calls.push(['convert', n]),
  });
  const screenOf = (x: number, y: number) => worldToScreen(h.cam, { x, y });
  return { h, tm, screenOf };
}

describe('tool state machines', () => {
  it('dragging a node moves it as one gesture (begin, moves, end)', () => {
    const { h, tm, screenOf } = setup();
    const s = screenOf(50, 10);
    tm.down(h.at(s));
    tm.move(h.at({ x: s.x + 1, y: s.y })); // below the drag threshold: nothing happens
    expect(h.calls).toEqual([]);
    tm.move(h.at({ x: s.x + 40, y: s.y + 20 }));
    tm.move(h.at({ x: s.x + 100, y: s.y + 50 }));
    tm.up(h.at({ x: s.x + 100, y: s.y + 50 }));
    expect(h.calls[0]).toEqual(['begin']);
    expect(h.calls.at(-1)).toEqual(['end']);
    expect(h.doc.nodes.find((n) => n.id === 'a')!.position).toEqual([100, 50]);
    expect([...h.sel]).toEqual(['a']);
  });

  it('Escape during a drag bails back to where the nodes were', () => {
    const { h, tm, screenOf } = setup();
    const s = screenOf(50, 10);
    tm.down(h.at(s));
    tm.move(h.at({ x: s.x + 80, y: s.y }));
    tm.cancel();
    expect(h.calls.at(-1)).toEqual(['cancel']);
    expect(h.doc.nodes.find((n) => n.id === 'a')!.position).toEqual([0, 0]);
    expect(tm.active).toBeNull();
  });

  it('a grab moves the selection with the pointer, no button held, and the next click places it as one step', () => {
    const { h, tm, screenOf } = setup();
    h.sel = new Set(['a', 'b']);
    const s = screenOf(600, 600); // anywhere: a grab follows the pointer from where it is
    tm.grab(h.at(s));
    tm.move(h.at({ x: s.x + 2, y: s.y })); // below a drag's threshold, and still followed
    expect(h.doc.nodes.find((n) => n.id === 'a')!.position).toEqual([2, 0]);
    tm.move(h.at({ x: s.x + 30, y: s.y - 20 }));
    tm.down(h.at({ x: s.x + 30, y: s.y - 20 })); // over empty space: places, does not pan or deselect
    tm.up(h.at({ x: s.x + 30, y: s.y - 20 }));
    expect(h.doc.nodes.find((n) => n.id === 'a')!.position).toEqual([30, -20]);
    expect(h.doc.nodes.find((n) => n.id === 'b')!.position).toEqual([430, 20]);
    expect(h.calls.filter((c) => c[0] === 'begin' || c[0] === 'end')).toEqual([['begin'], ['end']]);
    expect([...h.sel].sort()).toEqual(['a', 'b']);
    expect(tm.active).toBeNull();
  });

  it('Escape during a grab puts the nodes back', () => {
    const { h, tm, screenOf } = setup();
    h.sel = new Set(['c']);
    const s = screenOf(0, 0);
    tm.grab(h.at(s));
    tm.move(h.at({ x: s.x + 50, y: s.y + 50 }));
    tm.cancel();
    expect(h.doc.nodes.find((n) => n.id === 'c')!.position).toEqual([400, 500]);
    expect(tm.active).toBeNull();
  });

  it('a grab with nothing selected does nothing', () => {
    const { h, tm, screenOf } = setup();
    tm.grab(h.at(screenOf(0, 0)));
    expect(tm.active).toBeNull();
    expect(h.calls).toEqual([]);
  });

  it('dragging one of several selected nodes moves them all; a click selects only it', () => {
    const { h, tm, screenOf } = setup();
    h.sel = new Set(['a', 'b']);
    const s = screenOf(50, 10);
    tm.down(h.at(s));
    tm.move(h.at({ x: s.x + 10, y: s.y + 10 }));
    tm.up(h.at({ x: s.x + 10, y: s.y + 10 }));
    expect(h.doc.nodes.find((n) => n.id === 'b')!.position).toEqual([410, 50]);
    tm.down(h.at(s, { time: 1000 }));
    tm.up(h.at(s, { time: 1000 }));
    expect([...h.sel]).toEqual(['a']);
  });

  it('shift-click toggles a node in the selection', () => {
    const { h, tm, screenOf } = setup();
    h.sel = new Set(['a']);
    const s = screenOf(450, 50);
    tm.down(h.at(s, { shift: true }));
    tm.up(h.at(s, { shift: true }));
    expect([...h.sel].sort()).toEqual(['a', 'b']);
    tm.down(h.at(s, { shift: true, time: 2000 }));
    tm.up(h.at(s, { shift: true, time: 2000 }));
    expect([...h.sel]).toEqual(['a']);
  });

  it('dragging empty space pans; clicking it clears the selection', () => {
    const { h, tm } = setup();
    h.sel = new Set(['a']);
    const s = { x: 100, y: 750 };
    expect(h.hit(h.at(s).world).kind).toBe('empty');
    tm.down(h.at(s));
    tm.move(h.at({ x: 0, y: 700 }));
    tm.up(h.at({ x: 0, y: 700 }));
    expect(h.cam.x).toBeCloseTo(100);
    expect(h.cam.y).toBeCloseTo(50);
    expect([...h.sel]).toEqual(['a']); // a pan keeps the selection
    tm.down(h.at(s, { time: 5000 }));
    tm.up(h.at(s, { time: 5000 }));
    expect(h.sel.size).toBe(0);
  });

  it('middle button pans even over a node', () => {
    const { h, tm, screenOf } = setup();
    const s = screenOf(50, 10);
    tm.down(h.at(s, { button: 1 }));
    tm.move(h.at({ x: s.x + 50, y: s.y }, { button: 1 }));
    tm.up(h.at({ x: s.x + 50, y: s.y }));
    expect(h.cam.x).toBeCloseTo(-50);
    expect(h.calls).toEqual([]);
  });

  it('shift-drag on empty space box-selects, adding to the selection', () => {
    const { h, tm, screenOf } = setup();
    h.sel = new Set(['c']);
    const a = screenOf(-50, -50),
      b = screenOf(600, 100);
    tm.down(h.at(a, { shift: true }));
    tm.move(h.at(b, { shift: true }));
    expect(tm.overlay()).toMatchObject({ kind: 'box' });
    tm.up(h.at(b, { shift: true }));
    expect([...h.sel].sort()).toEqual(['a', 'b', 'c']);
  });

  it('dragging from an output to a compatible input connects them as one step', () => {
    const { h, tm } = setup(false);
    const out = worldToScreen(h.cam, h.layouts().get('a')!.outputs[0].socket);
    const inp = worldToScreen(
      h.cam,
      h
        .layouts()
        .get('c')!
        .inputs.find((p) => p.name === 'x')!.socket,
    );
    tm.down(h.at(out));
    tm.move(h.at(inp));
    expect(tm.overlay()).toMatchObject({ kind: 'wire', valid: true });
    tm.up(h.at(inp));
    expect(h.calls).toEqual([['begin'], ['connect', { node: 'a', port: 'out' }, { node: 'c', port: 'x' }], ['end']]);
  });

  it('an incompatible drop is shown invalid, connects nothing and says why', () => {
    const { h, tm } = setup(false);
    const out = worldToScreen(h.cam, h.layouts().get('a')!.outputs[0].socket);
    // a's own input: same node
    const own = worldToScreen(h.cam, h.layouts().get('a')!.inputs[0].socket);
    tm.down(h.at(out));
    tm.move(h.at(own));
    expect(tm.overlay()).toMatchObject({ kind: 'wire', valid: false });
    tm.up(h.at(own));
    expect(h.calls).toEqual([]);
    expect(h.notices).toEqual([['Not connected: a node cannot feed itself', 'error']]);
  });

  it('dropping a new wire in empty space opens the palette filtered by the wire', () => {
    const { h, tm } = setup(false);
    const out = worldToScreen(h.cam, h.layouts().get('a')!.outputs[0].socket);
    tm.down(h.at(out));
    tm.up(h.at({ x: out.x + 200, y: out.y + 300 }));
    expect(h.palette).toHaveLength(1);
    expect((h.palette[0] as unknown[])[2]).toEqual({ ref: { node: 'a', port: 'out' }, type: 'float' });
  });

  it('dragging a connected input end away disconnects; onto another input reconnects', () => {
    const { h, tm } = setup();
    const end = worldToScreen(
      h.cam,
      h
        .layouts()
        .get('b')!
        .inputs.find((p) => p.name === 'x')!.socket,
    );
    tm.down(h.at(end));
    tm.up(h.at({ x: end.x - 150, y: end.y + 300 }));
    expect(h.calls).toEqual([['disconnect', 'e1']]);
    expect(h.doc.edges).toEqual([]);

    const { h: h2, tm: tm2 } = setup();
    const end2 = worldToScreen(
      h2.cam,
      h2
        .layouts()
        .get('b')!
        .inputs.find((p) => p.name === 'x')!.socket,
    );
    const other = worldToScreen(
      h2.cam,
      h2
        .layouts()
        .get('c')!
        .inputs.find((p) => p.name === 'x')!.socket,
    );
    tm2.down(h2.at(end2));
    tm2.move(h2.at(other));
    tm2.up(h2.at(other));
    expect(h2.calls.map((c) => c[0])).toEqual(['begin', 'disconnect', 'connect', 'end']);
    expect(h2.doc.edges.map((e) => e.to)).toEqual([{ node: 'c', port: 'x' }]);
  });

  it('dragging a slider changes the value as one gesture; Shift drags ten times finer', () => {
    const { h, tm } = setup(false);
    h.cam = { ...h.cam, zoom: 2 };
    const w = h
      .layouts()
      .get('a')!
      .widgets.find((x) => x.param === 'scale')!;
    const s = worldToScreen(h.cam, { x: w.rect.x + w.rect.w / 2, y: w.rect.y + w.rect.h / 2 });
    tm.down(h.at(s));
    tm.move(h.at({ x: s.x + 50, y: s.y }));
    tm.up(h.at({ x: s.x + 50, y: s.y }));
    const coarse = (h.doc.nodes[0].params.scale as number) - 2;
    expect(h.calls[0]).toEqual(['begin']);
    expect(h.calls.at(-1)).toEqual(['end']);
    expect(coarse).toBeGreaterThan(0);

    const { h: h2, tm: tm2 } = setup(false);
    h2.cam = { ...h2.cam, zoom: 2 };
    tm2.down(h2.at(s, { shift: true }));
    tm2.move(h2.at({ x: s.x + 50, y: s.y }, { shift: true }));
    tm2.up(h2.at({ x: s.x + 50, y: s.y }, { shift: true }));
    const fine = (h2.doc.nodes[0].params.scale as number) - 2;
    expect(fine).toBeCloseTo(coarse / 10, 9);
  });

  it('clicking a slider without dragging opens typed entry and changes nothing', () => {
    const { h, tm } = setup(false);
    const w = h
      .layouts()
      .get('a')!
      .widgets.find((x) => x.param === 'scale')!;
    const s = worldToScreen(h.cam, { x: w.rect.x + 30, y: w.rect.y + 5 });
    tm.down(h.at(s));
    tm.up(h.at(s));
    expect(h.calls).toEqual([]);
    expect(h.edits).toHaveLength(1);
  });

  it('double-click on empty space opens the palette; on a header renames', () => {
    const { h, tm, screenOf } = setup();
    const s = { x: 100, y: 750 };
    tm.down(h.at(s, { time: 100 }));
    tm.up(h.at(s, { time: 100 }));
    tm.down(h.at(s, { time: 300 }));
    expect(h.palette).toHaveLength(1);
    const hd = screenOf(30, 10);
    tm.down(h.at(hd, { time: 1000 }));
    tm.up(h.at(hd, { time: 1000 }));
    tm.down(h.at(hd, { time: 1200 }));
    expect(h.calls).toContainEqual(['rename', 'a']);
  });
});
