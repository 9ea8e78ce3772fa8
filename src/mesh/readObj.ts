/**
 * Wavefront OBJ to one mesh part, parsed by @loaders.gl/obj (vis.gl's port of three.js's
 * OBJLoader: polygons become triangle fans, negative indices count back from the end).
 * Before it, one pass over the lines checks what the loader trusts, so that a bad file gets
 * a message with its line number: every face index names a vertex that exists, every
 * vertex has three numbers, and the triangle count is within MAX_MESH_TRIANGLES (counted
 * before the loader allocates anything). Statements the loader does not take (lines,
 * points, free-form curves) are left out with a warning.
 */
import { OBJLoader } from '@loaders.gl/obj';
import { checkTriangleCount, MeshError } from './meshError';
import type { MeshPart } from './meshParts';
import type { MeshFile } from './meshFile';
import { gather, weldVertices } from './weldVertices';

/** Statements kept for the loader; anything else is dropped with a warning. */
const KEPT = new Set(['v', 'vn', 'vt', 'f', 'o', 'g', 's', 'usemtl', 'mtllib']);

export function readObjParts(main: MeshFile, warnings: string[]): MeshPart[] {
  const file = main.name;
  const text = new TextDecoder().decode(main.bytes);
  const { kept, triangles } = scanObj(file, text, warnings);
  checkTriangleCount(file, triangles);
  if (triangles === 0) throw new MeshError(`${file}: no triangles (the file has no faces)`, file);
  let attributes: Record<string, { value: Float32Array } | undefined>;
  try {
    attributes = OBJLoader.parseTextSync!(kept, {}).attributes as typeof attributes;
  } catch (error) {
    throw new MeshError(`${file}: a broken OBJ file: ${(error as Error).message}`, file);
  }
  const soup = attributes.POSITION!.value;
  const soupNormals = attributes.NORMAL?.value ?? null;
  const soupUvs = attributes.TEXCOORD_0?.value ?? null;
  const count = soup.length / 3;
  // One vertex per distinct (position, normal, uv); computed normals are shared by position,
  // so a uv seam does not show as a crease.
  const byPosition = weldVertices(count, [{ data: soup, size: 3 }]);
  const streams = [{ data: soup, size: 3 }];
  if (soupNormals) streams.push({ data: soupNormals, size: 3 });
  if (soupUvs) streams.push({ data: soupUvs, size: 2 });
  const welded = weldVertices(count, streams);
  const uvs = soupUvs ? gather(soupUvs, 2, welded.first) : null;
  if (uvs) for (let i = 1; i < uvs.length; i += 2) uvs[i] = 1 - uvs[i]; // OBJ's v = 0 is the image's bottom
  const sharedNormals = soupNormals ? undefined : sharedByPosition(welded.first, byPosition.remap);
  return [
    {
      label: 'its faces',
      positions: gather(soup, 3, welded.first),
      normals: soupNormals ? gather(soupNormals, 3, welded.first) : null,
      uvs,
      tangents: null,
      indices: welded.remap,
      sharedNormals,
    },
  ];
}

/** For each welded vertex, the first welded vertex at its position. */
function sharedByPosition(first: Uint32Array, positionOf: Uint32Array): Uint32Array {
  const owner = new Int32Array(first.length).fill(-1);
  const shared = new Uint32Array(first.length);
  for (let v = 0; v < first.length; v++) {
    const p = positionOf[first[v]];
    if (owner[p] === -1) owner[p] = v;
    shared[v] = owner[p];
  }
  return shared;
}

/** Checks each line the loader will read and counts the triangles; drops statements it does not take. */
function scanObj(file: string, text: string, warnings: string[]): { kept: string; triangles: number } {
  const lines = text.split(/\r?\n/);
  let vertices = 0;
  let uvs = 0;
  let normals = 0;
  let triangles = 0;
  const dropped = new Map<string, number>();
  const at = (line: number, what: string) => new MeshError(`${file}, line ${line + 1}: ${what}`, file);
  let sawStatement = false;
  for (let n = 0; n < lines.length; n++) {
    const line = lines[n].trim();
    if (line === '' || line[0] === '#' || line === '\0') continue;
    const space = line.search(/\s/);
    const keyword = space === -1 ? line : line.slice(0, space);
    if (!KEPT.has(keyword)) {
      if (!/^[a-z_]+$/.test(keyword)) {
        if (!sawStatement) throw new MeshError(`${file}: not a glTF or OBJ file`, file);
        throw at(n, `"${line.slice(0, 40)}" is not an OBJ statement`);
      }
      dropped.set(keyword, (dropped.get(keyword) ?? 0) + 1);
      lines[n] = '';
      continue;
    }
    sawStatement = true;
    if (keyword === 'v') {
      const values = line.slice(1).trim().split(/\s+/);
      if (values.length < 3 || !values.slice(0, 3).every((x) => Number.isFinite(Number(x))))
        throw at(n, 'a vertex ("v") needs three finite numbers');
      vertices++;
    } else if (keyword === 'vt') uvs++;
    else if (keyword === 'vn') normals++;
    else if (keyword === 'f') {
      const corners = line.slice(1).trim().split(/\s+/);
      if (corners.length < 3) throw at(n, `a face needs at least three corners, this one has ${corners.length}`);
      for (const corner of corners) {
        const [v, vt, vn] = corner.split('/');
        const problem =
          badIndex(v, vertices, 'vertex', 'vertices') ??
          (vt ? badIndex(vt, uvs, 'texture coordinate', 'texture coordinates ("vt")') : null) ??
          (vn ? badIndex(vn, normals, 'normal', 'normals ("vn")') : null);
        if (problem) throw at(n, `the face corner "${corner}" names ${problem}`);
      }
      triangles += corners.length - 2;
    }
  }
  if (dropped.size > 0)
    warnings.push(
      `${file}: left out ${[...dropped].map(([k, c]) => `${c} "${k}" line${c === 1 ? '' : 's'}`).join(', ')} (texgraph reads faces only)`,
    );
  return { kept: dropped.size > 0 ? lines.join('\n') : text, triangles };
}

/** Why a face corner's 1-based (or negative, counting back) index into `defined` items is wrong, or null. */
function badIndex(text: string, defined: number, what: string, plural: string): string | null {
  const index = Number(text);
  const resolved = index < 0 ? defined + index + 1 : index;
  if (Number.isInteger(index) && index !== 0 && resolved >= 1 && resolved <= defined) return null;
  return `${what} ${text}, but ${defined} ${plural} are defined before it`;
}
