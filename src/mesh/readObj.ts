/**
 * Wavefront OBJ to one mesh part. Hand-written rather than through @loaders.gl/obj (vis.gl's
 * port of three.js's OBJLoader), the one maintained OBJ loader on npm: that loader builds
 * a triangle soup in plain JS arrays, which took 1.3 GB and tens of seconds for a
 * 1,000,000-triangle file here (README, "Your own mesh"), and it reads the file without
 * checking it. This reads the format the way it is specified (Paul Bourke's OBJ
 * specification): v, vt, vn and f, polygons as triangle fans, 1-based and negative
 * (counting back) indices; each face corner's (v, vt, vn) triple becomes one vertex, so the
 * result is indexed from the start. Every problem gets its line number; the triangle count
 * is checked against MAX_MESH_TRIANGLES before any vertex is stored. Statements for what
 * texgraph does not draw (lines, points, free-form curves, materials) are left out, with a
 * warning for geometry.
 */
import { checkTriangleCount, MeshError } from './meshError';
import type { MeshFile } from './meshFile';
import type { MeshPart } from './meshParts';
import { weldVertices } from './weldVertices';
import { decodeUtf8 } from './utf8';

/** Statements that carry nothing texgraph draws: skipped without a word. */
const IGNORED = new Set(['o', 'g', 's', 'usemtl', 'mtllib']);

/** A Float32Array that grows as values are pushed. */
class Floats {
  data = new Float32Array(1024);
  length = 0;
  push(value: number): void {
    if (this.length === this.data.length) {
      const bigger = new Float32Array(this.data.length * 2);
      bigger.set(this.data);
      this.data = bigger;
    }
    this.data[this.length++] = value;
  }
}

export function readObjParts(main: MeshFile, warnings: string[]): MeshPart[] {
  const file = main.name;
  const lines = decodeUtf8(main.bytes).split('\n');
  const at = (line: number, what: string) => new MeshError(`${file}, line ${line + 1}: ${what}`, file);
  checkTriangleCount(file, countTriangles(lines));
  const v = new Floats();
  const vt = new Floats();
  const vn = new Floats();
  // Three words per face corner (v, vt, vn; vt and vn 0 when absent), three corners per triangle.
  let corners = new Uint32Array(1024 * 3);
  let cornerCount = 0;
  let allUvs = true;
  let allNormals = true;
  const dropped = new Map<string, number>();
  let sawStatement = false;
  const fan: number[] = [];
  for (let n = 0; n < lines.length; n++) {
    const line = lines[n].trim();
    if (line === '' || line[0] === '#' || line === '\0') continue;
    const words = line.split(/\s+/);
    const keyword = words[0];
    if (keyword === 'v' || keyword === 'vt' || keyword === 'vn') {
      const size = keyword === 'vt' ? 2 : 3;
      const target = keyword === 'v' ? v : keyword === 'vt' ? vt : vn;
      for (let c = 1; c <= size; c++) {
        // A vt may have one coordinate only (v defaults to 0).
        const text = words[c] ?? (keyword === 'vt' && c === 2 ? '0' : undefined);
        const value = Number(text);
        if (text === undefined || text === '' || !Number.isFinite(value))
          throw at(
            n,
            `a ${KEYWORD_NAMES[keyword]} ("${keyword}") needs ${size === 2 ? 'two' : 'three'} finite numbers`,
          );
        target.push(value);
      }
    } else if (keyword === 'f') {
      if (words.length < 4) throw at(n, `a face needs at least three corners, this one has ${words.length - 1}`);
      fan.length = 0;
      for (let k = 1; k < words.length; k++) {
        const [vi, ti, ni] = words[k].split('/');
        const position = resolve(vi, v.length / 3);
        const uv = ti ? resolve(ti, vt.length / 2) : 0;
        const normal = ni ? resolve(ni, vn.length / 3) : 0;
        const problem =
          position < 0
            ? `vertex ${vi}, but ${v.length / 3} vertices are defined before it`
            : uv < 0
              ? `texture coordinate ${ti}, but ${vt.length / 2} texture coordinates ("vt") are defined before it`
              : normal < 0
                ? `normal ${ni}, but ${vn.length / 3} normals ("vn") are defined before it`
                : null;
        if (problem) throw at(n, `the face corner "${words[k]}" names ${problem}`);
        if (!uv) allUvs = false;
        if (!normal) allNormals = false;
        fan.push(position, uv, normal);
      }
      for (let k = 1; k + 1 < fan.length / 3; k++) {
        if ((cornerCount + 3) * 3 > corners.length) {
          const bigger = new Uint32Array(corners.length * 2);
          bigger.set(corners);
          corners = bigger;
        }
        for (const corner of [0, k, k + 1]) {
          const o = cornerCount++ * 3;
          corners[o] = fan[corner * 3];
          corners[o + 1] = fan[corner * 3 + 1];
          corners[o + 2] = fan[corner * 3 + 2];
        }
      }
    } else if (IGNORED.has(keyword)) {
      // Names, smoothing groups and materials: nothing to draw.
    } else if (/^[a-z_]+$/.test(keyword) && sawStatement) {
      dropped.set(keyword, (dropped.get(keyword) ?? 0) + 1);
      continue;
    } else if (!sawStatement) throw new MeshError(`${file}: not a glTF or OBJ file`, file);
    else throw at(n, `"${line.slice(0, 40)}" is not an OBJ statement`);
    sawStatement = true;
  }
  if (dropped.size > 0)
    warnings.push(
      `${file}: left out ${[...dropped].map(([k, c]) => `${c} "${k}" line${c === 1 ? '' : 's'}`).join(', ')} (texgraph reads faces only)`,
    );
  if (cornerCount === 0) throw new MeshError(`${file}: no triangles (the file has no faces)`, file);
  return [
    objPart(v.data, vt.data, vn.data, corners.subarray(0, cornerCount * 3), {
      uvs: allUvs,
      normals: allNormals,
    }),
  ];
}

const KEYWORD_NAMES: Record<string, string> = { v: 'vertex', vt: 'texture coordinate', vn: 'normal' };

/** A 1-based or negative (from the end) OBJ index, as 1-based; -1 when it names nothing defined. */
function resolve(text: string, defined: number): number {
  const index = Number(text);
  const resolved = index < 0 ? defined + index + 1 : index;
  return Number.isInteger(index) && index !== 0 && resolved >= 1 && resolved <= defined ? resolved : -1;
}

/** Triangles the faces will make (polygons as fans), counted before anything is stored. */
function countTriangles(lines: readonly string[]): number {
  let triangles = 0;
  for (const raw of lines) {
    const line = raw.trimStart();
    if (line[0] !== 'f' || !/^f\s/.test(line)) continue;
    triangles += Math.max(0, line.trim().split(/\s+/).length - 3);
  }
  return triangles;
}

/**
 * One vertex per distinct (v, vt, vn) corner. Uvs and normals only when every corner has
 * them (a face without them among faces with them would get made-up ones); computed
 * normals are shared by corners with the same v, so a uv seam shows no crease.
 */
function objPart(
  v: Float32Array,
  vt: Float32Array,
  vn: Float32Array,
  corners: Uint32Array,
  has: { readonly uvs: boolean; readonly normals: boolean },
): MeshPart {
  const count = corners.length / 3;
  const welded = weldVertices(count, [{ data: corners, size: 3 }]);
  const vertices = welded.first.length;
  const positions = new Float32Array(vertices * 3);
  const uvs = has.uvs ? new Float32Array(vertices * 2) : null;
  const normals = has.normals ? new Float32Array(vertices * 3) : null;
  const owner = new Int32Array(v.length / 3).fill(-1);
  const sharedNormals = has.normals ? undefined : new Uint32Array(vertices);
  for (let w = 0; w < vertices; w++) {
    const c = welded.first[w] * 3;
    const p = corners[c] - 1;
    for (let k = 0; k < 3; k++) positions[w * 3 + k] = v[p * 3 + k];
    if (uvs) {
      const t = corners[c + 1] - 1;
      uvs[w * 2] = vt[t * 2];
      uvs[w * 2 + 1] = 1 - vt[t * 2 + 1]; // OBJ's v = 0 is the image's bottom, glTF's its top
    }
    if (normals) {
      const q = corners[c + 2] - 1;
      for (let k = 0; k < 3; k++) normals[w * 3 + k] = vn[q * 3 + k];
    }
    if (sharedNormals) {
      if (owner[p] === -1) owner[p] = w;
      sharedNormals[w] = owner[p];
    }
  }
  return { label: 'its faces', positions, normals, uvs, tangents: null, indices: welded.remap, sharedNormals };
}
