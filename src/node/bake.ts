/**
 * Baking through the Mesa device: the material drawn into a mesh's UV atlas (src/bake) as a
 * texture set's maps, written as one GLB of the mesh with its maps embedded or as any
 * preset's files. A user's mesh (src/mesh) or a built-in shape, the same way.
 */
import { generateTangents } from 'mikktspace';
import { BAKE_VERTEX_SHADER, bakeMaterial, COVERAGE_FRAGMENT_SHADER } from '../bake/bakeShaders';
import { bakeMesh, type BakeMesh } from '../bake/bakeMesh';
import { shapeSurface } from '../bake/bakeShapes';
import { bakeRenderer } from '../bake/bakeRenderer';
import { BakeError, uvWarnings } from '../bake/uvChecks';
import { mapMain, mapSpec, type MapId, type PresetName } from '../export/index';
import { textureSet } from '../export/textureSet';
import type { GraphDocument } from '../graph/types';
import { MAX_MESH_TRIANGLES, textureSpaceMatrix, triangleCount, type SurfaceMesh } from '../mesh/index';
import type { Shape } from '../render/shapes/shapeMesh';
import { encodeMapPng } from './encodeMapPng';
import type { ExportedFile } from './exportSet';

export type { ExportedFile };
import { linkMaterial } from './renderMaterial';
import { sharedDevice, sharedProgram } from './sharedDevice';
import { TexgraphError } from './TexgraphError';

/** What to bake onto: a user's mesh (its UVs) or a built-in solid (its own UVs, texture space = object space). */
export type BakeTarget = { readonly mesh: SurfaceMesh } | { readonly shape: Exclude<Shape, 'slice'> };

/** How to bake: the atlas's size, the names, what to write. */
export interface BakeOptions {
  /** Width and height of every map. */
  readonly size: number;
  /** The name in file names and in the GLB. */
  readonly name: string;
  /** Write this preset's maps (and its extras) instead of the GLB. */
  readonly preset?: PresetName;
  /** With a preset, also write `{name}.glb`. */
  readonly glb?: boolean;
  /** Texels of padding around every UV island (Infinity: up to the next island); 16 at 2048², scaled with size, when absent. */
  readonly padding?: number;
  /** PNG compression level 0-9. */
  readonly level?: number;
}

/** A bake's files and the warnings about the mesh's UVs. */
export interface BakeResult {
  /** The GLB alone without a preset; the preset's files (and the GLB when asked) with one. */
  readonly files: ExportedFile[];
  /** What is off about the mesh's UVs (outside [0, 1], overlapping), each a sentence. */
  readonly warnings: string[];
}

/** Bakes `doc`'s material onto `target`; a TexgraphError for a graph that does not compile or a mesh that cannot be baked. */
export async function bake(doc: GraphDocument, target: BakeTarget, options: BakeOptions): Promise<BakeResult> {
  const { mesh, warnings, renderer } = prepareBake(doc, target, options);
  let files;
  try {
    files = await textureSet(
      doc,
      {
        preset: options.preset ?? 'gltf',
        size: options.size,
        name: options.name,
        glb: !options.preset || options.glb === true,
        glbMesh: mesh,
        maps: options.preset ? undefined : [],
      },
      renderer,
    );
  } catch (e) {
    throw e instanceof RangeError ? new TexgraphError(e.message) : e;
  } finally {
    renderer.dispose();
  }
  const kept = options.preset ? files : files.filter((f) => f.file.endsWith('.glb'));
  return {
    files: kept.map((f) => ({ ...f, bytes: Buffer.from(f.bytes.buffer, f.bytes.byteOffset, f.bytes.length) })),
    warnings,
  };
}

/** The raw floats of one baked map (RGBA per texel as mapMain writes them, padded, rows top to bottom, the top at glTF's v = 0). */
export function bakeMap(
  doc: GraphDocument,
  target: BakeTarget,
  map: MapId,
  options: Pick<BakeOptions, 'size' | 'padding'>,
): Float32Array {
  const { renderer } = prepareBake(doc, target, { ...options, name: 'map' });
  try {
    return renderer.bakeFloats(mapSpec(map), options.size);
  } finally {
    renderer.dispose();
  }
}

/** The mesh with its tangents, the UV warnings and the texture set's renderer of a bake (dispose() it when done). */
export function prepareBake(doc: GraphDocument, target: BakeTarget, options: BakeOptions) {
  const surface = 'mesh' in target ? target.mesh : shapeSurface(target.shape);
  if (triangleCount(surface) > MAX_MESH_TRIANGLES)
    throw new TexgraphError(
      `${surface.name} has ${triangleCount(surface).toLocaleString('en')} triangles; a bake takes at most ` +
        `${MAX_MESH_TRIANGLES.toLocaleString('en')}: decimate it first (Blender: the Decimate modifier)`,
    );
  let mesh: BakeMesh;
  let warnings: string[];
  try {
    mesh = bakeMesh(surface, generateTangents);
    warnings = uvWarnings(surface, options.size);
  } catch (e) {
    throw e instanceof BakeError ? new TexgraphError(e.message) : e;
  }
  // A mesh in the document's texture space (its transform, when it has one); the built-in
  // shapes in object space, as the preview shows them.
  const textureSpace = 'mesh' in target ? textureSpaceMatrix(surface.bounds, doc.mesh?.transform) : IDENTITY;
  const device = sharedDevice();
  const renderer = bakeRenderer({
    device,
    mesh,
    textureSpace,
    link: (map) => linkMaterial(bakeMaterial(doc, map), BAKE_VERTEX_SHADER, mapMain(map)),
    linkCoverage: () => {
      const linked = sharedProgram(BAKE_VERTEX_SHADER, COVERAGE_FRAGMENT_SHADER);
      if (!linked.ok) throw new Error(`the bake's coverage program failed: ${linked.error.log}`);
      return linked.program;
    },
    encodePng: (image) => encodeMapPng(image, options.level),
    padding: options.padding,
  });
  return { mesh, warnings, renderer };
}

const IDENTITY = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
