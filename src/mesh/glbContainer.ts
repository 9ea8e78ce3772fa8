/**
 * The GLB container (glTF 2.0 spec, "Binary glTF Layout"): a 12-byte header, a JSON chunk
 * and an optional BIN chunk. Read here with a DataView rather than by @gltf-transform/core,
 * whose reader assumes aligned, complete input: a truncated or misaligned file gets a
 * message saying which part is missing instead of a RangeError.
 */
import { MeshError } from './meshError';
import { decodeUtf8 } from './utf8';

const GLB_MAGIC = 0x46546c67; // 'glTF'
const JSON_CHUNK = 0x4e4f534a; // 'JSON'
const BIN_CHUNK = 0x004e4942; // 'BIN\0'

/** Whether the bytes start with the GLB magic. */
export function isGlb(bytes: Uint8Array): boolean {
  return bytes.length >= 4 && new DataView(bytes.buffer, bytes.byteOffset, 4).getUint32(0, true) === GLB_MAGIC;
}

export interface GlbChunks {
  readonly json: unknown;
  readonly bin: Uint8Array | null;
}

/** Splits a GLB into its JSON (parsed) and its BIN chunk. */
export function readGlbContainer(file: string, bytes: Uint8Array): GlbChunks {
  const broken = (what: string) => new MeshError(`${file}: a broken GLB file: ${what}`, file);
  if (bytes.length < 20) throw broken(`it is ${bytes.length} bytes long, shorter than a GLB header`);
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const version = view.getUint32(4, true);
  if (version !== 2) throw broken(`it is GLB version ${version}; texgraph reads glTF 2.0`);
  const length = view.getUint32(8, true);
  if (length > bytes.length)
    throw broken(`the header says ${length} bytes but the file has ${bytes.length} (it was cut short)`);
  let json: unknown;
  let bin: Uint8Array | null = null;
  let offset = 12;
  while (offset + 8 <= length) {
    const chunkLength = view.getUint32(offset, true);
    const type = view.getUint32(offset + 4, true);
    const start = offset + 8;
    if (start + chunkLength > length)
      throw broken(
        `a chunk at byte ${offset} says ${chunkLength} bytes but only ${length - start} follow (it was cut short)`,
      );
    const data = bytes.subarray(start, start + chunkLength);
    if (offset === 12) {
      if (type !== JSON_CHUNK) throw broken('its first chunk is not the JSON chunk');
      try {
        json = JSON.parse(decodeUtf8(data));
      } catch (error) {
        throw broken(`its JSON chunk is not valid JSON (${(error as Error).message})`);
      }
    } else if (type === BIN_CHUNK && bin === null) bin = data;
    offset = start + chunkLength + ((4 - (chunkLength % 4)) % 4);
  }
  if (json === undefined) throw broken('it has no JSON chunk');
  return { json, bin };
}
