import { describe, expect, it } from 'vitest';
import { MAX_MESH_TRIANGLES, MeshError, hashMeshFiles, readMesh, type MeshFile } from '../../src/mesh';
import { glbFile, gltfDocument, gltfFiles, objFile, QUAD, TRIANGLE } from './meshFiles';

const triple = (a: Float32Array, i: number) => [a[i * 3], a[i * 3 + 1], a[i * 3 + 2]];

/** The unit normal of triangle t from its winding. */
function faceNormal(positions: Float32Array, indices: Uint32Array, t: number): number[] {
  const [a, b, c] = [0, 1, 2].map((k) => triple(positions, indices[t * 3 + k]));
  const u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
  const v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
  const n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
  const l = Math.hypot(...n);
  return n.map((x) => x / l);
}

async function meshError(files: MeshFile[]): Promise<MeshError> {
  const error = await readMesh(files).then(
    () => null,
    (e: unknown) => e,
  );
  expect(error).toBeInstanceOf(MeshError);
  return error as MeshError;
}

describe('readMesh: glTF', () => {
  it('reads a GLB triangle: positions, a computed unit normal, no uvs or tangents, bounds', async () => {
    const { mesh, warnings } = await readMesh([await glbFile('tri.glb', gltfDocument([{ primitives: [TRIANGLE] }]))]);
    expect(mesh.name).toBe('tri.glb');
    expect([...mesh.positions]).toEqual([0, 0, 0, 1, 0, 0, 0, 1, 0]);
    expect([...mesh.indices]).toEqual([0, 1, 2]);
    for (let v = 0; v < 3; v++) expect(triple(mesh.normals, v)).toEqual([0, 0, 1]);
    expect(mesh.uvs).toBeNull();
    expect(mesh.tangents).toBeNull();
    expect(mesh.bounds).toEqual({ min: [0, 0, 0], max: [1, 1, 0] });
    expect(warnings).toEqual([]);
  });

  it('applies node transforms, a parent and its child, to positions and normals', async () => {
    const doc = gltfDocument([
      {
        name: 'parent',
        primitives: [QUAD],
        translation: [10, 0, 0],
        scale: [2, 2, 2],
        // 90 degrees about y: +z normals become +x.
        children: [
          { name: 'child', primitives: [QUAD], translation: [0, 5, 0], rotation: [0, Math.SQRT1_2, 0, Math.SQRT1_2] },
        ],
      },
    ]);
    const { mesh } = await readMesh([await glbFile('nodes.glb', doc)]);
    expect(mesh.positions.length).toBe(8 * 3);
    // The parent's quad: scaled by 2, moved by 10 in x.
    expect(triple(mesh.positions, 2)).toEqual([12, 2, 0]);
    expect(triple(mesh.normals, 0)).toEqual([0, 0, 1]);
    // The child's quad: rotated, moved by (0, 5, 0) in the parent, then the parent's transform.
    const corner = triple(mesh.positions, 4 + 1); // child's (1, 0, 0) -> rotated (0, 0, -1)
    expect(corner.map((x) => +x.toFixed(5))).toEqual([10, 10, -2]);
    expect(triple(mesh.normals, 5).map((x) => +x.toFixed(5) + 0)).toEqual([1, 0, 0]);
    expect(mesh.bounds.max[0]).toBe(12);
  });

  it('keeps faces outward under a mirroring node: the winding flips with the scale', async () => {
    const doc = gltfDocument([{ primitives: [QUAD], scale: [-1, 1, 1] }]);
    const { mesh } = await readMesh([await glbFile('mirror.glb', doc)]);
    expect(triple(mesh.normals, 0).map((x) => x + 0)).toEqual([0, 0, 1]);
    const n = faceNormal(mesh.positions, mesh.indices, 0);
    expect(n[2]).toBeCloseTo(1, 6);
  });

  it('merges every primitive of every mesh into one list, offsetting the indices', async () => {
    const doc = gltfDocument([{ primitives: [QUAD, TRIANGLE] }, { primitives: [{ ...TRIANGLE, indices: [2, 1, 0] }] }]);
    const { mesh, warnings } = await readMesh([await glbFile('many.glb', doc)]);
    expect(mesh.positions.length / 3).toBe(4 + 3 + 3);
    expect([...mesh.indices]).toEqual([0, 1, 2, 0, 2, 3, 4, 5, 6, 9, 8, 7]);
    // uvs exist on the quad only: the triangles get (0, 0), with a warning each.
    expect(mesh.uvs).not.toBeNull();
    expect([...mesh.uvs!.subarray(8)]).toEqual([0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]);
    expect(warnings).toHaveLength(2);
    expect(warnings[0]).toMatch(/^many\.glb: a mesh, primitive 1 has no texture coordinates/);
  });

  it("keeps the file's uvs and tangents, and turns strips into triangle lists", async () => {
    const strip = { positions: [0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0], mode: 5 };
    const tangents = { ...QUAD, tangents: [1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, -1] };
    const { mesh: stripMesh } = await readMesh([await glbFile('strip.glb', gltfDocument([{ primitives: [strip] }]))]);
    expect([...stripMesh.indices]).toEqual([0, 1, 2, 2, 1, 3]);
    for (let t = 0; t < 2; t++) expect(faceNormal(stripMesh.positions, stripMesh.indices, t)[2]).toBeCloseTo(1, 6);
    const { mesh } = await readMesh([await glbFile('t.glb', gltfDocument([{ primitives: [tangents] }]))]);
    expect([...mesh.uvs!]).toEqual(QUAD.uvs);
    expect([...mesh.tangents!]).toEqual(tangents.tangents);
  });

  it('skips points and lines with a warning, and refuses a file with nothing else', async () => {
    const points = { positions: [0, 0, 0, 1, 1, 1], mode: 0 };
    const doc = gltfDocument([{ meshName: 'Body', primitives: [points, QUAD, { ...points, mode: 1 }] }]);
    const { mesh, warnings } = await readMesh([await glbFile('mixed.glb', doc)]);
    expect(mesh.indices.length).toBe(6);
    expect(warnings).toEqual([
      'mixed.glb: mesh "Body", primitive 0 is points, not triangles; it was left out',
      'mixed.glb: mesh "Body", primitive 2 is lines, not triangles; it was left out',
    ]);
    const error = await meshError([await glbFile('dots.glb', gltfDocument([{ primitives: [points] }]))]);
    expect(error.message).toBe('dots.glb: no triangles (the file has no triangle meshes)');
  });

  it('reads a .gltf with its .bin like the same GLB, and names the buffer that was not given', async () => {
    const doc = gltfDocument([{ primitives: [QUAD], translation: [0, 0, 3] }]);
    const files = await gltfFiles('model.gltf', doc);
    expect(files.map((f) => f.name)).toEqual(['model.gltf', 'model.bin']);
    const fromGltf = (await readMesh(files)).mesh;
    const fromGlb = (await readMesh([await glbFile('model.glb', doc)])).mesh;
    expect([...fromGltf.positions]).toEqual([...fromGlb.positions]);
    expect([...fromGltf.indices]).toEqual([...fromGlb.indices]);
    // The buffer found by its base name when the uri has a folder.
    const json = JSON.parse(new TextDecoder().decode(files[0].bytes));
    json.buffers[0].uri = 'data%20files/model.bin';
    const moved = { name: 'model.gltf', bytes: new TextEncoder().encode(JSON.stringify(json)) };
    expect((await readMesh([moved, files[1]])).mesh.indices.length).toBe(6);
    const error = await meshError([files[0]]);
    expect(error.message).toBe('model.gltf: the buffer "model.bin" was not given (drop the .gltf with its files)');
    expect(error.file).toBe('model.gltf');
  });

  it('opens a .gltf whose images were not given (only geometry is read)', async () => {
    const doc = gltfDocument([{ primitives: [QUAD] }]);
    const [gltf, bin] = await gltfFiles('textured.gltf', doc);
    const json = JSON.parse(new TextDecoder().decode(gltf.bytes));
    json.images = [{ uri: 'albedo.png' }];
    json.textures = [{ source: 0 }];
    json.materials = [{ pbrMetallicRoughness: { baseColorTexture: { index: 0 } } }];
    json.meshes[0].primitives[0].material = 0;
    const { mesh } = await readMesh([{ name: gltf.name, bytes: new TextEncoder().encode(JSON.stringify(json)) }, bin]);
    expect(mesh.indices.length).toBe(6);
  });

  it('refuses a compressed mesh, naming the extension', async () => {
    const [gltf, bin] = await gltfFiles('draco.gltf', gltfDocument([{ primitives: [QUAD] }]));
    const json = JSON.parse(new TextDecoder().decode(gltf.bytes));
    json.extensionsUsed = json.extensionsRequired = ['KHR_draco_mesh_compression'];
    const error = await meshError([{ name: gltf.name, bytes: new TextEncoder().encode(JSON.stringify(json)) }, bin]);
    expect(error.message).toBe(
      'draco.gltf: the mesh is compressed with KHR_draco_mesh_compression, which texgraph does not read; export it without compression',
    );
  });
});

describe('readMesh: hostile glTF', () => {
  it('says a truncated GLB was cut short', async () => {
    const whole = await glbFile('cut.glb', gltfDocument([{ primitives: [QUAD] }]));
    const error = await meshError([{ name: 'cut.glb', bytes: whole.bytes.subarray(0, whole.bytes.length - 10) }]);
    expect(error.message).toBe(
      `cut.glb: a broken GLB file: the header says ${whole.bytes.length} bytes but the file has ${whole.bytes.length - 10} (it was cut short)`,
    );
    const header = await meshError([{ name: 'tiny.glb', bytes: whole.bytes.subarray(0, 12) }]);
    expect(header.message).toBe('tiny.glb: a broken GLB file: it is 12 bytes long, shorter than a GLB header');
  });

  it('refuses an accessor whose count is past its buffer, before allocating it', async () => {
    const [gltf, bin] = await gltfFiles('huge.gltf', gltfDocument([{ primitives: [QUAD] }]));
    const json = JSON.parse(new TextDecoder().decode(gltf.bytes));
    json.accessors[0].count = 2_000_000_000;
    const error = await meshError([{ name: gltf.name, bytes: new TextEncoder().encode(JSON.stringify(json)) }, bin]);
    expect(error.message).toBe(
      'huge.gltf: a broken glTF file: accessor 0 holds 2000000000 elements, more than its buffer view has room for',
    );
  });

  it('refuses a buffer shorter than it says', async () => {
    const [gltf, bin] = await gltfFiles('short.gltf', gltfDocument([{ primitives: [QUAD] }]));
    const error = await meshError([gltf, { name: bin.name, bytes: bin.bytes.subarray(0, 8) }]);
    expect(error.message).toMatch(
      /^short\.gltf: a broken glTF file: buffer 0 says \d+ bytes but has 8 \(cut short\?\)$/,
    );
  });

  it('names the vertex whose position is NaN, and the triangle whose index is out of range', async () => {
    const nan = { ...TRIANGLE, positions: [0, 0, 0, NaN, 0, 0, 0, 1, 0] };
    const error = await meshError([await glbFile('nan.glb', gltfDocument([{ meshName: 'Head', primitives: [nan] }]))]);
    expect(error.message).toBe(
      'nan.glb: mesh "Head", primitive 0: vertex 1 has a position that is not a finite number (NaN)',
    );
    const far = { ...TRIANGLE, indices: [0, 1, 2, 0, 2, 7] };
    const index = await meshError([await glbFile('far.glb', gltfDocument([{ primitives: [far] }]))]);
    expect(index.message).toBe('far.glb: a mesh, primitive 0: triangle 1 uses vertex 7, but there are only 3');
  });

  it(`refuses more than MAX_MESH_TRIANGLES (${MAX_MESH_TRIANGLES}) triangles, counting instances, before merging`, async () => {
    // One 1,000-triangle mesh drawn by enough nodes to pass the limit.
    const positions: number[] = [];
    for (let i = 0; i < 3000; i++) positions.push(i, i % 7, 0);
    const doc = gltfDocument([{ primitives: [{ positions }] }]);
    const mesh = doc.getRoot().listMeshes()[0];
    const scene = doc.getRoot().listScenes()[0];
    const copies = MAX_MESH_TRIANGLES / 1000;
    for (let i = 0; i < copies; i++) scene.addChild(doc.createNode().setMesh(mesh));
    const error = await meshError([await glbFile('crowd.glb', doc)]);
    const total = (copies + 1) * 1000;
    expect(error.message).toBe(
      `crowd.glb: ${total.toLocaleString('en-US')} triangles is more than texgraph takes (${MAX_MESH_TRIANGLES.toLocaleString('en-US')}); decimate the mesh first`,
    );
  });

  it('says when a file is not a mesh at all, or empty, or there is none', async () => {
    const png = { name: 'photo.png', bytes: new Uint8Array([0x89, 0x50, 0x4e, 0x47, 13, 10, 26, 10, 0, 0]) };
    expect((await meshError([png])).message).toBe('photo.png: not a glTF or OBJ file');
    expect((await meshError([{ name: 'x.dat', bytes: new Uint8Array() }])).message).toBe('x.dat: the file is empty');
    expect((await meshError([])).message).toBe('no file was given');
    const binary = { name: 'noise.obj', bytes: new Uint8Array([0xff, 0xfe, 1, 2, 3, 0x89, 10]) };
    expect((await meshError([binary])).message).toBe('noise.obj: not a glTF or OBJ file');
    const notJson = { name: 'bad.gltf', bytes: new TextEncoder().encode('{"asset": ') };
    expect((await meshError([notJson])).message).toMatch(/^bad\.gltf: a broken glTF file: not valid JSON \(/);
  });
});

describe('readMesh: OBJ', () => {
  it('reads quads with uvs and normals: two triangles per quad, shared corners welded, v flipped to glTF', async () => {
    const text = `# a unit quad
o quad
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vn 0 0 1
f 1/1/1 2/2/1 3/3/1 4/4/1
`;
    const { mesh, warnings } = await readMesh([objFile('quad.obj', text)]);
    expect(warnings).toEqual([]);
    expect(mesh.indices.length).toBe(6);
    expect(mesh.positions.length).toBe(12);
    expect([...mesh.indices]).toEqual([0, 1, 2, 0, 2, 3]);
    expect([...mesh.uvs!]).toEqual([0, 1, 1, 1, 1, 0, 0, 0]);
    expect(triple(mesh.normals, 3)).toEqual([0, 0, 1]);
    expect(faceNormal(mesh.positions, mesh.indices, 1)[2]).toBeCloseTo(1, 6);
  });

  it('computes smooth outward normals without vn, across uv seams, and takes negative indices', async () => {
    // A tetrahedron, written with negative (relative) indices and a uv seam on one corner.
    const text = `v 1 1 1
v 1 -1 -1
v -1 1 -1
v -1 -1 1
vt 0 0
vt 1 0
vt 0 1
vt 1 1
f -4/1 -3/2 -2/3
f -4/1 -1/2 -3/2
f -4/4 -2/3 -1/2
f -3/2 -1/2 -2/3
`;
    const { mesh } = await readMesh([objFile('tetra.obj', text)]);
    expect(mesh.indices.length).toBe(12);
    for (let t = 0; t < 4; t++) {
      const n = faceNormal(mesh.positions, mesh.indices, t);
      const a = triple(mesh.positions, mesh.indices[t * 3]);
      const b = triple(mesh.positions, mesh.indices[t * 3 + 1]);
      const c = triple(mesh.positions, mesh.indices[t * 3 + 2]);
      const centre = [0, 1, 2].map((k) => (a[k] + b[k] + c[k]) / 3);
      expect(n[0] * centre[0] + n[1] * centre[1] + n[2] * centre[2]).toBeGreaterThan(0);
    }
    for (let v = 0; v < mesh.positions.length / 3; v++) {
      const p = triple(mesh.positions, v);
      const n = triple(mesh.normals, v);
      // Smooth: each corner's normal points along the corner (the tetrahedron is centred).
      const cos = (p[0] * n[0] + p[1] * n[1] + p[2] * n[2]) / Math.hypot(...p);
      expect(cos).toBeCloseTo(1, 5);
    }
    // Vertex 1 appears with two uvs, so it is two vertices (with one normal).
    expect(mesh.positions.length / 3).toBe(5);
  });

  it('reads a file with neither uvs nor normals', async () => {
    const { mesh } = await readMesh([objFile('bare.obj', 'v 0 0 0\nv 2 0 0\nv 0 2 0\nf 1 2 3\n')]);
    expect(mesh.uvs).toBeNull();
    expect(triple(mesh.normals, 0)).toEqual([0, 0, 1]);
    expect(mesh.bounds).toEqual({ min: [0, 0, 0], max: [2, 2, 0] });
  });

  it('drops uvs when only some faces have them, rather than making some up', async () => {
    const text = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nf 1/1 2/1 3/1\nf 2 4 3\n';
    const { mesh } = await readMesh([objFile('mixed.obj', text)]);
    expect(mesh.indices.length).toBe(6);
    expect(mesh.uvs).toBeNull();
  });

  it('leaves out lines and other statements with a warning', async () => {
    const text = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\ncstype bspline\nf 1 2 3\nl 2 3\n';
    const { mesh, warnings } = await readMesh([objFile('lines.obj', text)]);
    expect(mesh.indices.length).toBe(3);
    expect(warnings).toEqual(['lines.obj: left out 2 "l" lines, 1 "cstype" line (texgraph reads faces only)']);
  });

  it('names the line of a face that uses a missing vertex, texture coordinate or normal, and of a bad vertex', async () => {
    const base = 'v 0 0 0\nv 1 0 0\nv 0 1 0\n';
    const cases: [string, string][] = [
      [`${base}f 1 2 4\n`, 'bad.obj, line 4: the face corner "4" names vertex 4, but 3 vertices are defined before it'],
      [
        `${base}f 1 2 -4\n`,
        'bad.obj, line 4: the face corner "-4" names vertex -4, but 3 vertices are defined before it',
      ],
      [
        `${base}vt 0 0\nf 1/1 2/2 3/1\n`,
        'bad.obj, line 5: the face corner "2/2" names texture coordinate 2, but 1 texture coordinates ("vt") are defined before it',
      ],
      [
        `${base}f 1//1 2//1 3//1\n`,
        'bad.obj, line 4: the face corner "1//1" names normal 1, but 0 normals ("vn") are defined before it',
      ],
      ['v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n', 'bad.obj, line 2: a vertex ("v") needs three finite numbers'],
      [`${base}f 1 2\n`, 'bad.obj, line 4: a face needs at least three corners, this one has 2'],
      [`${base}f 1 2 3\n@@@\n`, 'bad.obj, line 5: "@@@" is not an OBJ statement'],
    ];
    for (const [text, message] of cases) expect((await meshError([objFile('bad.obj', text)])).message).toBe(message);
    expect((await meshError([objFile('empty.obj', '# nothing\nv 0 0 0\n')])).message).toBe(
      'empty.obj: no triangles (the file has no faces)',
    );
  });
});

describe('hashMeshFiles', () => {
  it('is the SHA-256 of a single file, and depends on every file of a .gltf but not their order', async () => {
    const abc = { name: 'a.obj', bytes: new TextEncoder().encode('abc') };
    expect(await hashMeshFiles([abc])).toBe('ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad');
    const files = await gltfFiles('m.gltf', gltfDocument([{ primitives: [QUAD] }]));
    const hash = await hashMeshFiles(files);
    expect(hash).toMatch(/^[0-9a-f]{64}$/);
    expect(await hashMeshFiles([...files].reverse())).toBe(hash);
    const changed = { ...files[1], bytes: files[1].bytes.map((b, i) => (i === 0 ? b ^ 1 : b)) };
    expect(await hashMeshFiles([files[0], changed])).not.toBe(hash);
  });
});
