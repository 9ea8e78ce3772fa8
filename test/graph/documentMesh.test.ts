import { describe, expect, it } from 'vitest';
import { applyOperation } from '../../src/graph/applyOperation';
import { parseDocument } from '../../src/graph/parseDocument';
import type { DocumentMesh } from '../../src/graph/types';
import { fakeResolver } from './fakeResolver';
import { noiseGraph } from './builders';

const HASH = 'ab'.repeat(32);
const parse = (input: unknown) => parseDocument(input, { resolvePorts: fakeResolver });

describe("the document's mesh field", () => {
  it("reads a mesh reference and fills in the transform's missing parts", () => {
    const r = parse({ ...noiseGraph(), mesh: { name: 'statue.glb', hash: HASH, transform: { scale: 2 } } });
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.doc.mesh).toEqual({
      name: 'statue.glb',
      hash: HASH,
      transform: { offset: [0, 0, 0], scale: 2, rotation: [0, 0, 0] },
    });
    expect(r.diagnostics).toEqual([]);
  });

  it('leaves a document without one as it was', () => {
    const r = parse(noiseGraph());
    expect(r.ok).toBe(true);
    if (r.ok) expect('mesh' in r.doc).toBe(false);
  });

  it('refuses bad values, each with its path and what was expected', () => {
    const cases: [unknown, string, string][] = [
      [
        { name: 'a.glb', hash: 'xyz' },
        'mesh.hash',
        'expected the SHA-256 of the mesh file, 64 lowercase hex digits, got "xyz"',
      ],
      [
        { name: 'a.glb' },
        'mesh.hash',
        'missing required property "hash": expected the SHA-256 of the mesh file, 64 hex digits',
      ],
      [{ name: '', hash: HASH }, 'mesh.name', 'expected a file name, got ""'],
      [
        { name: 'a.glb', hash: HASH, transform: { scale: 0 } },
        'mesh.transform.scale',
        'expected a positive scale, got 0',
      ],
      [
        { name: 'a.glb', hash: HASH, transform: { offset: [1, 2] } },
        'mesh.transform.offset.2',
        'offset[2]: missing: expected a number',
      ],
      [
        { name: 'a.glb', hash: HASH, transform: { rotation: [0, 'a', 0] } },
        'mesh.transform.rotation.1',
        'expected a number, got "a"',
      ],
      ['statue.glb', 'mesh', 'expected a mesh { "name", "hash" }, got "statue.glb"'],
    ];
    for (const [mesh, path, message] of cases) {
      const r = parse({ ...noiseGraph(), mesh });
      expect(r.ok).toBe(false);
      const error = r.diagnostics.find((d) => d.severity === 'error');
      expect(error?.jsonPath?.join('.')).toBe(path);
      expect(error?.message).toContain(message);
    }
  });

  it('warns about an unknown property in it, like anywhere else', () => {
    const r = parse({ ...noiseGraph(), mesh: { name: 'a.glb', hash: HASH, bytes: 'AAAA' } });
    expect(r.ok).toBe(true);
    if (r.ok) expect(r.doc.mesh).toEqual({ name: 'a.glb', hash: HASH });
    expect(r.diagnostics.map((d) => d.severity)).toEqual(['warning']);
  });

  it('setMesh sets, replaces and clears it; the inverse restores the one before', () => {
    const mesh: DocumentMesh = {
      name: 'a.glb',
      hash: HASH,
      transform: { offset: [1, 0, 0], scale: 1, rotation: [0, 45, 0] },
    };
    const d = noiseGraph();
    const set = applyOperation(d, { kind: 'setMesh', mesh });
    expect(set.ok).toBe(true);
    if (!set.ok) return;
    expect(set.doc.mesh).toEqual(mesh);
    const undone = applyOperation(set.doc, set.inverse[0]);
    expect(undone.ok && undone.doc).toEqual(d);
    const cleared = applyOperation(set.doc, { kind: 'setMesh' });
    expect(cleared.ok && 'mesh' in cleared.doc).toBe(false);
    const back = cleared.ok ? applyOperation(cleared.doc, cleared.inverse[0]) : null;
    expect(back?.ok && back.doc.mesh).toEqual(mesh);
  });

  it('setMesh refuses a bad mesh in words and changes nothing', () => {
    const r = applyOperation(noiseGraph(), { kind: 'setMesh', mesh: { name: 'a.glb', hash: 'nope' } });
    expect(r.ok).toBe(false);
    if (r.ok) return;
    expect(r.error.code).toBe('invalid-value');
    expect(r.error.message).toBe(
      'cannot set the mesh: hash: expected the SHA-256 of the mesh file, 64 lowercase hex digits, got "nope"',
    );
  });
});
