/**
 * The .mtlx beside every preset's maps validates with the MaterialX library (Python,
 * installed by scripts/setup-system.sh) against its standard node definitions, and names
 * only files the set holds.
 */
import { spawnSync } from 'node:child_process';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { PRESET_NAMES } from '../../src/export/index';
import { exportSet } from '../../src/node/exportSet';
import { closeSharedDevice } from '../../src/node/sharedDevice';
import { graph } from './graphs';

afterAll(() => closeSharedDevice());

const VALIDATE = `
import sys, MaterialX as mx
doc = mx.createDocument()
mx.readFromXmlFile(doc, sys.argv[1])
lib = mx.createDocument()
mx.loadLibraries(mx.getDefaultDataLibraryFolders(), mx.getDefaultDataSearchPath(), lib)
doc.setDataLibrary(lib)
ok, message = doc.validate()
shader = doc.getNodes()[0] if doc.getNodes() else None
print('valid' if ok else 'invalid: ' + message)
for node in doc.getMaterialNodes():
    for s in mx.getShaderNodes(node):
        print('shader', s.getCategory(), s.getNodeDef().getName() if s.getNodeDef() else 'no-nodedef', len(s.getInputs()))
`;

const doc = graph(
  [
    ['c', 'input/color', { color: [0.5, 0.3, 0.2, 1] }],
    ['out', 'output/surface', { roughness: 0.4 }],
  ],
  ['c.out->out.color'],
);

describe('MaterialX export', () => {
  it.each(PRESET_NAMES)("the %s set's .mtlx validates and wires gltf_pbr to files of the set", async (preset) => {
    const dir = mkdtempSync(join(tmpdir(), 'texgraph-mtlx-'));
    const files = await exportSet(doc, { preset, size: 4, name: 'clay' });
    for (const f of files) writeFileSync(join(dir, f.file), f.bytes);
    const mtlx = files.find((f) => f.file === 'clay.mtlx');
    expect(mtlx).toBeDefined();
    const run = spawnSync('python3', ['-c', VALIDATE, join(dir, 'clay.mtlx')], { encoding: 'utf8' });
    if (/No module named 'MaterialX'/.test(run.stderr))
      throw new Error(
        'the MaterialX Python library is missing: run scripts/setup-system.sh or python3 -m pip install materialx',
      );
    expect(run.stderr).toBe('');
    expect(run.stdout).toMatch(/^valid$/m);
    // The surface shader resolved to the standard library's glTF node definition, with every map wired.
    expect(run.stdout).toMatch(/^shader gltf_pbr ND_gltf_pbr_surfaceshader [4-9]$/m);
    const named = [...(mtlx as { bytes: Buffer }).bytes.toString().matchAll(/type="filename" value="([^"]+)"/g)].map(
      (m) => m[1],
    );
    expect(named.length).toBeGreaterThanOrEqual(3);
    for (const file of named) expect(files.map((f) => f.file)).toContain(file);
  });
});
