// Every library node, on its own, compiled with each of its outputs as the target, must
// give a shader glslangValidator accepts: for every setting option, for every concrete
// type of its genType inputs, and in the vertex stage too (no derivatives there).
import { describe, expect, it } from 'vitest';
import { compile } from '../../src/compiler/compile';
import type { CompileOptions } from '../../src/compiler/types';
import type { GraphDocument } from '../../src/graph/types';
import { libraryNodes } from '../../src/nodes/library';
import { definitionPorts } from '../../src/nodes/ports';
import type { NodeDefinition } from '../../src/nodes/types';
import { validateGlsl } from '../../src/node/glslang';
import { codeNode, doc, edge, errorsOf, node } from './docs';

const SOURCE = {
  vec2: 'vec2 src() { return vec2(0.25, 0.5); }',
  vec3: 'vec3 src() { return vec3(0.25, 0.5, 0.75); }',
  vec4: 'vec4 src() { return vec4(0.25, 0.5, 0.75, 1.0); }',
};

/** Variants of a node: default settings, each option of each setting, genType fed with each vector type. */
function variants(def: NodeDefinition): { name: string; doc: GraphDocument }[] {
  const out = [{ name: 'defaults', doc: doc([node('n', def.type)]) }];
  for (const setting of def.settings ?? []) {
    for (const option of setting.options) {
      if (option.value !== setting.default)
        out.push({
          name: `${setting.name}=${option.value}`,
          doc: doc([node('n', def.type, { settings: { [setting.name]: option.value } })]),
        });
    }
  }
  const generic = definitionPorts(def).inputs.filter((p) => p.type === 'genType');
  if (generic.length) {
    for (const [type, code] of Object.entries(SOURCE)) {
      out.push({
        name: `genType=${type}`,
        doc: doc(
          [codeNode('src', code), node('n', def.type)],
          generic.map((p) => edge('src.out', `n.${p.name}`)),
        ),
      });
    }
    // Two overloads in one shader (float upstream, vec3 here): each emitted once, nothing defined twice.
    const float = definitionPorts(def).outputs.findIndex((o) => o.type === 'genType' || o.type === 'float');
    if (float >= 0) {
      const m = definitionPorts(def).outputs[float].name;
      out.push({
        name: 'float and vec3 overloads together',
        doc: doc(
          [node('m', def.type), codeNode('widen', 'vec3 widen(float x) { return vec3(x); }'), node('n', def.type)],
          [edge(`m.${m}`, 'widen.x'), ...generic.map((p) => edge('widen.out', `n.${p.name}`))],
        ),
      });
    }
  }
  return out;
}

function check(d: GraphDocument, port: string, options: CompileOptions, stage: 'frag' | 'vert'): void {
  const result = compile(d, { ...options, target: { kind: 'node', node: 'n', port } });
  expect(errorsOf(result)).toEqual([]);
  const validation = validateGlsl(result.source, stage);
  expect(validation.ok, `${validation.log}\n${result.source}`).toBe(true);
}

describe('every library node compiles and validates', () => {
  it('has library nodes to test', () => {
    expect(libraryNodes.length).toBeGreaterThan(1);
  });
  for (const def of libraryNodes) {
    const outputs = definitionPorts(def).outputs;
    describe(def.type, () => {
      for (const v of variants(def)) {
        it(`${v.name}: every output, fragment and vertex stage`, () => {
          expect(outputs.length).toBeGreaterThan(0);
          for (const output of outputs) {
            check(v.doc, output.name, {}, 'frag');
            check(v.doc, output.name, { stage: 'vertex' }, 'vert');
          }
        });
      }
    });
  }
});
