/**
 * A stand-in for the compiler with the contract's properties: the source depends only on
 * the structure upstream of the target (types, code, wires), parameters become uniforms.
 */
import type { GraphDocument } from '../../../src/graph/types';
import type { CompileOptions, CompileResult, UniformBinding } from '../../../src/compiler/types';
import type { PreviewCompiler } from '../../../src/render/preview/PreviewCompiler';

export class FakeCompiler implements PreviewCompiler {
  readonly calls: string[] = [];
  /** Bindings passed to uniformValues, in order. */
  readonly recomputed: UniformBinding[] = [];

  compile(doc: GraphDocument, options: CompileOptions): CompileResult {
    const target = options.target;
    const node = target && target.kind === 'node' ? target.node : 'out';
    this.calls.push(node);
    const nodes = new Map(doc.nodes.map((n) => [n.id, n]));
    if (!nodes.has(node))
      return {
        source: '',
        uniforms: [],
        nodeLines: [],
        diagnostics: [{ severity: 'error', code: 'unknown-node', message: `no node ${node}`, node }],
      };
    const seen = new Set<string>([node]);
    const stack = [node];
    while (stack.length) {
      const id = stack.pop()!;
      for (const e of doc.edges)
        if (e.to.node === id && !seen.has(e.from.node)) {
          seen.add(e.from.node);
          stack.push(e.from.node);
        }
    }
    const ids = [...seen].sort();
    const lines = ['#version 300 es', 'precision highp float;', 'uniform float tg_time;', 'out vec4 tg_fragColor;'];
    const uniforms: UniformBinding[] = [];
    for (const id of ids) {
      const n = nodes.get(id)!;
      const inputs = doc.edges
        .filter((e) => e.to.node === id)
        .map((e) => `${e.from.node}.${e.from.port}->${e.to.port}`)
        .sort();
      lines.push(`// ${id} ${n.type} ${JSON.stringify(n.settings ?? {})} ${inputs.join(',')} ${n.code ?? ''}`);
      for (const [param, value] of Object.entries(n.params)) {
        const name = `u_${id}_${param}`;
        lines.push(`uniform float ${name};`);
        uniforms.push({ name, type: 'float', path: [], node: id, param, value: typeof value === 'number' ? value : 0 });
      }
    }
    lines.push('void main() { tg_fragColor = vec4(1.0); }');
    return { source: lines.join('\n'), uniforms, nodeLines: [], diagnostics: [], outputType: 'float' };
  }

  /** The output's program without main, as compileMaterial's (a renderer appends main); marked "// material". */
  compileMaterial(doc: GraphDocument): CompileResult {
    const result = this.compile(doc, { target: { kind: 'output' } });
    if (!result.source) return result;
    const lines = result.source.split('\n').filter((l) => !l.startsWith('void main()'));
    return {
      ...result,
      source: [...lines, '// material', 'TgMaterial tg_material() { TgMaterial m; return m; }', ''].join('\n'),
    };
  }

  uniformValues(doc: GraphDocument, result: Pick<CompileResult, 'uniforms'>): readonly UniformBinding[] {
    const nodes = new Map(doc.nodes.map((n) => [n.id, n]));
    this.recomputed.push(...result.uniforms);
    return result.uniforms.map((b) => {
      const v = nodes.get(b.node)?.params[b.param];
      return { ...b, value: typeof v === 'number' ? v : 0 };
    });
  }

  mapGlslLog(log: string, result: CompileResult) {
    const line = result.source.split('\n').find((l) => l.includes('#error'));
    const node = line?.split(' ')[1];
    return [{ severity: 'error' as const, code: 'glsl', message: log, node }];
  }
}
