import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { generateTangents } from 'mikktspace';
import { describe, expect, it } from 'vitest';
import { mikkTSpace } from '../../src/bake/mikktspaceWasm';
import { sphereMesh } from '../../src/render/shapes/sphereMesh';

const require = createRequire(import.meta.url);

describe('mikkTSpace over the package’s WebAssembly', () => {
  it('gives the same tangents as the package’s own Node entry, from the browser build’s .wasm', async () => {
    const bytes = readFileSync(require.resolve('mikktspace/dist/module/mikktspace_module_bg.wasm'));
    const generate = await mikkTSpace(async (imports) => (await WebAssembly.instantiate(bytes, imports)).instance);
    // Unwelded corners of a small UV sphere.
    const mesh = sphereMesh(8, 4);
    const corners = mesh.indices!;
    const pick = (values: Float32Array, n: number) =>
      Float32Array.from({ length: corners.length * n }, (_, i) => values[corners[Math.floor(i / n)] * n + (i % n)]);
    const [p, nrm, uv] = [pick(mesh.positions, 3), pick(mesh.normals, 3), pick(mesh.uvs, 2)];
    const ours = generate(p, nrm, uv);
    expect(ours.length).toBe(corners.length * 4);
    expect([...ours]).toEqual([...generateTangents(p, nrm, uv)]);
    // Called again, the module's memory reused: the same result.
    expect([...generate(p, nrm, uv)]).toEqual([...ours]);
  });
});
