/**
 * The node library as data. A definition says which shaders/ function a node calls and
 * adds what the GLSL cannot say (defaults, ranges, widgets, keywords). The ports
 * themselves come from the function's signature: `in` parameters are inputs, `out`
 * parameters are outputs, and a non-void return value is the output `out`.
 */
import type { ParamValue } from '../graph/types';

/** Palette categories, in palette order. */
export type NodeCategory =
  'input' | 'math' | 'vector' | 'coord' | 'noise' | 'fractal' | 'pattern' | 'color' | 'code' | 'group' | 'output';

/** How an unconnected input or a parameter is edited. */
export type Widget = 'slider' | 'number' | 'vector' | 'color' | 'toggle' | 'seed' | 'ramp' | 'enum';

/** Metadata for one `in` parameter of the node's function. */
export interface InputSpec {
  /** Value used when unconnected and not set on the instance. */
  readonly default?: ParamValue;
  /** Hard limits (values are clamped to them). */
  readonly min?: number;
  readonly max?: number;
  /** The slider's range when it differs from the hard limits. */
  readonly softMin?: number;
  readonly softMax?: number;
  readonly step?: number;
  readonly widget?: Widget;
  /** For widget 'enum': the choices, stored as the int the GLSL receives. */
  readonly options?: readonly { readonly value: number; readonly label: string }[];
  /** A parameter only: shown as a widget, never connectable (int/bool/array args always are). */
  readonly paramOnly?: boolean;
  /**
   * What the input reads while unconnected, instead of a uniform (as in Blender, a texture
   * dropped on the canvas renders at once): the texture position, uv or normal
   * (tg_position / tg_uv / tg_normal), converted to the input's type by the conversion
   * table. Such an input has no uniform while unconnected, so its `default` is unused.
   */
  readonly implicit?: 'position' | 'uv' | 'normal';
  readonly description?: string;
}

/**
 * A structural setting: choosing an option changes the emitted GLSL (so it is not a
 * uniform). Each option binds identifiers in the node's function text to library
 * function names, e.g. a fractal sum's `basis_noise` -> `perlin3`. The compiler emits
 * one specialised copy of the function per option used, named `<fn>_<option value>`.
 */
export interface SettingSpec {
  readonly name: string;
  readonly label: string;
  readonly default: string;
  readonly options: readonly {
    readonly value: string;
    readonly label: string;
    readonly bind: Readonly<Record<string, string>>;
  }[];
}

/**
 * A library node definition. `shader` is a path under shaders/ without the extension,
 * the node type itself (`math/floor` is shaders/math/floor.glsl); the file defines one
 * function, usually named like the file, but `round_down` there since `floor` is a GLSL
 * built-in (shaderFunction.ts maps files and function names). The token `genType` in that function's signature and body stands for
 * float/vec2/vec3/vec4, resolved per instance to the widest connected genType input
 * (float when none is connected); the compiler emits one overload per type used.
 *
 * Colour ramps: a function parameter group `<name>_colors` (vec4[16]),
 * `<name>_positions` (float[16]), `<name>_count` (int) and `<name>_mode` (int) is
 * one parameter `<name>` holding a RampValue, with widget 'ramp'.
 */
export interface NodeDefinition {
  /** "category/name", e.g. "noise/perlin3". */
  readonly type: string;
  /** Title shown on the node and in the palette. */
  readonly title: string;
  readonly category: NodeCategory;
  /** One or two sentences: what it computes and its output range. */
  readonly description: string;
  /** Extra words the palette search matches (synonyms, technique names). */
  readonly keywords: readonly string[];
  /** A paper, book or project this node follows, when it follows one. */
  readonly reference?: string;
  /** shaders/ path of the function this node calls. */
  readonly shader: string;
  /** Metadata for the function's inputs, by parameter name. */
  readonly inputs?: Readonly<Record<string, InputSpec>>;
  readonly settings?: readonly SettingSpec[];
  /**
   * The range of the output where it is not [0, 1]: [-1, 1] for noise, whose negative half
   * a plain picture clips to black. Node previews show it mapped from this range to
   * black..white. A function of the node's settings where the choice decides (a sum over a
   * cellular basis is in [0, 1] already: undefined).
   */
  readonly previewRange?:
    readonly [number, number] | ((settings: Readonly<Record<string, string>>) => readonly [number, number] | undefined);
}
