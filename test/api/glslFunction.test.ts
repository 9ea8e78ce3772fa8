/**
 * glslFunction: the graph as `vec4 texgraph_NAME(vec3 p)` linked into a host shader that
 * declares the same names the compiler uses (tg_time, tg_position, u_n0_..., perlin3).
 * Evaluated on Mesa at the same points as sampleGraph, it must give the same values;
 * setParameter and setTime must move them exactly as a recompiled graph does.
 */
import { readdirSync, readFileSync } from 'node:fs';
import { afterAll, describe, expect, it } from 'vitest';
import { glslFunction, type TexgraphFunction } from '../../src/embed/TexgraphFunction';
import { parseGraph } from '../../src/compiler/parseGraph';
import type { GraphDocument, ParamValue } from '../../src/graph/types';
import { sampleGraph } from '../../src/node/sample';
import { samplePoints, type SampleValue } from '../../src/node/samplePoints';
import { closeSharedDevice, sharedDevice } from '../../src/node/sharedDevice';
import { validateGlsl } from '../../src/node/glslang';
import { sampleVertexShader } from '../../src/render/vertexShaders';
import type { UniformInput } from '../../src/render/Device';

const EXAMPLES = new URL('../../public/examples/', import.meta.url);

function example(file: string): GraphDocument {
  const parsed = parseGraph(readFileSync(new URL(file, EXAMPLES), 'utf8'));
  if (!parsed.ok) throw new Error(`${file}: ${parsed.diagnostics.map((d) => d.message).join('; ')}`);
  return parsed.doc;
}

function fn(doc: GraphDocument, name: string, stage?: 'vertex'): TexgraphFunction {
  const r = glslFunction(doc, { name, ...(stage ? { stage } : {}) });
  if (!r.ok) throw new Error(r.diagnostics.map((d) => d.message).join('; '));
  return r.fn;
}

/** A host fragment shader that owns the compiler's names itself, so a clash would not compile. */
function hostShader(fns: readonly TexgraphFunction[], body: string): string {
  return [
    '#version 300 es',
    'precision highp float;',
    'precision highp int;',
    'in vec3 tg_position;',
    'in vec3 tg_normal;',
    'in vec2 tg_uv;',
    'out vec4 tg_fragColor;',
    'uniform float tg_time;',
    'uniform vec3 u_n0_offset;',
    'float perlin3(vec3 p) { return -7.0; }',
    'float tg_footprint(vec3 p) { return 123.0; }',
    ...fns.map((f) => f.source),
    `void main() { ${body} }`,
  ].join('\n');
}

function inputs(fns: readonly TexgraphFunction[]): Record<string, UniformInput> {
  const out: Record<string, UniformInput> = { tg_time: { type: 'float', value: 99 }, u_n0_offset: { type: 'vec3', value: [50, 50, 50] } };
  for (const f of fns) for (const [name, slot] of Object.entries(f.uniforms)) out[name] = { type: f.uniformTypes[name], value: slot.value };
  return out;
}

function run(fns: readonly TexgraphFunction[], body: string, points: readonly (readonly number[])[]): SampleValue[] {
  const program = sharedDevice().createProgram(sampleVertexShader(), hostShader(fns, body));
  if (!program.ok) throw new Error(`${program.error.stage}: ${program.error.log}`);
  try {
    return samplePoints(sharedDevice(), program.program, inputs(fns), points, 'vec4');
  } finally {
    sharedDevice().deleteProgram(program.program);
  }
}

/** The graph's own sample as the vec4 the function returns (scalars grey, alpha 1). */
async function reference(doc: GraphDocument, points: readonly (readonly number[])[], time = 0): Promise<number[][]> {
  const values = await sampleGraph(doc, points, { time });
  return values.map((v) => {
    const a = typeof v === 'number' ? [v, v, v, 1] : v.length === 3 ? [...v, 1] : v.length === 2 ? [...v, 0, 1] : v;
    return a;
  });
}

function expectClose(actual: readonly SampleValue[], expected: readonly number[][], label: string): void {
  expect(actual.length).toBe(expected.length);
  let worst = 0;
  actual.forEach((a, i) => {
    (a as number[]).forEach((c, k) => (worst = Math.max(worst, Math.abs(c - expected[i][k]) / Math.max(1, Math.abs(expected[i][k])))));
  });
  expect(worst, label).toBeLessThan(1e-4);
}

const POINTS: number[][] = Array.from({ length: 48 }, (_, i) => [((i * 37) % 48) / 12 - 1.7, ((i * 11) % 48) / 16 - 0.9, (i % 5) * 0.31 - 0.4]);

afterAll(() => closeSharedDevice());

describe('glslFunction', () => {
  const files = readdirSync(EXAMPLES).filter((f) => f.endsWith('.json'));

  it.each(files)('%s: texgraph_NAME(p) in a host shader equals sampleGraph at the same points', async (file) => {
    const doc = example(file);
    const f = fn(doc, 'g');
    expect(f.name).toBe('texgraph_g');
    expectClose(run([f], 'tg_fragColor = texgraph_g(tg_position);', POINTS), await reference(doc, POINTS), file);
  });

  it('two graphs share one shader without clashing', async () => {
    const marble = example('marble.json');
    const wood = example('wood.json');
    const a = fn(marble, 'marble');
    const b = fn(wood, 'wood');
    const mixed = run([a, b], 'tg_fragColor = 0.25 * texgraph_marble(tg_position) + 0.75 * texgraph_wood(tg_position);', POINTS);
    const [ra, rb] = [await reference(marble, POINTS), await reference(wood, POINTS)];
    expectClose(mixed, ra.map((v, i) => v.map((c, k) => 0.25 * c + 0.75 * rb[i][k])), 'marble + wood');
  });

  it('setParameter and setTime change the uniforms as a recompiled graph would', async () => {
    const doc = example('fire.json');
    const f = fn(doc, 'fire');
    const node = doc.nodes.find((n) => n.type === 'fractal/turbulence');
    expect(node, 'fire.json has a turbulence node').toBeDefined();
    const id = (node as { id: string }).id;
    const set = f.setParameter(id, 'octaves', 2.5);
    expect(set.ok).toBe(true);
    f.setTime(1.75);
    const changed: GraphDocument = { ...doc, nodes: doc.nodes.map((n) => (n.id === id ? { ...n, params: { ...n.params, octaves: 2.5 as ParamValue } } : n)) };
    const before = await reference(doc, POINTS, 1.75);
    const after = await reference(changed, POINTS, 1.75);
    expect(after).not.toEqual(before);
    expectClose(run([f], 'tg_fragColor = texgraph_fire(tg_position);', POINTS), after, 'fire after octaves = 2.5, t = 1.75');
    expect(f.graph.nodes.find((n) => n.id === id)?.params.octaves).toBe(2.5);
  });

  it('refuses wrong parameters with a message that says what to do', () => {
    const doc = example('marble.json');
    const f = fn(doc, 'm');
    const values = JSON.stringify(f.uniforms);
    const noNode = f.setParameter('nope', 'scale', 1);
    expect(noNode.ok === false && noNode.message).toMatch(/no node "nope".*node ids there:/);
    const turb = doc.nodes.find((n) => n.type.startsWith('fractal/'));
    const noParam = f.setParameter(turb!.id, 'bogus', 1);
    expect(noParam.ok === false && noParam.message).toMatch(/has no parameter "bogus"; its parameters: .*"octaves"/);
    const wrongType = f.setParameter(turb!.id, 'octaves', [1, 2]);
    expect(wrongType.ok === false && wrongType.message).toMatch(/octaves.*expected a number/);
    const setting = f.setParameter(turb!.id, 'basis', 'value3');
    expect(setting.ok === false && setting.message).toMatch(/structural setting/);
    expect(JSON.stringify(f.uniforms)).toBe(values);
  });

  it('the vertex-stage variant has no derivatives and validates as a vertex shader', () => {
    const f = fn(example('marble.json'), 'v', 'vertex');
    expect(f.source).not.toMatch(/fwidth/);
    const vs = ['#version 300 es', 'precision highp float;', 'in vec3 a_position;', f.source, 'void main() { gl_Position = vec4(a_position, 1.0) + 0.0 * texgraph_v(a_position); }'].join('\n');
    const r = validateGlsl(vs, 'vert');
    expect(r.log).toBe(r.ok ? r.log : 'valid');
    expect(r.ok).toBe(true);
  });

  it('rejects unusable names and graphs with errors', () => {
    const doc = example('marble.json');
    for (const name of ['', '1a', 'a__b', 'a-b', '_a', 'a_']) {
      const r = glslFunction(doc, { name });
      expect(r.ok, name).toBe(false);
      expect(r.diagnostics[0].message).toMatch(/not usable/);
    }
    const broken = glslFunction({ ...doc, nodes: doc.nodes.filter((n) => n.type !== 'output/surface'), edges: [] }, { name: 'x' });
    expect(broken.ok).toBe(false);
    expect(broken.diagnostics.some((d) => d.code === 'missing-output')).toBe(true);
  });
});
