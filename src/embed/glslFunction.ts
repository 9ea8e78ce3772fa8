/**
 * A graph as a GLSL function the caller links into its own shader:
 *
 *   vec4 texgraph_NAME(vec3 p);                     // normal +z, uv = p.xy (as sample() does)
 *   vec4 texgraph_NAME(vec3 p, vec3 n, vec2 uv);
 *
 * plus the uniforms it reads. Built from the compiler's fragment shader for the same
 * target, so it computes exactly what a render shows: the shader interface becomes
 * private globals, main() becomes a function returning the colour, and every global name
 * (uniforms, library functions, constants, tg_time) is prefixed with `texgraph_NAME_`
 * (compiler/prefixGlobals.ts), so two graphs and the caller's own code can
 * share one shader without name clashes. Nothing here needs a GL context.
 */
import { compile } from '../compiler/compile';
import { prefixGlobals } from '../compiler/prefixGlobals';
import type { CompileTarget, UniformBinding, UniformType } from '../compiler/types';
import type { Diagnostic } from '../graph/diagnostic';
import type { GraphDocument, PortType } from '../graph/types';

/** Options of glslFunction. */
export interface GlslFunctionOptions {
  /** The function's name after `texgraph_`: letters, digits and single underscores, starting with a letter. */
  readonly name: string;
  /** The graph output (default) or one node's output port. */
  readonly target?: CompileTarget;
  /**
   * The stage of the caller's shader that calls the function: 'fragment' (default) keeps
   * filtered noise (tg_footprint from fwidth); 'vertex' has no derivatives, so the
   * footprint is 0 and filtered nodes evaluate unfiltered.
   */
  readonly stage?: 'fragment' | 'vertex';
}

/** One uniform the function's source declares: a parameter of a node, or the time. */
export interface FunctionUniform {
  /** GLSL name in the function's source (prefixed). */
  readonly name: string;
  readonly type: UniformType;
  /** Current value, converted to the uniform's type (flat arrays for vectors and arrays). */
  readonly value: number | boolean | readonly number[];
  /** The parameter it carries; absent for the time uniform. */
  readonly binding?: UniformBinding;
}

/** A graph as GLSL source to paste into a shader (after its #version and precision lines). */
export interface GlslFunction {
  /** `texgraph_NAME`: the function to call. */
  readonly name: string;
  /** Uniform declarations, helper functions and the two overloads of the function. */
  readonly source: string;
  /** Every uniform the source declares, time included. */
  readonly uniforms: readonly FunctionUniform[];
  /** Name of the float uniform holding the time in seconds. */
  readonly timeUniform: string;
  /** Type of the target's value before it is widened to the returned vec4. */
  readonly outputType?: PortType;
}

/** The function and the compiler's warnings, or the errors that stop it. */
export type GlslFunctionResult =
  | { readonly ok: true; readonly fn: GlslFunction; readonly diagnostics: readonly Diagnostic[] }
  | { readonly ok: false; readonly diagnostics: readonly Diagnostic[] };

const NAME = /^[A-Za-z][A-Za-z0-9]*(_[A-Za-z0-9]+)*$/;

/** The fragment interface as the compiler writes it (assemble.ts), and what each line becomes. */
const INTERFACE: Readonly<Record<string, string | null>> = {
  '#version 300 es': null,
  'precision highp float;': null,
  'precision highp int;': null,
  'out vec4 tg_fragColor;': null,
  'in vec3 tg_position;': 'vec3 tg_position;',
  'in vec3 tg_normal;': 'vec3 tg_normal;',
  'in vec2 tg_uv;': 'vec2 tg_uv;',
};

const VERTEX_FOOTPRINT: Readonly<Record<string, string>> = {
  'float tg_footprint(vec3 p) { return length(fwidth(p)); }': 'float tg_footprint(vec3 p) { return 0.0; }',
  'float tg_footprint(vec2 p) { return length(fwidth(p)); }': 'float tg_footprint(vec2 p) { return 0.0; }',
  'float tg_footprint(float p) { return fwidth(p); }': 'float tg_footprint(float p) { return 0.0; }',
  'vec3 tg_pixel_dx(vec3 p) { return dFdx(p); }': 'vec3 tg_pixel_dx(vec3 p) { return vec3(0.0); }',
  'vec3 tg_pixel_dy(vec3 p) { return dFdy(p); }': 'vec3 tg_pixel_dy(vec3 p) { return vec3(0.0); }',
};

/** Compiles `doc` into a GLSL function named `texgraph_<options.name>`. */
export function glslFunction(doc: GraphDocument, options: GlslFunctionOptions): GlslFunctionResult {
  if (typeof options.name !== 'string' || !NAME.test(options.name)) {
    const message = `function name ${JSON.stringify(options.name)} is not usable: use letters and digits, single underscores between them, starting with a letter (e.g. "marble")`;
    return { ok: false, diagnostics: [{ severity: 'error', code: 'function-name', message }] };
  }
  const compiled = compile(doc, { target: options.target ?? { kind: 'output' } });
  if (!compiled.source || compiled.diagnostics.some((d) => d.severity === 'error'))
    return { ok: false, diagnostics: compiled.diagnostics };
  const name = `texgraph_${options.name}`;
  const prefix = `${name}_`;
  const body = asFunctionBody(compiled.source, options.stage ?? 'fragment');
  if (typeof body !== 'string') return { ok: false, diagnostics: [...compiled.diagnostics, body] };
  const entry = [
    `// ${name}: the texgraph graph${doc.name ? ` "${doc.name.replace(/[^\x20-\x7e]|\*\//g, '?')}"` : ''} as a function of the texture-space point p.`,
    `vec4 ${name}(vec3 p, vec3 n, vec2 uv) {`,
    `    ${prefix}tg_position = p;`,
    `    ${prefix}tg_normal = n;`,
    `    ${prefix}tg_uv = uv;`,
    `    return ${prefix}tg_main();`,
    '}',
    `vec4 ${name}(vec3 p) {`,
    `    return ${name}(p, vec3(0.0, 0.0, 1.0), p.xy);`,
    '}',
  ];
  const source = `${prefixGlobals(body, prefix).trimEnd()}\n${entry.join('\n')}\n`;
  const timeUniform = `${prefix}tg_time`;
  const uniforms: FunctionUniform[] = [
    { name: timeUniform, type: 'float', value: 0 },
    ...compiled.uniforms.map((binding) => ({
      name: prefix + binding.name,
      type: binding.type,
      value: binding.value,
      binding,
    })),
  ];
  const fn: GlslFunction = {
    name,
    source,
    uniforms,
    timeUniform,
    ...(compiled.outputType ? { outputType: compiled.outputType } : {}),
  };
  return { ok: true, fn, diagnostics: compiled.diagnostics };
}

/** The compiler's fragment shader without its interface, with main() as `vec4 tg_main()`. */
function asFunctionBody(source: string, stage: 'fragment' | 'vertex'): string | Diagnostic {
  const out: string[] = [];
  let main = -1;
  let returned = false;
  for (const line of source.split('\n')) {
    if (Object.hasOwn(INTERFACE, line)) {
      const replacement = INTERFACE[line];
      if (replacement !== null) out.push(replacement);
      continue;
    }
    if (stage === 'vertex' && Object.hasOwn(VERTEX_FOOTPRINT, line)) {
      out.push(VERTEX_FOOTPRINT[line]);
      continue;
    }
    if (line === 'void main() {') {
      main = out.length;
      out.push('vec4 tg_main() {');
      continue;
    }
    const write = main >= 0 ? /^(\s*)tg_fragColor = (.*);$/.exec(line) : null;
    if (write) {
      out.push(`${write[1]}return ${write[2]};`);
      returned = true;
      continue;
    }
    out.push(line);
  }
  if (main < 0 || !returned) {
    return {
      severity: 'error',
      code: 'function-shape',
      message:
        'the compiled shader does not have the main() that glslFunction expects (void main() writing tg_fragColor); this is a texgraph bug: please report it with the graph',
    };
  }
  return out.join('\n');
}
