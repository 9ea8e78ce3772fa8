/**
 * Material programs through the Mesa device: the compiler's material source (compileMaterial,
 * no main) plus a main() given by the caller (a channel view, an export packing), drawn on
 * the plane or a solid into float tiles (src/export/renderFloats.ts), so 16-bit maps and
 * exact normals read back unrounded.
 */
import { compileMaterial, type MaterialChannel } from '../compiler/material';
import { mapGlslLog } from '../compiler/mapGlslLog';
import type { CompileResult } from '../compiler/types';
import type { Diagnostic } from '../graph/diagnostic';
import type { GraphDocument } from '../graph/types';
import { renderFloats as renderOn, type FloatOptions, type MaterialProgram } from '../export/renderFloats';
import type { SurfaceView } from '../render/surfaceView';
import { uniformInputs } from '../render/uniformInputs';
import { sliceVertexShader, shapeVertexShader } from '../render/vertexShaders';
import { sharedDevice, sharedProgram } from './sharedDevice';
import { describeDiagnostics, TexgraphError } from './TexgraphError';

export type { MaterialProgram };

/**
 * Compiles the graph's material for `channels` and links it with `main` (GLSL defining void
 * main()) for `view`; `bumpByCaller`: the bump is left to the caller (see MaterialOptions).
 */
export function materialProgram(
  doc: GraphDocument,
  view: SurfaceView,
  channels: readonly MaterialChannel[],
  main: string,
  bumpByCaller = false,
): MaterialProgram {
  const material = compileMaterial(doc, { channels, planar: view.shape === 'slice', bumpByCaller });
  const vertex = view.shape === 'slice' ? sliceVertexShader(view.sliceDepth ?? 0) : shapeVertexShader();
  return linkMaterial(material, vertex, main);
}

/** Links a compiled material (compileMaterial) with `vertex` and `main` on the shared device; a TexgraphError naming the nodes when either fails. */
export function linkMaterial(material: CompileResult, vertex: string, main: string): MaterialProgram {
  if (!material.source)
    throw new TexgraphError(
      describeDiagnostics(material.diagnostics) || 'the graph did not compile',
      material.diagnostics,
    );
  const linked = sharedProgram(vertex, `${material.source}${main}`);
  if (!linked.ok) {
    // Driver errors in the graph's lines name their node (main is appended after them).
    const { stage, log } = linked.error;
    const diagnostics: Diagnostic[] =
      stage === 'fragment'
        ? mapGlslLog(log, { nodeLines: material.nodeLines }).map((d) => ({
            ...d,
            message: d.node ? `node ${d.node}: ${d.message}` : d.message,
          }))
        : [];
    if (!diagnostics.some((d) => d.severity === 'error'))
      diagnostics.push({
        severity: 'error',
        code: 'glsl',
        message: `the material program failed to ${stage === 'link' ? 'link' : 'compile'}: ${log.trim() || 'no log'}`,
      });
    throw new TexgraphError(describeDiagnostics(diagnostics), diagnostics);
  }
  return { program: linked.program, uniforms: uniformInputs(material.uniforms) };
}

/**
 * Draws `program` over a width x height image of `view` on the shared Mesa device and returns
 * its RGBA floats, rows top to bottom (src/export/renderFloats.ts; `tileable` on the plane only).
 */
export function renderFloats(
  material: MaterialProgram,
  view: SurfaceView,
  width: number,
  height: number,
  options: FloatOptions = {},
): Float32Array {
  if (options.tileable && view.shape !== 'slice')
    throw new TexgraphError(`tileable needs the plane (got ${view.shape}): only the 2D slice can repeat`);
  return renderOn(sharedDevice(), material, view, width, height, options);
}
