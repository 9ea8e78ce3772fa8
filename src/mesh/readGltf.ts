/**
 * glTF 2.0 (a .glb, or a .gltf with its buffers) to mesh parts, read by
 * @gltf-transform/core. Only geometry is read: materials, textures and images are dropped
 * before parsing, so a .gltf given without its images still opens. Every node of the
 * default scene that holds a mesh contributes its primitives in world space.
 */
import { WebIO, type Accessor, type Document, type Node as GltfNode, type Primitive } from '@gltf-transform/core';
import { isGlb, readGlbContainer } from './glbContainer';
import { checkTriangleCount, MeshError } from './meshError';
import type { MeshPart } from './meshParts';
import type { MeshFile } from './meshFile';
import { decodeUtf8 } from './utf8';

/** Extensions that change how geometry is stored; texgraph reads none of them. */
const COMPRESSION = ['KHR_draco_mesh_compression', 'EXT_meshopt_compression'];
/** The key gltf-transform expects for a GLB's BIN chunk. */
const GLB_BUFFER = '@glb.bin';

const MODE_NAMES = ['points', 'lines', 'a line loop', 'a line strip'];

type Json = Record<string, unknown>;

/** Reads `main` (a .glb or .gltf) and the buffers it names among `files`. */
export async function readGltfParts(
  main: MeshFile,
  files: readonly MeshFile[],
  warnings: string[],
): Promise<MeshPart[]> {
  const file = main.name;
  const { json, resources } = isGlb(main.bytes) ? fromGlb(main) : fromGltf(main, files);
  checkJson(file, json, resources);
  let doc: Document;
  try {
    doc = await new WebIO().readJSON({
      json: json as never,
      resources: resources as Record<string, Uint8Array<ArrayBuffer>>,
    });
  } catch (error) {
    throw new MeshError(`${file}: a broken glTF file: ${(error as Error).message}`, file);
  }
  const instances = meshNodes(doc);
  let triangles = 0;
  for (const node of instances)
    for (const prim of node.getMesh()!.listPrimitives()) triangles += primitiveTriangles(prim);
  checkTriangleCount(file, triangles);
  const parts: MeshPart[] = [];
  for (const node of instances) {
    const mesh = node.getMesh()!;
    const meshName = mesh.getName() ? `mesh "${mesh.getName()}"` : 'a mesh';
    mesh.listPrimitives().forEach((prim, index) => {
      const label = `${meshName}, primitive ${index}`;
      const mode = prim.getMode();
      if (mode < 4) {
        warnings.push(`${file}: ${label} is ${MODE_NAMES[mode] ?? `mode ${mode}`}, not triangles; it was left out`);
        return;
      }
      parts.push(primitivePart(file, label, prim, node.getWorldMatrix()));
    });
  }
  return parts;
}

function fromGlb(main: MeshFile): { json: Json; resources: Record<string, Uint8Array> } {
  const { json, bin } = readGlbContainer(main.name, main.bytes);
  if (!isObject(json)) throw new MeshError(`${main.name}: a broken GLB file: its JSON is not an object`, main.name);
  const resources: Record<string, Uint8Array> = {};
  const buffers = Array.isArray(json.buffers) ? json.buffers : [];
  if (isObject(buffers[0]) && buffers[0].uri === undefined) {
    if (!bin) throw new MeshError(`${main.name}: a broken GLB file: its buffer 0 has no BIN chunk`, main.name);
    buffers[0].uri = GLB_BUFFER;
    resources[GLB_BUFFER] = bin;
  }
  stripMaterials(main.name, json);
  resolveBuffers(main.name, json, [], resources);
  return { json, resources };
}

function fromGltf(main: MeshFile, files: readonly MeshFile[]): { json: Json; resources: Record<string, Uint8Array> } {
  let json: unknown;
  try {
    json = JSON.parse(decodeUtf8(main.bytes));
  } catch (error) {
    throw new MeshError(`${main.name}: a broken glTF file: not valid JSON (${(error as Error).message})`, main.name);
  }
  if (!isObject(json)) throw new MeshError(`${main.name}: a broken glTF file: the JSON is not an object`, main.name);
  stripMaterials(main.name, json);
  const resources: Record<string, Uint8Array> = {};
  resolveBuffers(main.name, json, files, resources);
  return { json, resources };
}

/** Drops what only shading needs, and the required extensions that only it needed. */
function stripMaterials(file: string, json: Json): void {
  for (const key of ['materials', 'textures', 'images', 'samplers']) delete json[key];
  for (const mesh of arrayOf(json.meshes)) for (const prim of arrayOf(mesh.primitives)) delete prim.material;
  const required = Array.isArray(json.extensionsRequired) ? (json.extensionsRequired as unknown[]) : [];
  const compressed = required.find((name): name is string => COMPRESSION.includes(name as string));
  if (compressed)
    throw new MeshError(
      `${file}: the mesh is compressed with ${compressed}, which texgraph does not read; export it without compression`,
      file,
    );
  delete json.extensionsRequired;
}

/** Finds each external buffer among the given files (by its URI, decoded, or its base name). */
function resolveBuffers(
  file: string,
  json: Json,
  files: readonly MeshFile[],
  resources: Record<string, Uint8Array>,
): void {
  arrayOf(json.buffers).forEach((buffer) => {
    const uri = buffer.uri;
    if (typeof uri !== 'string' || uri in resources || uri.startsWith('data:')) return;
    const wanted = safeDecode(uri);
    const base = wanted.split('/').pop()!;
    const given = files.find((f) => f.name === wanted) ?? files.find((f) => f.name.split('/').pop() === base);
    if (!given)
      throw new MeshError(`${file}: the buffer "${wanted}" was not given (drop the .gltf with its files)`, file);
    resources[uri] = given.bytes;
  });
}

/** Checks the sizes the reader trusts: buffers as long as they say, accessors inside their views. */
function checkJson(file: string, json: Json, resources: Record<string, Uint8Array>): void {
  const broken = (what: string) => new MeshError(`${file}: a broken glTF file: ${what}`, file);
  const buffers = arrayOf(json.buffers);
  const views = arrayOf(json.bufferViews);
  buffers.forEach((buffer, i) => {
    const uri = buffer.uri;
    const bytes = typeof uri === 'string' && !uri.startsWith('data:') ? resources[uri] : undefined;
    const length = Number(buffer.byteLength);
    if (bytes && !(length <= bytes.length))
      throw broken(`buffer ${i} says ${buffer.byteLength} bytes but has ${bytes.length} (cut short?)`);
  });
  views.forEach((view, i) => {
    const buffer = buffers[Number(view.buffer)];
    const end = Number(view.byteOffset ?? 0) + Number(view.byteLength);
    if (!buffer) throw broken(`buffer view ${i} names buffer ${String(view.buffer)}, which does not exist`);
    if (!(end <= Number(buffer.byteLength)))
      throw broken(`buffer view ${i} ends at byte ${end}, past its buffer (${String(buffer.byteLength)} bytes)`);
  });
  arrayOf(json.accessors).forEach((accessor, i) => {
    if (accessor.bufferView === undefined) return;
    const view = views[Number(accessor.bufferView)];
    if (!view) throw broken(`accessor ${i} names buffer view ${String(accessor.bufferView)}, which does not exist`);
    const count = Number(accessor.count);
    const size = elementBytes(accessor);
    const stride = Number(view.byteStride ?? size);
    const end = Number(accessor.byteOffset ?? 0) + (count > 0 ? stride * (count - 1) + size : 0);
    if (!Number.isSafeInteger(count) || count < 0 || !(end <= Number(view.byteLength)))
      throw broken(`accessor ${i} holds ${String(accessor.count)} elements, more than its buffer view has room for`);
  });
}

const COMPONENT_BYTES: Record<number, number> = { 5120: 1, 5121: 1, 5122: 2, 5123: 2, 5125: 4, 5126: 4 };
const TYPE_SIZES: Record<string, number> = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4, MAT2: 4, MAT3: 9, MAT4: 16 };

function elementBytes(accessor: Json): number {
  return (COMPONENT_BYTES[Number(accessor.componentType)] ?? 4) * (TYPE_SIZES[String(accessor.type)] ?? 1);
}

/** The nodes of the default scene (or of every root, without scenes) that hold a mesh. */
function meshNodes(doc: Document): GltfNode[] {
  const root = doc.getRoot();
  const scene = root.getDefaultScene() ?? root.listScenes()[0];
  const nodes: GltfNode[] = [];
  if (scene) scene.traverse((node) => void (node.getMesh() && nodes.push(node)));
  else for (const node of root.listNodes()) if (node.getMesh()) nodes.push(node);
  return nodes;
}

function primitiveTriangles(prim: Primitive): number {
  const count = prim.getIndices()?.getCount() ?? prim.getAttribute('POSITION')?.getCount() ?? 0;
  const mode = prim.getMode();
  return mode === 4 ? Math.floor(count / 3) : mode > 4 ? Math.max(0, count - 2) : 0;
}

/** One triangle primitive in world space: strips and fans become lists, mirrored nodes keep their winding. */
function primitivePart(file: string, label: string, prim: Primitive, matrix: ArrayLike<number>): MeshPart {
  const position = prim.getAttribute('POSITION');
  if (!position) throw new MeshError(`${file}: ${label} has no POSITION attribute`, file);
  const count = position.getCount();
  const positions = readFloats(position, 3);
  const normalAccessor = prim.getAttribute('NORMAL');
  const uvAccessor = prim.getAttribute('TEXCOORD_0');
  const tangentAccessor = prim.getAttribute('TANGENT');
  const normals = normalAccessor && normalAccessor.getCount() === count ? readFloats(normalAccessor, 3) : null;
  const uvs = uvAccessor && uvAccessor.getCount() === count ? readFloats(uvAccessor, 2) : null;
  const tangents = tangentAccessor && tangentAccessor.getCount() === count ? readFloats(tangentAccessor, 4) : null;
  const m = Array.from(matrix);
  const mirrored = transformVertices(m, positions, normals, tangents);
  const indices = triangleList(prim, count, mirrored);
  return { label, positions, normals, uvs, tangents, indices };
}

/** An accessor's elements as floats (normalised integers become [0, 1] or [-1, 1], as the spec says). */
function readFloats(accessor: Accessor, size: number): Float32Array {
  const array = accessor.getArray();
  const count = accessor.getCount();
  const own = accessor.getElementSize();
  if (array instanceof Float32Array && own === size) return new Float32Array(array.subarray(0, count * size));
  const out = new Float32Array(count * size);
  const element: number[] = [];
  for (let i = 0; i < count; i++) {
    accessor.getElement(i, element);
    for (let c = 0; c < size; c++) out[i * size + c] = c < own ? element[c] : c === 3 ? 1 : 0;
  }
  return out;
}

/**
 * Applies a column-major world matrix in place: positions by it, normals by its inverse
 * transpose, tangents by its upper 3x3 (w flips with a mirror). Returns whether it mirrors.
 */
function transformVertices(
  m: readonly number[],
  positions: Float32Array,
  normals: Float32Array | null,
  tangents: Float32Array | null,
): boolean {
  const [a, b, c, , d, e, f, , g, h, i] = m;
  const det = a * (e * i - f * h) - d * (b * i - c * h) + g * (b * f - c * e);
  const identity = m.every((value, k) => value === (k % 5 === 0 ? 1 : 0));
  if (identity) return false;
  for (let k = 0; k < positions.length; k += 3) {
    const x = positions[k];
    const y = positions[k + 1];
    const z = positions[k + 2];
    positions[k] = a * x + d * y + g * z + m[12];
    positions[k + 1] = b * x + e * y + h * z + m[13];
    positions[k + 2] = c * x + f * y + i * z + m[14];
  }
  // The cofactor matrix: the inverse transpose times det, so its sign keeps normals outward.
  const n = [
    e * i - f * h,
    h * c - b * i,
    b * f - e * c,
    g * f - d * i,
    a * i - g * c,
    d * c - a * f,
    d * h - g * e,
    g * b - a * h,
    a * e - d * b,
  ];
  const s = det < 0 ? -1 : 1;
  if (normals)
    for (let k = 0; k < normals.length; k += 3) {
      const x = normals[k];
      const y = normals[k + 1];
      const z = normals[k + 2];
      normals[k] = s * (n[0] * x + n[1] * y + n[2] * z);
      normals[k + 1] = s * (n[3] * x + n[4] * y + n[5] * z);
      normals[k + 2] = s * (n[6] * x + n[7] * y + n[8] * z);
    }
  if (tangents)
    for (let k = 0; k < tangents.length; k += 4) {
      const x = tangents[k];
      const y = tangents[k + 1];
      const z = tangents[k + 2];
      const tx = a * x + d * y + g * z;
      const ty = b * x + e * y + h * z;
      const tz = c * x + f * y + i * z;
      const length = Math.hypot(tx, ty, tz) || 1;
      tangents[k] = tx / length;
      tangents[k + 1] = ty / length;
      tangents[k + 2] = tz / length;
      tangents[k + 3] *= s;
    }
  return det < 0;
}

/** The primitive's triangles as a list (three indices each), in the winding the file means. */
function triangleList(prim: Primitive, count: number, mirrored: boolean): Uint32Array {
  const source = prim.getIndices()?.getArray();
  const at = source ? (k: number) => source[k] : (k: number) => k;
  const n = source ? source.length : count;
  const mode = prim.getMode();
  const triangles = mode === 4 ? Math.floor(n / 3) : Math.max(0, n - 2);
  const out = new Uint32Array(triangles * 3);
  if (mode === 4 && !mirrored) {
    for (let k = 0; k < out.length; k++) out[k] = at(k);
    return out;
  }
  for (let t = 0; t < triangles; t++) {
    let i0: number;
    let i1: number;
    let i2: number;
    if (mode === 4) [i0, i1, i2] = [at(3 * t), at(3 * t + 1), at(3 * t + 2)];
    else if (mode === 5) [i0, i1, i2] = t % 2 === 0 ? [at(t), at(t + 1), at(t + 2)] : [at(t + 1), at(t), at(t + 2)];
    else [i0, i1, i2] = [at(0), at(t + 1), at(t + 2)];
    out[3 * t] = i0;
    out[3 * t + 1] = mirrored ? i2 : i1;
    out[3 * t + 2] = mirrored ? i1 : i2;
  }
  return out;
}

function isObject(value: unknown): value is Json {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}

function arrayOf(value: unknown): Json[] {
  return Array.isArray(value) ? value.filter(isObject) : [];
}

function safeDecode(uri: string): string {
  try {
    return decodeURIComponent(uri);
  } catch {
    return uri;
  }
}
