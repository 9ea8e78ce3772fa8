/**
 * The material examples' channels, exported through Mesa: each channel carries what its
 * example says it does (rust is rough and dielectric, bare steel smooth metal; puddles are
 * glossy; the lacquer is uniformly glossy), and every bump reaches the normal map.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { parseGraph } from '../../src/compiler/parseGraph';
import { renderMap } from '../../src/node/exportSet';
import { closeSharedDevice } from '../../src/node/sharedDevice';

afterAll(() => closeSharedDevice());

const SIZE = 64;
const load = (file: string) => {
  const parsed = parseGraph(readFileSync(join(__dirname, '../../public/examples', file), 'utf8'));
  if (!parsed.ok) throw new Error(parsed.diagnostics.map((d) => d.message).join('; '));
  return parsed.doc;
};

/** Channel k of every pixel of a map. */
const channel = (floats: Float32Array, k: number) => Array.from({ length: SIZE * SIZE }, (_, i) => floats[i * 4 + k]);
const fraction = (values: number[], test: (v: number) => boolean) => values.filter(test).length / values.length;
/** The share of pixels whose normal leans more than 5 degrees from the surface's. */
const bumped = (normal: Float32Array) => fraction(channel(normal, 2), (z) => z < Math.cos((5 * Math.PI) / 180));

describe('material examples', () => {
  it('rusted metal: bare steel is smooth metal, rust rough and dielectric, both over a bumped surface', () => {
    const doc = load('rusted-metal.json');
    const orm = renderMap(doc, 'orm', SIZE);
    const rough = channel(orm, 1);
    const metal = channel(orm, 2);
    expect(fraction(metal, (m) => m > 0.95)).toBeGreaterThan(0.15);
    expect(fraction(metal, (m) => m < 0.05)).toBeGreaterThan(0.15);
    for (let i = 0; i < metal.length; i++) {
      if (metal[i] > 0.95) expect(rough[i]).toBeLessThan(0.35);
      if (metal[i] < 0.05) expect(rough[i]).toBeGreaterThan(0.85);
    }
    expect(bumped(renderMap(doc, 'normalOpenGL', SIZE))).toBeGreaterThan(0.1);
  });

  it('wet cobblestones: puddles are glossy and darker, the joints sink', () => {
    const doc = load('wet-cobblestones.json');
    const rough = channel(renderMap(doc, 'roughness', SIZE), 0);
    expect(fraction(rough, (r) => r < 0.15)).toBeGreaterThan(0.02); // a few puddles on the slice
    expect(fraction(rough, (r) => r > 0.8)).toBeGreaterThan(0.5);
    const base = renderMap(doc, 'baseColor', SIZE);
    const luma = (i: number) => base[i * 4] + base[i * 4 + 1] + base[i * 4 + 2];
    const mean = (pick: (r: number) => boolean) => {
      const idx = rough.map((r, i) => (pick(r) ? i : -1)).filter((i) => i >= 0);
      return idx.reduce((s, i) => s + luma(i), 0) / idx.length;
    };
    expect(mean((r) => r < 0.15)).toBeLessThan(0.8 * mean((r) => r > 0.8));
    expect(bumped(renderMap(doc, 'normalOpenGL', SIZE))).toBeGreaterThan(0.05);
    const height = channel(renderMap(doc, 'height', SIZE), 0);
    expect(fraction(height, (h) => h < 0.5)).toBeGreaterThan(0.02); // the joints
  });

  it('lacquered wood: one glossy roughness everywhere, the rings as a fine bump', () => {
    const doc = load('lacquered-wood.json');
    for (const r of channel(renderMap(doc, 'roughness', SIZE), 0)) expect(r).toBeCloseTo(0.18, 5);
    const normal = renderMap(doc, 'normalOpenGL', SIZE);
    expect(bumped(normal)).toBeGreaterThan(0.02);
    expect(Math.min(...channel(normal, 2))).toBeGreaterThan(Math.cos((45 * Math.PI) / 180)); // fine, not deep
  });
});
