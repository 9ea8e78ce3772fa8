/**
 * A bake as a texture set's renderer (export/textureSet.ts's SetRenderer): each map drawn
 * into the mesh's UV atlas (bakeDraw.ts) instead of over the plane, then padded from the
 * coverage mask (the texels beyond the padding get the mean), so the set's packing, file names, MaterialX document and GLB are the
 * export's. The mesh goes to the device once and the coverage is drawn once per size.
 */
import { encodeMap, type MapSpec } from '../export/maps';
import type { FloatDevice, MaterialProgram } from '../export/renderFloats';
import type { SetRenderer } from '../export/textureSet';
import type { MeshHandle, ProgramHandle } from '../render/Device';
import { bakeCoverage, bakeFloats, bakeGeometryUniforms, type BakeGeometry } from './bakeDraw';
import type { BakeMesh } from './bakeMesh';
import { applyPadding, defaultPadding, paddingPlan, paddingSources, type PaddingPlan } from './padding';

export interface BakeRendererOptions {
  readonly device: FloatDevice;
  readonly mesh: BakeMesh;
  /** Column-major object-to-texture-space mat4 (mesh/textureSpace.ts's textureSpaceMatrix). */
  readonly textureSpace: ArrayLike<number>;
  /** The bake program of a map: BAKE_VERTEX_SHADER with bakeMaterial(doc, map)'s fragment source; throws the caller's error when it fails. */
  readonly link: (map: MapSpec) => MaterialProgram;
  /** BAKE_VERTEX_SHADER with COVERAGE_FRAGMENT_SHADER. */
  readonly linkCoverage: () => ProgramHandle;
  readonly encodePng: SetRenderer['encodePng'];
  /** Texels of padding around every island; Infinity fills up to the next island; defaultPadding(size) when absent. */
  readonly padding?: number;
  /** tg_time in seconds. */
  readonly time?: number;
}

/** A bake's set renderer, one map's padded floats, and dispose() to free the mesh on the device. */
export interface BakeRenderer extends SetRenderer {
  /** The raw RGBA floats of `map` (as mapMain writes them), padded, size x size, rows top to bottom. */
  bakeFloats(map: MapSpec, size: number): Float32Array;
  dispose(): void;
}

/**
 * The renderer. Each map is its own pass here (the export's one-draw renderSetMaps, with the
 * exact bump a UV atlas needs, is the faster way still to take), encoded as the export encodes.
 */
export function bakeRenderer(options: BakeRendererOptions): BakeRenderer {
  const { device } = options;
  let handle: MeshHandle | null = null;
  const geometry = (): BakeGeometry => {
    const { positions, normals, uvs, tangents, indices } = options.mesh;
    handle ??= device.createMesh({ positions, normals, uvs, tangents, indices });
    return { mesh: handle, uniforms: bakeGeometryUniforms(options.textureSpace) };
  };
  const plans = new Map<number, PaddingPlan>();
  const padding = (size: number) => {
    let hit = plans.get(size);
    if (!hit) {
      const covered = bakeCoverage(device, options.linkCoverage(), geometry(), size);
      hit = paddingPlan(paddingSources(covered, size, size, options.padding ?? defaultPadding(size)));
      plans.set(size, hit);
    }
    return hit;
  };
  const baked = (map: MapSpec, size: number) => {
    const floats = bakeFloats(device, options.link(map), geometry(), size, options.time ?? 0);
    applyPadding(floats, padding(size));
    return floats;
  };
  return {
    bakeFloats: baked,
    renderMaps(maps, size, tileable) {
      if (tileable) throw new RangeError('a bake cannot be tileable: its maps follow the mesh, not a repeating plane');
      return new Map(maps.map((map) => [map.id, encodeMap(map, baked(map, size), size, size)]));
    },
    encodePng: options.encodePng,
    dispose() {
      if (handle) device.deleteMesh(handle);
      handle = null;
    },
  };
}
