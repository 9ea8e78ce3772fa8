/**
 * The texgraph document model (format "texgraph/1").
 *
 * A document is plain, immutable data: every change goes through a transaction
 * (see transaction.ts) that returns a new document and its inverse. Nothing here
 * touches the DOM, GL or Node built-ins.
 */

/** The current file format tag. */
export const FORMAT = 'texgraph/1' as const;

/** Types a port can carry. float and vecN convert into each other (see conversions.ts); int and bool only partly. */
export type PortType = 'float' | 'vec2' | 'vec3' | 'vec4' | 'int' | 'bool';

/** A colour-ramp stop: position in [0, 1] and a linear RGBA colour. */
export interface RampStop {
  readonly pos: number;
  readonly color: readonly [number, number, number, number];
}

/** Interpolation between colour-ramp stops. */
export type RampInterpolation = 'linear' | 'constant' | 'smooth';

/** A colour ramp (transfer function) value. */
export interface RampValue {
  readonly interpolation: RampInterpolation;
  readonly stops: readonly RampStop[];
}

/**
 * The value of an unconnected input or of a parameter. Numbers for float/int,
 * arrays for vectors and colours, booleans for bool, a RampValue for a colour ramp,
 * a string for an enum choice.
 */
export type ParamValue = number | boolean | string | readonly number[] | RampValue;

/** A node instance in a graph (the root graph or a group definition). */
export interface NodeInstance {
  /** Unique within its graph. Matches ID_PATTERN. Never spliced into GLSL. */
  readonly id: string;
  /** Library type ("noise/perlin3"), "code" for a code node, "group" for a group instance. */
  readonly type: string;
  /** User label; shown instead of the definition title when set. Never spliced into GLSL. */
  readonly label?: string;
  /** Display colour "#rrggbb"; the category colour when absent. */
  readonly color?: string;
  /** Canvas position of the node's top-left corner, in graph units. */
  readonly position: readonly [number, number];
  /** Values of unconnected inputs and of parameters, by port/parameter name. Missing ones take the definition default. */
  readonly params: Readonly<Record<string, ParamValue>>;
  /** Structural settings (e.g. the basis noise of a fractal sum): changing one changes the shader source. */
  readonly settings?: Readonly<Record<string, string>>;
  /** GLSL source of a code node: one or more function definitions, the last one is the entry point. */
  readonly code?: string;
  /** Group definition id, for type "group". */
  readonly group?: string;
  /**
   * Per-node preview mode chosen in the editor; 'slice' when absent. 'raw' is the slice
   * with a signed output's values as they are (clipped at 0), not mapped from [-1, 1].
   */
  readonly preview?: 'slice' | 'raw' | 'sphere' | 'plot' | 'off';
}

/** One end of an edge: a node and one of its ports. */
export interface PortRef {
  readonly node: string;
  readonly port: string;
}

/** A wire from an output port to an input port. An input has at most one incoming edge. */
export interface Edge {
  readonly id: string;
  readonly from: PortRef;
  readonly to: PortRef;
}

/** A port of a group's interface. */
export interface InterfacePort {
  /** Port name shown on the group node; unique within its side of the interface. */
  readonly name: string;
  readonly type: PortType;
  /** Default for an unconnected group input. */
  readonly default?: ParamValue;
}

/**
 * A group definition: a nested graph with its own interface. Inside, the node of type
 * "group/input" has one output per interface input, and the node of type "group/output"
 * one input per interface output. Instances are nodes of type "group" with `group: id`.
 */
export interface GroupDefinition {
  readonly id: string;
  readonly name: string;
  readonly inputs: readonly InterfacePort[];
  readonly outputs: readonly InterfacePort[];
  readonly nodes: readonly NodeInstance[];
  readonly edges: readonly Edge[];
  /**
   * The saved reusable node ("My nodes") this definition was inserted from, and the
   * version it was at: lets the editor offer to update instances when the saved one changes.
   */
  readonly origin?: GroupOrigin;
}

/** Where a group definition came from: a saved node's id and version. */
export interface GroupOrigin {
  readonly id: string;
  readonly version: number;
}

/** Editor view state saved with the document (optional). */
export interface ViewState {
  readonly x: number;
  readonly y: number;
  readonly zoom: number;
  /** Group instance ids from the root to the graph the view is in (x, y and zoom are in its units); absent: the root graph. */
  readonly path?: readonly string[];
}

/**
 * How a solid texture sits on a user's mesh, after the mesh is normalised to its bounding
 * box (centre at the origin, largest half-extent 1): p = R(rotation) * (scale * p) + offset.
 */
export interface TextureTransform {
  /** Added last, in texture units. */
  readonly offset: readonly [number, number, number];
  /** Multiplies the normalised position: 2 shows the pattern twice as often. Positive. */
  readonly scale: number;
  /** Euler angles in degrees, about x, then y, then z. */
  readonly rotation: readonly [number, number, number];
}

/**
 * The user's mesh a document is previewed and baked on. A reference only: the file's bytes
 * never go into the document (nor a share link); the editor keeps them in IndexedDB under
 * `hash`, and the CLI takes the file with --mesh.
 */
export interface DocumentMesh {
  /** The file's name, e.g. "statue.glb", to show and to ask for when the bytes are missing. */
  readonly name: string;
  /** SHA-256 of the file's bytes, 64 lowercase hex digits (src/mesh hashMeshFiles). */
  readonly hash: string;
  /** The texture's placement on the mesh; the bounding-box normalisation alone when absent. */
  readonly transform?: TextureTransform;
}

/**
 * A texgraph document. The graph output is the root graph's node of type
 * "output/surface" (inputs `color`: vec4 and `displacement`: float).
 */
export interface GraphDocument {
  readonly format: typeof FORMAT;
  readonly name?: string;
  readonly nodes: readonly NodeInstance[];
  readonly edges: readonly Edge[];
  /** Group definitions by id; groups nest by referring to each other. */
  readonly groups: Readonly<Record<string, GroupDefinition>>;
  readonly view?: ViewState;
  /** The user's mesh the document is shown on; the built-in shapes when absent. */
  readonly mesh?: DocumentMesh;
}

/** Where a graph lives in a document: the root graph, or a group definition's inner graph. */
export type Scope = { readonly kind: 'root' } | { readonly kind: 'group'; readonly id: string };

/** Ids of nodes and edges: letters, digits, '_' and '-', at most 64 characters. */
export const ID_PATTERN = /^[A-Za-z0-9_-]{1,64}$/;

/** Node types with a fixed meaning to the compiler. */
export const OUTPUT_TYPE = 'output/surface';
export const CODE_TYPE = 'code';
export const GROUP_TYPE = 'group';
export const GROUP_INPUT_TYPE = 'group/input';
export const GROUP_OUTPUT_TYPE = 'group/output';
