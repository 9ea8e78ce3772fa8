// The listing examples compute what the design document's Listings 1 to 4 say: their
// output, sampled on Mesa at points of the plane slice and of the unit sphere, equals the
// listing's formula evaluated on the CPU with the reference ImprovedNoise (Perlin 2002),
// for the parameters each document holds. Pixels of every example are the golden suite's.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { parseGraph } from '../../src/compiler/parseGraph';
import type { GraphDocument, ParamValue } from '../../src/graph/types';
import { sampleGraph } from '../../src/node/sample';
import { closeSharedDevice } from '../../src/node/sharedDevice';
import { fbm, turbulence, type Basis } from '../reference/fractal';
import { improvedNoise } from '../reference/improvedNoise';

afterAll(() => closeSharedDevice());

const DIR = join(__dirname, '../../public/examples');

function load(file: string): GraphDocument {
  const parsed = parseGraph(readFileSync(join(DIR, file), 'utf8'));
  if (!parsed.ok) throw new Error(`${file}: ${parsed.diagnostics.map((d) => d.message).join('; ')}`);
  return parsed.doc;
}

/** A parameter of node `id`, which the test requires to be set in the document. */
function param(doc: GraphDocument, id: string, name: string): ParamValue {
  const value = doc.nodes.find((n) => n.id === id)?.params[name];
  if (value === undefined) throw new Error(`node ${id} has no parameter ${name}`);
  return value;
}
const num = (doc: GraphDocument, id: string, name: string) => param(doc, id, name) as number;
const vec3 = (doc: GraphDocument, id: string, name: string) =>
  param(doc, id, name) as readonly [number, number, number];

/** Deterministic points: half on the plane slice (z = 0, x and y in [0, 1]), half on the unit sphere. */
const points: number[][] = Array.from({ length: 400 }, (_, i) => {
  const a = (i * 0.618034) % 1;
  const b = (i * 0.754878) % 1;
  if (i % 2 === 0) return [a, b, 0];
  const theta = Math.acos(2 * a - 1);
  const phi = 2 * Math.PI * b;
  return [Math.sin(theta) * Math.cos(phi), Math.sin(theta) * Math.sin(phi), Math.cos(theta)];
});

const perlin: Basis = (q) => improvedNoise(q[0], q[1], q[2]);

/** Position -> Translate(lift.offset) -> Scale(scale.uniform_factor), as the listings start. */
function scaled(doc: GraphDocument, p: readonly number[]): number[] {
  const offset = vec3(doc, 'lift', 'offset');
  const k = num(doc, 'scale', 'uniform_factor');
  return p.map((c, i) => (Math.fround(c) + offset[i]) * k);
}

const band = (x: number) => Math.min(Math.max(0.5 + 0.5 * x, 0), 1);

/** Asserts the sampled output is the grey `expected(p)` at every point (an RGB product: the output gives it alpha 1). */
async function expectGrey(
  doc: GraphDocument,
  expected: (p: readonly number[]) => number,
  tolerance: number,
): Promise<void> {
  const values = (await sampleGraph(doc, points)) as number[][];
  let worst = 0;
  values.forEach((v, i) => {
    const e = expected(points[i]);
    expect(v).toHaveLength(3);
    for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(v[c] - e));
  });
  expect(worst).toBeLessThan(tolerance);
}

describe('listing examples against the listings', () => {
  it('Listing 1: whiteColor * noise(position), noise band-limited to [0, 1]', async () => {
    const doc = load('listing1-noise.json');
    await expectGrey(doc, (p) => band(improvedNoise(...(scaled(doc, p) as [number, number, number]))), 2e-4);
  });

  it('Listing 2: whiteColor * sum over t of Noise(p 2^t) / 2^t, band-limited', async () => {
    const doc = load('listing2-fractal-sum.json');
    const params = { octaves: num(doc, 'fbm', 'octaves'), lacunarity: num(doc, 'fbm', 'lacunarity'), float32: true };
    expect([params.lacunarity, num(doc, 'fbm', 'gain')]).toEqual([2, 0.5]);
    await expectGrey(doc, (p) => band(fbm(perlin, scaled(doc, p), 0, 0.5, params)), 5e-4);
  });

  it('Listing 3: whiteColor * turbulence(position), the sum of |noise(p / scale) * scale|', async () => {
    const doc = load('listing3-turbulence.json');
    const octaves = num(doc, 'turbulence', 'octaves');
    // Listing 3's loop, written out: scale halves from 1 while octaves remain; each octave's
    // point shifted as the turbulence node shifts it (tg_fractal_octave_shift), off the
    // lattice planes the octaves of a z = 0 slice would otherwise all lie on.
    const shift = [0.7548777, 0.5698403, 0.4301597];
    const listing3 = (p: readonly number[]) => {
      let t = 0;
      for (let i = 0, scale = 1; i < octaves; i++, scale /= 2) {
        const q = p.map((v, k) => v / scale + (((i + 1) * shift[k]) % 1));
        t += Math.abs(improvedNoise(q[0], q[1], q[2]) * scale);
      }
      return t;
    };
    await expectGrey(doc, (p) => listing3(scaled(doc, p)), 5e-4);
  });

  it('Listing 4: whiteColor * sin(position.x + turbulence(position)), band-limited', async () => {
    const doc = load('listing4-marble-stripes.json');
    const params = { octaves: num(doc, 'turbulence', 'octaves'), lacunarity: 2, float32: true };
    const frequency = num(doc, 'frequency', 'b');
    const strength = num(doc, 'strength', 'b');
    await expectGrey(
      doc,
      (p) => {
        const q = scaled(doc, p);
        return band(Math.sin(frequency * q[0] + strength * turbulence(perlin, q, 0, 0.5, params)));
      },
      2e-3,
    );
  });
});

describe('animation', () => {
  it('fire changes with time: its turbulence differs almost everywhere between t = 0 and t = 1', async () => {
    const doc = load('fire.json');
    const target = { kind: 'node' as const, node: 'turbulence' };
    const at0 = (await sampleGraph(doc, points, { target, time: 0 })) as number[];
    const at1 = (await sampleGraph(doc, points, { target, time: 1 })) as number[];
    const changed = at0.filter((v, i) => Math.abs(v - at1[i]) > 1e-3).length;
    expect(changed).toBeGreaterThan(points.length * 0.9);
  });
});
