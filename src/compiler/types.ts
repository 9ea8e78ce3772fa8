/**
 * The compiler contract (docs/architecture.md): graph -> one GLSL ES 3.00 fragment shader.
 *
 * The emitted fragment shader's interface, shared by every renderer (WebGL2, Mesa):
 *   in vec3 tg_position;   // texture-space position (solid textures: a function of 3D position)
 *   in vec3 tg_normal;     // unit surface normal
 *   in vec2 tg_uv;         // surface parameterisation in [0, 1]^2
 *   uniform float tg_time; // seconds; a parameter, never wall-clock inside the shader
 *   out vec4 tg_fragColor;
 * Library functions may read these and call `tg_footprint(p)` (the pixel footprint of
 * p, from fwidth in the fragment stage) and `tg_pixel_dx(p)` / `tg_pixel_dy(p)` (how p
 * changes to the next pixel in x and y, from dFdx / dFdy), which the prelude defines.
 * Code nodes may call these but not name the interface or any generated name: they get values
 * through their parameters (codeNames.ts). A library input with InputSpec.implicit reads
 * tg_position / tg_uv / tg_normal while unconnected, instead of a uniform.
 */
import type { ParamValue, PortType } from '../graph/types';
import type { Diagnostic } from '../graph/diagnostic';

/** What to compile: the graph output, or one output port of one node (per-node previews). */
export type CompileTarget =
  | { readonly kind: 'output' }
  | {
      readonly kind: 'node';
      /** Node id in the innermost graph of `path`. */
      readonly node: string;
      /** Output port; the node's first output when absent. */
      readonly port?: string;
      /** Group instance node ids from the root down to the graph holding `node`; [] or absent for the root. */
      readonly path?: readonly string[];
    };

/** Which shader stage to emit. */
export type CompileStage = 'fragment' | 'vertex';

export interface CompileOptions {
  readonly target?: CompileTarget;
  /**
   * 'fragment' (default): the fragment shader. 'vertex': a vertex shader whose
   * `float tg_displacement()` evaluates the graph's displacement (target 'output') or the
   * target port converted to float; see assemble.ts for how a renderer uses it.
   */
  readonly stage?: CompileStage;
  /** Vertex stage only: false leaves out the attributes, the matrix and main() so a renderer can append its own. */
  readonly vertexMain?: boolean;
}

/** GLSL types a uniform can have. */
export type UniformType = 'float' | 'vec2' | 'vec3' | 'vec4' | 'int' | 'bool' | 'float[16]' | 'vec4[16]';

/** One uniform of the emitted program and the parameter it carries. */
export interface UniformBinding {
  /** GLSL name, generated (u_n3_scale); never a user string. */
  readonly name: string;
  readonly type: UniformType;
  /** Group instance path and node id the parameter belongs to ([] for root nodes). */
  readonly path: readonly string[];
  readonly node: string;
  /** Parameter (input port) name on that node. For ramps, the ramp parameter's name. */
  readonly param: string;
  /**
   * Set when the uniform belongs to a node inside this group definition: such uniforms are
   * shared by every instance of the definition, `node` is the node id inside the definition
   * and `path` the first instance path that uses it.
   */
  readonly group?: string;
  /** Current value, already converted to the uniform's type (flattened numbers for vectors/arrays). */
  readonly value: number | boolean | readonly number[];
}

/** Lines [start, end] (1-based, inclusive) of the source that belong to one node. */
export interface NodeLineRange {
  readonly path: readonly string[];
  readonly node: string;
  /** 'code' is a code node's own function text: source line `start` is line `codeLine` of its code. */
  readonly kind: 'code' | 'call' | 'library' | 'group';
  readonly start: number;
  readonly end: number;
  readonly codeLine?: number;
  /** For 'code': the generated name of each function the code defines -> the name the user wrote. */
  readonly names?: Readonly<Record<string, string>>;
}

export type { Diagnostic, DiagnosticSeverity } from '../graph/diagnostic';

export interface CompileResult {
  /** A complete `#version 300 es` fragment shader; empty when diagnostics hold errors. */
  readonly source: string;
  readonly uniforms: readonly UniformBinding[];
  readonly nodeLines: readonly NodeLineRange[];
  readonly diagnostics: readonly Diagnostic[];
  /** Type of the value written to tg_fragColor before conversion to vec4. */
  readonly outputType?: PortType;
}

export type { ParamValue };
