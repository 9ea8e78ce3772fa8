// Driver and glslang info logs mapped back to the node (and the line of its code) that
// caused them, from a real glslangValidator run on a broken code node.
import { describe, expect, it } from 'vitest';
import { compile } from '../../src/compiler/compile';
import { mapGlslLog, parseGlslLog } from '../../src/compiler/mapGlslLog';
import { validateGlsl } from '../../src/node/glslang';
import { codeNode, doc, edge, group, node } from './docs';

// Parses and names nothing undeclared (the compiler checks syntax, structure and names)
// but does not type-check: a vec2 returned as a float at line 3.
const BROKEN = 'float f(float x) {\n    float y = x * 2.0;\n    return y + vec2(x);\n}\n';

describe('mapGlslLog', () => {
  it('maps a real glslang error in a code node to the node and the line in its code', () => {
    const d = doc(
      [node('a', 'math/add'), codeNode('broken', BROKEN), node('o', 'output/surface')],
      [edge('a.out', 'broken.x'), edge('broken.out', 'o.color')],
    );
    const r = compile(d);
    expect(r.source).not.toBe('');
    const v = validateGlsl(r.source);
    expect(v.ok).toBe(false);
    expect(v.log).toMatch(/'return'/);
    const mapped = mapGlslLog(v.log, r);
    expect(mapped.length).toBeGreaterThan(0);
    expect(mapped[0]).toMatchObject({ severity: 'error', code: 'glsl', node: 'broken', path: [], line: 3 });
    expect(mapped[0].message).toContain("'return'");
  });

  it("names the code's functions as the user wrote them, not as the compiler renamed them", () => {
    const code = 'float helper(float a) {\n    return a;\n}\nfloat f(float x) {\n    return helper(vec2(x));\n}\n';
    const d = doc(
      [node('a', 'math/add'), codeNode('k', code), node('o', 'output/surface')],
      [edge('a.out', 'k.x'), edge('k.out', 'o.color')],
    );
    const r = compile(d);
    const v = validateGlsl(r.source);
    expect(v.ok).toBe(false);
    expect(v.log).toMatch(/'c\d+_0'/);
    const mapped = mapGlslLog(v.log, r);
    expect(mapped[0]).toMatchObject({ node: 'k', line: 5 });
    expect(mapped[0].message).toContain("'helper'");
    expect(mapped.map((m) => m.message).join('\n')).not.toMatch(/\bc\d+_\d+\b/);
  });

  it('inside a group, names the instance path', () => {
    const G = group(
      'G',
      [],
      [{ name: 'y', type: 'float' }],
      [codeNode('inner', BROKEN), node('out', 'group/output')],
      [edge('inner.out', 'out.y')],
    );
    const r = compile(
      doc([node('inst', 'group', { group: 'G' }), node('o', 'output/surface')], [edge('inst.y', 'o.color')], { G }),
    );
    const mapped = mapGlslLog(validateGlsl(r.source).log, r);
    expect(mapped[0]).toMatchObject({ node: 'inner', path: ['inst'], line: 3 });
  });

  it('understands the Mesa format and maps a call line to the node called there', () => {
    const r = compile(doc([node('a', 'math/add'), node('o', 'output/surface')], [edge('a.out', 'o.color')]));
    const call = r.nodeLines.find((l) => l.kind === 'call' && l.node === 'a');
    expect(call).toBeDefined();
    const mapped = mapGlslLog(`0:${call!.start}(12): error: something went wrong\n`, r);
    expect(mapped).toMatchObject([{ severity: 'error', node: 'a', path: [], line: call!.start }]);
  });

  it('keeps lines no node owns as plain diagnostics', () => {
    const r = compile(doc([node('a', 'math/add'), node('o', 'output/surface')], [edge('a.out', 'o.color')]));
    expect(mapGlslLog('ERROR: 0:1: bad version\n', r)).toEqual([
      { severity: 'error', code: 'glsl', line: 1, message: 'generated shader line 1: bad version' },
    ]);
  });

  it('parses both formats and skips summary lines', () => {
    expect(
      parseGlslLog(
        "ERROR: 0:57: 'x' : undeclared identifier\nERROR: 0:57: '' : compilation terminated\nERROR: 2 compilation errors.  No code generated.\n0:12(3): warning: unused\n",
      ),
    ).toEqual([
      { severity: 'error', line: 57, message: "'x' : undeclared identifier" },
      { severity: 'warning', line: 12, message: 'unused' },
    ]);
  });
});
