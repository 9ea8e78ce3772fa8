import { afterAll, describe, expect, it } from 'vitest';
import { sampleGraph } from '../../src/node/sample';
import { closeSharedDevice } from '../../src/node/sharedDevice';
import { TexgraphError } from '../../src/node/TexgraphError';
import { graph } from './graphs';

afterAll(() => closeSharedDevice());

const points = Array.from({ length: 300 }, (_, i) => [Math.sin(i * 1.3) * 4, Math.cos(i * 0.7) * 3, (i % 17) / 3 - 2]);

describe('sampleGraph', () => {
  it('returns arrays for vector outputs, equal to a CPU evaluation', async () => {
    const doc = graph(
      [
        ['pos', 'input/position'],
        ['s', 'math/sin'],
        ['out', 'output/surface'],
      ],
      ['pos.out->s.x', 's.out->out.color'],
    );
    const values = await sampleGraph(doc, points, { target: { kind: 'node', node: 's' } });
    expect(values).toHaveLength(points.length);
    values.forEach((v, i) => {
      expect(Array.isArray(v) && v.length).toBe(3);
      (v as number[]).forEach((c, k) => expect(Math.abs(c - Math.sin(Math.fround(points[i][k])))).toBeLessThan(2e-6));
    });
  });

  it('returns numbers for float outputs, for the graph output and for a chosen port', async () => {
    const doc = graph(
      [
        ['pos', 'input/position'],
        ['len', 'vector/length'],
        ['out', 'output/surface'],
      ],
      ['pos.out->len.v', 'len.out->out.color'],
    );
    const lengths = (await sampleGraph(doc, points)) as number[];
    lengths.forEach((v, i) => expect(Math.abs(v - Math.hypot(...points[i].map(Math.fround)))).toBeLessThan(4e-6));
    const ys = await sampleGraph(doc, points, { target: { kind: 'node', node: 'pos', port: 'y' } });
    expect(ys).toEqual(points.map((p) => Math.fround(p[1])));
  });

  it('passes time through tg_time', async () => {
    const doc = graph(
      [
        ['t', 'input/time'],
        ['out', 'output/surface'],
      ],
      ['t.out->out.color'],
    );
    expect(await sampleGraph(doc, [[0, 0, 0]], { time: 2.75 })).toEqual([2.75]);
    expect(await sampleGraph(doc, [[0, 0, 0]])).toEqual([0]);
  });

  it('rejects graph errors with diagnostics naming the node', async () => {
    const doc = graph(
      [
        ['n1', 'noise/no_such_node'],
        ['out', 'output/surface'],
      ],
      ['n1.out->out.color'],
    );
    const error = await sampleGraph(doc, [[0, 0, 0]]).catch((e: unknown) => e);
    expect(error).toBeInstanceOf(TexgraphError);
    expect((error as TexgraphError).diagnostics.some((d) => d.node === 'n1' && d.severity === 'error')).toBe(true);
  });

  it('maps a driver compile error to the code node and the line of its code', async () => {
    const code = 'float f(vec3 p) {\n  float a = p.x;\n  return a + undefined_function(p);\n}';
    const doc = graph(
      [
        ['pos', 'input/position'],
        ['c', 'code', {}, { code }],
        ['out', 'output/surface'],
      ],
      ['pos.out->c.p', 'c.out->out.color'],
    );
    const error = (await sampleGraph(doc, [[0, 0, 0]]).catch((e: unknown) => e)) as TexgraphError;
    expect(error).toBeInstanceOf(TexgraphError);
    const d = error.diagnostics.find((x) => x.severity === 'error');
    expect(d?.node).toBe('c');
    expect(d?.message).toMatch(/undefined_function/);
    expect(d?.line).toBe(3);
  });

  it('rejects malformed points with the index of the bad one', async () => {
    const doc = graph(
      [
        ['t', 'input/time'],
        ['out', 'output/surface'],
      ],
      ['t.out->out.color'],
    );
    await expect(
      sampleGraph(doc, [
        [0, 0, 0],
        [1, 2],
      ]),
    ).rejects.toThrow(/point 1 must be \[x, y, z\]/);
  });
});
