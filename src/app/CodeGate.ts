/**
 * Holds back GLSL code that came from someone else (a share link, a file, a paste) until
 * the user agrees to run it. The previews and the main preview compile through `compiler`:
 * while the gate holds, a target whose program would contain a code node's function gets
 * no program at all (an error "code not run" instead), so nothing of that code reaches the
 * GPU driver; targets without code nodes compile as usual. Compiling is pure (no GPU), so
 * knowing what a program would contain costs no GPU work.
 */
import type { CompileOptions, CompileResult, Diagnostic } from '../compiler/types';
import type { PreviewCompiler } from '../render/preview/PreviewCompiler';
import { defaultPreviewCompiler } from '../render/preview/defaultPreviewCompiler';

/** The diagnostic code of a target held back by the gate. */
export const CODE_NOT_RUN = 'code-not-run';

/** The code gate of one app. */
export class CodeGate {
  private held = false;
  /** Targets refused while holding (tests and the debug overlay read it). */
  refused = 0;
  /** The compiler functions to give the previews. */
  readonly compiler: PreviewCompiler;

  constructor(private readonly base: PreviewCompiler = defaultPreviewCompiler) {
    this.compiler = {
      compile: (doc, options) => this.gate(base.compile(doc, options), options),
      compileMaterial: (doc) => this.gate(base.compileMaterial(doc), { target: { kind: 'output' } }),
      uniformValues: base.uniformValues,
      mapGlslLog: base.mapGlslLog,
    };
  }

  /** Whether code nodes are held back now. */
  get holding(): boolean {
    return this.held;
  }

  /** Holds code nodes back from now on (before the untrusted document reaches the previews). */
  hold(): void {
    this.held = true;
  }

  /** Lets code run (the user chose Run code, or the document is the user's own). */
  release(): void {
    this.held = false;
  }

  /** The result, or in its place errors on the code nodes it runs while they are held back. */
  private gate(result: CompileResult, options: CompileOptions): CompileResult {
    if (!this.held) return result;
    const code = result.nodeLines.filter((r) => r.kind === 'code');
    if (code.length === 0) return result;
    this.refused++;
    const diagnostics: Diagnostic[] = [];
    const seen = new Set<string>();
    for (const r of code) {
      const key = `${r.path.join('/')}|${r.node}`;
      if (seen.has(key)) continue;
      seen.add(key);
      diagnostics.push({
        severity: 'error',
        code: CODE_NOT_RUN,
        node: r.node,
        path: r.path,
        message: `code not run: code node "${r.node}" came with the graph and its GLSL has not run; choose Run code in the notice above the graph to run it`,
      });
    }
    const target = options.target;
    if (target?.kind === 'node' && !seen.has(`${(target.path ?? []).join('/')}|${target.node}`)) {
      diagnostics.push({
        severity: 'error',
        code: CODE_NOT_RUN,
        node: target.node,
        path: target.path ?? [],
        message: `code not run: this preview needs code node "${code[0].node}", whose GLSL has not run yet (Run code in the notice runs it)`,
      });
    }
    return { source: '', uniforms: [], nodeLines: [], diagnostics };
  }
}
