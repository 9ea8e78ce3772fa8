/** A user's mesh from disk: the file (and, for a .gltf, the buffers and images it names) read and parsed by src/mesh. */
import { readFile } from 'node:fs/promises';
import { basename, dirname, join } from 'node:path';
import { MeshError, readMesh, type MeshFile, type ReadMeshResult } from '../mesh/index';

/** Reads the .glb, .gltf or .obj at `path`; a MeshError naming the file when it or a file it names cannot be read. */
export async function readMeshFile(path: string): Promise<ReadMeshResult> {
  const read = async (file: string, name: string): Promise<MeshFile> => {
    try {
      return { name, bytes: new Uint8Array(await readFile(file)) };
    } catch (e) {
      throw new MeshError(`cannot read ${file}: ${(e as NodeJS.ErrnoException).code ?? (e as Error).message}`, name);
    }
  };
  const main = await read(path, basename(path));
  const files = [main];
  if (/\.gltf$/i.test(path)) {
    let json: { buffers?: { uri?: string }[]; images?: { uri?: string }[] };
    try {
      json = JSON.parse(new TextDecoder().decode(main.bytes)) as typeof json;
    } catch (e) {
      throw new MeshError(`${main.name} is not JSON: ${(e as Error).message}`, main.name);
    }
    const uris = [...(json.buffers ?? []), ...(json.images ?? [])]
      .map((b) => b.uri)
      .filter((uri): uri is string => typeof uri === 'string' && !uri.startsWith('data:'));
    for (const uri of new Set(uris)) files.push(await read(join(dirname(path), decodeURIComponent(uri)), uri));
  }
  return readMesh(files);
}
