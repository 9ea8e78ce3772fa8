/**
 * "Edit as code" keeps a library node's behaviour: the code node it becomes compiles, its
 * ports keep the definition's ranges, defaults, widgets and implicit coordinates (written
 * as `// @input` lines), its settings are bound into the text, and sampled on Mesa it
 * computes what the library node computes, for every library node and every basis.
 */
import { afterAll, describe, expect, it } from 'vitest';
import { compile } from '../../src/compiler/compile';
import { resolvePorts } from '../../src/compiler/resolvePorts';
import type { GraphDocument, NodeInstance } from '../../src/graph/types';
import { formatInputAnnotation, parseInputAnnotations } from '../../src/nodes/inputAnnotations';
import { libraryNodes, nodeDefinition } from '../../src/nodes/library';
import { definitionPorts } from '../../src/nodes/ports';
import type { InputSpec } from '../../src/nodes/types';
import { sampleGraph } from '../../src/node/sample';
import { closeSharedDevice } from '../../src/node/sharedDevice';
import { codeConversionProblem, toCodeNode } from '../../src/editor/codeConversion';

afterAll(() => closeSharedDevice());

const ROOT = { kind: 'root' } as const;
const doc = (node: NodeInstance): GraphDocument => ({ format: 'texgraph/1', nodes: [node], edges: [], groups: {} });
const convert = (node: NodeInstance): NodeInstance => {
  const out = toCodeNode(node);
  if (typeof out === 'string') throw new Error(out);
  return out;
};
/** A spec without what annotations leave out: descriptions, and a ramp's default (the node's value holds it; its widget is implied). */
const carried = (spec: InputSpec, ramp: boolean): InputSpec => {
  const { description: _d, ...rest } = spec;
  void _d;
  if (!ramp) return rest;
  const { default: _x, ...r } = rest;
  void _x;
  return r;
};

describe('@input annotations', () => {
  it('round-trips every InputSpec key through a line', () => {
    const spec: InputSpec = {
      default: [4, 4, 4],
      min: 1,
      max: 65536,
      softMin: 2,
      softMax: 8,
      step: 1,
      widget: 'vector',
      paramOnly: true,
      implicit: 'position',
      options: [{ value: 0, label: 'Lin ear' }],
    };
    const line = formatInputAnnotation('period', spec)!;
    const parsed = parseInputAnnotations(`${line}\nvec3 f(vec3 period) { return period; }`);
    expect(parsed.problems).toEqual([]);
    expect(parsed.specs.period).toEqual(spec);
    expect(parsed.lines.period).toBe(1);
  });

  it('reads bare words and JSON, and reports bad lines at their line', () => {
    const code = [
      '// @input gain default=0.5 min=0 softMax=1 widget=slider',
      '// @input mode widget=dial',
      '// @input p implicit=position speed=2',
      '// @input q default=[0,0',
      '// @input gain min=1',
      'float f(float gain) { return gain; }',
    ].join('\n');
    const r = parseInputAnnotations(code);
    expect(r.specs.gain).toEqual({ default: 0.5, min: 0, softMax: 1, widget: 'slider' });
    expect(r.problems.map((p) => p.line)).toEqual([2, 3, 4, 5]);
    expect(r.problems[0].message).toMatch(/widget.*one of slider/);
    expect(r.problems[1].message).toMatch(/"speed" is not an input setting/);
    expect(r.problems[3].message).toMatch(/annotated twice/);
  });

  it("gives a code node its ports' specs; a name the entry function lacks is an error at its line", () => {
    const code =
      '// @input gain min=0 max=2 default=1.5 widget=slider\n// @input p implicit=position\n// @input nope min=0\nfloat f(vec3 p, float gain) { return p.x * gain; }';
    const node: NodeInstance = { id: 'c', type: 'code', position: [0, 0], params: {}, code };
    const ports = resolvePorts(node, doc(node), ROOT);
    if (!ports.ok) throw new Error('ports');
    expect(ports.ports.inputs.find((p) => p.name === 'gain')?.spec).toEqual({
      min: 0,
      max: 2,
      default: 1.5,
      widget: 'slider',
    });
    expect(ports.ports.inputs.find((p) => p.name === 'gain')?.default).toBe(1.5);
    const result = compile(doc(node), { target: { kind: 'node', node: 'c' } });
    const errors = result.diagnostics.filter((d) => d.severity === 'error');
    expect(errors).toHaveLength(1);
    expect(errors[0]).toMatchObject({ node: 'c', line: 3, code: 'code-annotation' });
    expect(errors[0].message).toMatch(/no input "nope"/);
  });
});

describe('edit as code', () => {
  it('binds the fbm basis into the code: the code calls the chosen noise', () => {
    const node: NodeInstance = {
      id: 'f',
      type: 'fractal/fbm',
      position: [0, 0],
      params: { octaves: 4 },
      settings: { basis: 'simplex3' },
    };
    const code = convert(node);
    expect(code.code).toMatch(/\bbasis_simplex3\(/);
    expect(code.code).not.toMatch(/\bbasis_noise\b/);
    expect(code.settings).toBeUndefined();
    expect(code.params.octaves).toBe(4);
    expect(code.params.gain).toBe(0.5);
    expect(code.code).toContain('// @input gain default=0.5 min=0 softMax=1 widget=slider');
    expect(code.code).toContain('// @input p default=[0,0,0] widget=vector implicit=position');
  });

  it('refuses the output node and nodes that read the shader interface, saying why', () => {
    expect(codeConversionProblem({ id: 'o', type: 'output/surface', position: [0, 0], params: {} })).toMatch(/output/);
    expect(codeConversionProblem({ id: 'p', type: 'input/position', position: [0, 0], params: {} })).toMatch(
      /tg_position/,
    );
    expect(typeof toCodeNode({ id: 'p', type: 'input/position', position: [0, 0], params: {} })).toBe('string');
  });

  // every convertible library node, and every option of every setting
  const cases: { name: string; node: NodeInstance }[] = [];
  for (const def of libraryNodes) {
    const node: NodeInstance = { id: 'n', type: def.type, position: [0, 0], params: {} };
    if (codeConversionProblem(node)) continue;
    cases.push({ name: def.type, node });
    for (const setting of def.settings ?? []) {
      for (const option of setting.options) {
        if (option.value !== setting.default)
          cases.push({
            name: `${def.type} ${setting.name}=${option.value}`,
            node: { ...node, settings: { [setting.name]: option.value } },
          });
      }
    }
  }

  it('covers the library', () => {
    expect(cases.length).toBeGreaterThan(80);
    expect(cases.some((c) => c.name === 'color/ramp')).toBe(true);
    expect(cases.some((c) => c.name === 'fractal/turbulence basis=cellular_f1')).toBe(true);
  });

  it("keeps every input's spec on the converted node", () => {
    for (const { name, node } of cases) {
      const def = nodeDefinition(node.type)!;
      const lib = definitionPorts(def).inputs;
      const code = convert(node);
      const ports = resolvePorts(code, doc(code), ROOT);
      if (!ports.ok) throw new Error(`${name}: ${ports.problems.map((p) => p.message).join('; ')}`);
      expect(
        ports.ports.inputs.map((p) => [p.name, p.type, p.connectable]),
        name,
      ).toEqual(lib.map((p) => [p.name, p.type, p.connectable]));
      for (const input of lib)
        expect(ports.ports.inputs.find((p) => p.name === input.name)!.spec, `${name} ${input.name}`).toEqual(
          carried(input.spec, input.type === 'ramp'),
        );
    }
  });

  const points = Array.from({ length: 24 }, (_, i) => [
    ((i * 0.618034) % 1) * 3 - 1,
    ((i * 0.754878) % 1) * 3 - 1,
    ((i * 0.56984) % 1) * 2 - 1,
  ]);

  it('computes what the library node computes (sampled on Mesa)', async () => {
    const failures: string[] = [];
    for (const { name, node } of cases) {
      const lib = doc(node);
      const code = doc(convert(node));
      const errs = compile(code, { target: { kind: 'node', node: 'n' } }).diagnostics.filter(
        (d) => d.severity === 'error',
      );
      if (errs.length) {
        failures.push(`${name}: ${errs.map((d) => d.message).join('; ')}`);
        continue;
      }
      const [a, b] = [
        await sampleGraph(lib, points, { target: { kind: 'node', node: 'n' } }),
        await sampleGraph(code, points, { target: { kind: 'node', node: 'n' } }),
      ];
      const flat = (v: unknown[]) => v.flatMap((x) => (Array.isArray(x) ? x : [x])) as number[];
      const fa = flat(a),
        fb = flat(b);
      const worst = Math.max(...fa.map((x, i) => (Number.isNaN(x) && Number.isNaN(fb[i]) ? 0 : Math.abs(x - fb[i]))));
      if (!(worst <= 1e-6 * Math.max(1, ...fa.map(Math.abs)))) failures.push(`${name}: differs by ${worst}`);
    }
    expect(failures).toEqual([]);
  }, 600_000);
});
