/**
 * What the previews need from the compiler, as an interface so the scheduler can be
 * tested with a stand-in and wired to the real compiler in defaultPreviewCompiler.ts.
 */
import type { GraphDocument } from '../../graph/types';
import type { CompileOptions, CompileResult, Diagnostic, UniformBinding } from '../../compiler/types';

/** The compiler functions previews call. */
export interface PreviewCompiler {
  /** compile(doc, options) from the compiler contract. */
  compile(doc: GraphDocument, options: CompileOptions): CompileResult;
  /** compileMaterial(doc) (compiler/material.ts): the output as a material, for the PBR shading and the channel views. */
  compileMaterial(doc: GraphDocument): CompileResult;
  /** The bindings of `result` with their values taken from `doc` (same structure), without recompiling. */
  uniformValues(doc: GraphDocument, result: Pick<CompileResult, 'uniforms'>): readonly UniformBinding[];
  /** A driver's GLSL info log as diagnostics on the nodes whose lines it names. */
  mapGlslLog(log: string, result: CompileResult): readonly Diagnostic[];
}
