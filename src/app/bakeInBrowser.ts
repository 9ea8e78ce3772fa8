/**
 * Baking onto the user's mesh in the browser: the bake of `texgraph bake` (src/bake: each
 * map drawn into the mesh's UV atlas, padded, MikkTSpace tangents when the mesh has none)
 * on the page's WebGL2 device, written as one GLB of the mesh with its maps embedded (the
 * export's set and GLB, src/export). The document's texture transform places the texture
 * as the preview shows it.
 */
import { zlibSync } from 'fflate';
import { bakeMesh } from '../bake/bakeMesh';
import { bakeRenderer } from '../bake/bakeRenderer';
import { BAKE_VERTEX_SHADER, bakeMaterial, COVERAGE_FRAGMENT_SHADER } from '../bake/bakeShaders';
import { BakeError, uvWarnings } from '../bake/uvChecks';
import { encodeMapPng, mapMain, textureSet, type SetFile } from '../export/index';
import type { GraphDocument } from '../graph/types';
import { textureSpaceMatrix } from '../mesh/textureSpace';
import type { SurfaceMesh } from '../mesh/surfaceMesh';
import type { ProgramHandle } from '../render/Device';
import { uniformInputs } from '../render/uniformInputs';
import type { WebGL2Device } from '../render/webgl2/WebGL2Device';

/** What a browser bake made: the GLB, and what is off about the mesh's UVs (sentences). */
export interface BrowserBake {
  readonly glb: SetFile;
  readonly warnings: readonly string[];
}

/** Bakes `doc`'s material onto `mesh` at `size`² into `{name}.glb`; a message saying why not on failure. */
export async function bakeInBrowser(
  device: WebGL2Device,
  doc: GraphDocument,
  mesh: SurfaceMesh,
  options: { readonly size: number; readonly name: string },
): Promise<BrowserBake | string> {
  if (!device.floatTargets) return 'this browser cannot render float images (EXT_color_buffer_float), which maps need';
  if (options.size > device.info.maxRenderbufferSize)
    return `${options.size}x${options.size} is larger than this GPU allows (${device.info.maxRenderbufferSize}); choose a smaller size`;
  const programs: ProgramHandle[] = [];
  const link = (fragment: string, what: string): ProgramHandle => {
    const made = device.createProgram(BAKE_VERTEX_SHADER, fragment);
    if (!made.ok) throw new Error(`the GPU refused the ${what} shader: ${made.error.log.split('\n')[0]}`);
    programs.push(made.program);
    return made.program;
  };
  let renderer: ReturnType<typeof bakeRenderer> | null = null;
  try {
    // the WebAssembly MikkTSpace loads only when someone bakes
    const { generateTangents } = await import('mikktspace');
    const baked = bakeMesh(mesh, generateTangents);
    const warnings = uvWarnings(mesh, options.size);
    renderer = bakeRenderer({
      device,
      mesh: baked,
      textureSpace: textureSpaceMatrix(mesh.bounds, doc.mesh?.transform),
      link: (map) => {
        const material = bakeMaterial(doc, map);
        const error = material.diagnostics.find((d) => d.severity === 'error');
        if (!material.source || error)
          throw new Error(
            `the graph does not compile: ${error?.message ?? 'no output'}; fix the errors shown on the nodes first`,
          );
        return {
          program: link(material.source + mapMain(map), `${map.id} map's`),
          uniforms: uniformInputs(material.uniforms),
        };
      },
      linkCoverage: () => link(COVERAGE_FRAGMENT_SHADER, "bake's coverage"),
      encodePng: (image) => encodeMapPng(image, (raw) => zlibSync(raw, { level: 6 })),
    });
    const files = await textureSet(
      doc,
      { preset: 'gltf', size: options.size, name: options.name, glb: true, glbMesh: baked, maps: [] },
      renderer,
    );
    const glb = files.find((f) => f.file.endsWith('.glb'));
    if (!glb) return 'the bake wrote no GLB';
    return { glb, warnings };
  } catch (e) {
    return e instanceof BakeError || e instanceof Error ? e.message : String(e);
  } finally {
    renderer?.dispose();
    for (const p of programs) device.deleteProgram(p);
  }
}
