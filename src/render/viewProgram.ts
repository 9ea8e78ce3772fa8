/**
 * What shows a graph in a view, compiled: the fragment stage (the colour, or for a solid
 * whose graph sets material inputs the material with the PBR shading of
 * materialShading.ts), the vertex stage (displacement, solids only) and the program
 * sources. Headless renders (node/compileView) and the Chromium goldens both use it, so
 * the two renderers draw the same programs.
 */
import { compile } from '../compiler/compile';
import { compileMaterial, usesMaterialInputs } from '../compiler/material';
import type { CompileResult, CompileTarget } from '../compiler/types';
import type { GraphDocument } from '../graph/types';
import type { UniformInput } from './Device';
import { litSolidSources } from './litSolid';
import { materialShadingMain, materialViewUniforms } from './materialShading';
import { viewSources, type SurfaceView } from './surfaceView';

export interface ViewProgram {
  readonly fragment: CompileResult;
  readonly vertex?: CompileResult;
  readonly vertexSource: string;
  readonly fragmentSource: string;
  /** Uniforms of the shading beyond viewUniforms (the material view selector); {} for colour programs. */
  readonly shading: Record<string, UniformInput>;
}

const failed = (r: CompileResult) => !r.source || r.diagnostics.some((d) => d.severity === 'error');

/** The program for `doc` in `view`, or the stage whose compile failed (its diagnostics say why). */
export function viewProgram(
  doc: GraphDocument,
  view: SurfaceView,
  target: CompileTarget,
  options: { readonly fixedDepth?: boolean } = {},
): ViewProgram | { readonly failed: CompileResult } {
  const displaced = view.shape !== 'slice' && target.kind === 'output';
  const mesh = view.mesh !== undefined;
  // A solid showing a material (roughness, normal, bump... connected or set) is PBR-shaded.
  const shaded = displaced && usesMaterialInputs(doc);
  const fragment = shaded ? compileMaterial(doc) : compile(doc, { target });
  if (failed(fragment)) return { failed: fragment };
  // A mesh too coarse to displace (meshDisplacement.ts) needs no vertex stage of the graph.
  const moves = displaced && (!mesh || view.mesh.displace === true);
  const vertex = moves ? compile(doc, { target, stage: 'vertex', vertexMain: false }) : undefined;
  if (vertex && failed(vertex)) return { failed: vertex };
  if (shaded) {
    return {
      fragment,
      vertex,
      vertexSource: litSolidSources('', vertex?.source, { mesh }).vertexSource,
      fragmentSource: fragment.source + materialShadingMain(),
      shading: materialViewUniforms('shaded', true),
    };
  }
  const sources = viewSources(view, fragment.source, vertex?.source, options);
  return { fragment, vertex, ...sources, shading: {} };
}
