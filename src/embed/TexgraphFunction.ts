/**
 * A graph as a GLSL function for the caller's own shader (glslFunction.ts), with live
 * uniform values: setParameter and setTime change `uniforms` in place, so a three.js
 * ShaderMaterial given that object (or a raw program updated with upload()) follows
 * every frame without recompiling.
 */
import type { UniformType } from '../compiler/types';
import type { Diagnostic } from '../graph/diagnostic';
import type { GraphDocument, ParamValue, PortType } from '../graph/types';
import { GraphParameters, type ParameterScope, type SetParameterResult } from './GraphParameters';
import { glslFunction as buildGlslFunction, type FunctionUniform, type GlslFunctionOptions } from './glslFunction';
import type { UniformInput } from '../render/Device';
import { uploadToHostProgram } from '../render/webgl2/GuestContext';
import type { UniformData } from './uploadUniform';

/** A uniform's live value holder, shaped as three.js expects (`{ value }`). */
export interface UniformSlot {
  value: UniformData;
}

/** The function, or the diagnostics that stop it (each naming its node, port or JSON path). */
export type TexgraphFunctionResult =
  | { readonly ok: true; readonly fn: TexgraphFunction; readonly diagnostics: readonly Diagnostic[] }
  | { readonly ok: false; readonly diagnostics: readonly Diagnostic[] };

/** A compiled graph as GLSL to link into your own shader, with parameters and time you set each frame. */
export class TexgraphFunction {
  /** `texgraph_NAME`, the function to call: `vec4 texgraph_NAME(vec3 p)` or `(vec3 p, vec3 n, vec2 uv)`. */
  readonly name: string;
  /** GLSL ES 3.00 to paste after your shader's #version and precision lines, before your main(). */
  readonly source: string;
  /** The target's value type before it is widened to vec4 (float outputs come back grey: vec4(v, v, v, 1)). */
  readonly outputType: PortType | undefined;
  /** Every uniform the source declares by GLSL name, with its current value (pass it as ShaderMaterial uniforms). */
  readonly uniforms: Readonly<Record<string, UniformSlot>>;
  /** GLSL type of every uniform in `uniforms`. */
  readonly uniformTypes: Readonly<Record<string, UniformType>>;
  /** Name of the float uniform holding the time in seconds. */
  readonly timeUniform: string;
  private readonly params: GraphParameters;
  private readonly names: readonly string[];
  private readonly locations = new WeakMap<WebGLProgram, Map<string, WebGLUniformLocation | null>>();

  private constructor(
    doc: GraphDocument,
    uniforms: readonly FunctionUniform[],
    name: string,
    source: string,
    timeUniform: string,
    outputType: PortType | undefined,
  ) {
    this.name = name;
    this.source = source;
    this.outputType = outputType;
    this.timeUniform = timeUniform;
    const slots: Record<string, UniformSlot> = {};
    const types: Record<string, UniformType> = {};
    for (const u of uniforms) {
      slots[u.name] = { value: u.value };
      types[u.name] = u.type;
    }
    this.uniforms = slots;
    this.uniformTypes = types;
    this.names = uniforms.map((u) => u.name);
    this.params = new GraphParameters(
      doc,
      uniforms.flatMap((u) => (u.binding ? [u.binding] : [])),
    );
  }

  /** Compiles `graph` (see GlslFunctionOptions for the name, target and stage). */
  static create(graph: GraphDocument, options: GlslFunctionOptions): TexgraphFunctionResult {
    const built = buildGlslFunction(graph, options);
    if (!built.ok) return built;
    const { fn } = built;
    return {
      ok: true,
      fn: new TexgraphFunction(graph, fn.uniforms, fn.name, fn.source, fn.timeUniform, fn.outputType),
      diagnostics: built.diagnostics,
    };
  }

  /** The document with every parameter set so far. */
  get graph(): GraphDocument {
    return this.params.doc;
  }

  /** Sets a node's parameter; the uniforms it feeds change in `uniforms` (no recompile). */
  setParameter(node: string, param: string, value: ParamValue, scope?: ParameterScope): SetParameterResult {
    const result = this.params.set(node, param, value, scope);
    if (result.ok) {
      const prefix = `${this.name}_`;
      for (const b of result.uniforms) {
        const slot = this.uniforms[prefix + b.name];
        if (slot) slot.value = b.value;
      }
    }
    return result;
  }

  /** Sets the time in seconds (tg_time of animated nodes). */
  setTime(seconds: number): void {
    (this.uniforms[this.timeUniform] as UniformSlot).value = Number.isFinite(seconds) ? seconds : 0;
  }

  /**
   * Uploads every uniform's current value to `program`, a program you linked from a
   * shader that includes `source`. Leaves the current program as it was.
   */
  upload(gl: WebGL2RenderingContext, program: WebGLProgram): void {
    let locations = this.locations.get(program);
    if (!locations) {
      locations = new Map();
      this.locations.set(program, locations);
    }
    const uniforms: Record<string, UniformInput> = {};
    for (const name of this.names)
      uniforms[name] = { type: this.uniformTypes[name], value: (this.uniforms[name] as UniformSlot).value };
    // Uniforms the caller's compiler optimised away have no location, and are skipped.
    uploadToHostProgram(gl, program, locations, uniforms);
  }
}

/** Options of glslFunction: the name after `texgraph_`, the target, and the caller's shader stage. */
export type { GlslFunctionOptions };

/**
 * Compiles `graph` into `vec4 texgraph_NAME(vec3 p)` (and a `(p, n, uv)` overload) plus
 * its uniforms, for your own shader; see TexgraphFunction.
 */
export function glslFunction(graph: GraphDocument, options: GlslFunctionOptions): TexgraphFunctionResult {
  return TexgraphFunction.create(graph, options);
}
