/** A small stand-in for the compiler's port resolver: a handful of library types, code nodes and groups. */
import type { NodeInstance } from '../../src/graph/types';
import type { PortResolver, ResolvedPorts } from '../../src/graph/portResolver';
import { resolveGroupPorts } from '../../src/graph/groupPorts';

const input = (name: string, type: string, connectable = true) => ({ name, type, connectable });
const output = (name: string, type: string) => ({ name, type });

/** The fake library: types and their ports. */
export const FAKE_LIBRARY: Readonly<Record<string, ResolvedPorts>> = {
  'input/position': { inputs: [], outputs: [output('out', 'vec3')] },
  'input/value': { inputs: [input('value', 'float')], outputs: [output('out', 'float')] },
  'noise/perlin3': { inputs: [input('p', 'vec3'), input('scale', 'float')], outputs: [output('out', 'float')] },
  'math/add': { inputs: [input('a', 'genType'), input('b', 'genType')], outputs: [output('out', 'genType')] },
  'math/select': { inputs: [input('index', 'int'), input('flag', 'bool')], outputs: [output('out', 'float')] },
  'color/ramp': { inputs: [input('t', 'float'), input('ramp', 'ramp', false)], outputs: [output('out', 'vec4')] },
  'output/surface': { inputs: [input('color', 'vec4'), input('displacement', 'float')], outputs: [] },
};

/** Ports of a fake library type, for tests that need them directly. */
export function fakePorts(type: string): ResolvedPorts {
  return FAKE_LIBRARY[type];
}

/** Resolves group kinds from the document, code nodes from a trivial "float f(float x)" convention, the rest from FAKE_LIBRARY. */
export const fakeResolver: PortResolver = (node: NodeInstance, scope, doc) => {
  const structural = resolveGroupPorts(node, scope, doc);
  if (structural !== undefined) return structural;
  if (node.type === 'code') {
    if (node.code === undefined || !node.code.includes('('))
      return { error: 'its code defines no function: write e.g. "float f(float x) { return x; }"' };
    return { inputs: [input('x', 'float')], outputs: [output('out', 'float')] };
  }
  return Object.hasOwn(FAKE_LIBRARY, node.type) ? FAKE_LIBRARY[node.type] : undefined;
};
