/**
 * Reads a mesh file from disk for the Node API and the CLI: a .glb or .obj alone, a .gltf
 * with the buffers it names (found relative to its folder, as the glTF spec resolves URIs).
 * Failures are MeshErrors naming the file as given.
 */
import { readFile } from 'node:fs/promises';
import { dirname, resolve } from 'node:path';
import { MeshError, readMesh, type MeshFile, type ReadMeshResult } from '../mesh/readMesh';

/** Reads and parses the mesh at `path`. */
export async function readMeshFile(path: string): Promise<ReadMeshResult> {
  const main: MeshFile = { name: path, bytes: await readOrThrow(path, path) };
  const files = [main];
  if (/\.gltf$/i.test(path))
    for (const uri of externalUris(main.bytes)) files.push({ name: uri, bytes: await readOrThrow(path, uri) });
  return readMesh(files);
}

/** The decoded URIs of a .gltf's external buffers (none when it is not JSON: readMesh says so). */
function externalUris(bytes: Uint8Array): string[] {
  let json: { buffers?: { uri?: unknown }[] };
  try {
    json = JSON.parse(new TextDecoder().decode(bytes));
  } catch {
    return [];
  }
  const uris = (Array.isArray(json?.buffers) ? json.buffers : [])
    .map((b) => b?.uri)
    .filter((uri): uri is string => typeof uri === 'string' && !uri.startsWith('data:'));
  return [...new Set(uris.map((uri) => safeDecode(uri)))];
}

async function readOrThrow(main: string, name: string): Promise<Uint8Array> {
  const path = name === main ? main : resolve(dirname(main), name);
  try {
    return new Uint8Array(await readFile(path));
  } catch (e) {
    const code = (e as NodeJS.ErrnoException).code;
    const reason =
      code === 'ENOENT'
        ? 'no such file'
        : code === 'EISDIR'
          ? 'is a directory'
          : code === 'EACCES' || code === 'EPERM'
            ? 'permission denied'
            : (e as Error).message;
    const what = name === main ? 'cannot read the mesh' : `cannot read its buffer "${name}"`;
    throw new MeshError(`${main}: ${what}: ${reason}`, main);
  }
}

function safeDecode(uri: string): string {
  try {
    return decodeURIComponent(uri);
  } catch {
    return uri;
  }
}
