/**
 * A graph compiled for one view: the fragment stage for the target, plus the vertex stage
 * (displacement) when a solid shows the graph output, linked into one program.
 */
import { compile } from '../compiler/compile';
import { viewProgram } from '../render/viewProgram';
import type { CompileResult, CompileTarget } from '../compiler/types';
import type { GraphDocument } from '../graph/types';
import type { ProgramHandle, UniformInput } from '../render/Device';
import { sampleVertexShader } from '../render/vertexShaders';
import type { SurfaceView } from '../render/surfaceView';
import { uniformInputs } from '../render/uniformInputs';
import { mapGlslLog } from '../compiler/mapGlslLog';
import type { Diagnostic } from '../graph/diagnostic';
import { sharedProgram } from './sharedDevice';
import { describeDiagnostics, TexgraphError } from './TexgraphError';

/** A linked program ready to draw, and what the compiler said about the graph. */
export interface CompiledView {
  readonly program: ProgramHandle;
  readonly fragment: CompileResult;
  /** Parameter uniforms of both stages, by GLSL name. */
  readonly uniforms: Record<string, UniformInput>;
}

function compileOrThrow(doc: GraphDocument, target: CompileTarget, stage: 'fragment' | 'vertex'): CompileResult {
  const result = compile(doc, stage === 'vertex' ? { target, stage, vertexMain: false } : { target });
  if (!result.source || result.diagnostics.some((d) => d.severity === 'error')) {
    throw new TexgraphError(describeDiagnostics(result.diagnostics) || 'the graph did not compile', result.diagnostics);
  }
  return result;
}

/** Compiles and links `doc` for `view` ('sample' for point sampling); throws TexgraphError with node diagnostics on failure. */
export function compileView(
  doc: GraphDocument,
  view: SurfaceView | 'sample',
  target: CompileTarget = { kind: 'output' },
): CompiledView {
  let fragment: CompileResult;
  let vertex: CompileResult | undefined;
  let sources: { readonly vertexSource: string; readonly fragmentSource: string };
  let shading: Record<string, UniformInput> = {};
  if (view === 'sample') {
    fragment = compileOrThrow(doc, target, 'fragment');
    sources = { vertexSource: sampleVertexShader(), fragmentSource: fragment.source };
  } else {
    // Batch renders bake the slice depth in (a faster program; see sliceVertexShader).
    const program = viewProgram(doc, view, target, { fixedDepth: true });
    if ('failed' in program)
      throw new TexgraphError(
        describeDiagnostics(program.failed.diagnostics) || 'the graph did not compile',
        program.failed.diagnostics,
      );
    ({ fragment, vertex, shading } = program);
    sources = program;
  }
  const linked = sharedProgram(sources.vertexSource, sources.fragmentSource);
  if (!linked.ok) {
    const { stage, log } = linked.error;
    const nodeLines = stage === 'fragment' ? fragment.nodeLines : stage === 'vertex' ? (vertex?.nodeLines ?? []) : [];
    const diagnostics: Diagnostic[] = mapGlslLog(log, { nodeLines }).map((d) => ({
      ...d,
      message: d.node ? `node ${d.node}: ${d.message}` : `${stage} shader: ${d.message}`,
    }));
    // Link errors (and some driver failures) carry no line: report the whole log.
    if (!diagnostics.some((d) => d.severity === 'error'))
      diagnostics.push({
        severity: 'error',
        code: 'glsl',
        message: `the ${stage === 'link' ? 'program failed to link' : `${stage} shader failed to compile`}: ${log.trim() || 'no log'}`,
      });
    throw new TexgraphError(describeDiagnostics(diagnostics), diagnostics);
  }
  return {
    program: linked.program,
    fragment,
    uniforms: { ...uniformInputs(vertex?.uniforms ?? []), ...uniformInputs(fragment.uniforms), ...shading },
  };
}
