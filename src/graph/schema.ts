/**
 * The valibot schema of a "texgraph/1" document (see types.ts). It checks structure
 * and value types only; ids, references, ports, cycles and the like are checked by
 * validateDocument.ts, so that they can all be reported together.
 *
 * Two variants: the strict one reports unknown properties (parseDocument turns those
 * into warnings), the lenient one strips them.
 */
import * as v from 'valibot';
import type {
  Edge,
  GraphDocument,
  GroupDefinition,
  InterfacePort,
  NodeInstance,
  ParamValue,
  PortRef,
  PortType,
  RampValue,
  ViewState,
  DocumentMesh,
  TextureTransform,
} from './types';
import { FORMAT } from './types';
import { describeValue } from './describeValue';

/** The most stops a colour ramp holds (the GLSL side passes fixed arrays of 16). */
export const MAX_RAMP_STOPS = 16;

/** Port types, in the order messages list them. */
export const PORT_TYPES: readonly PortType[] = ['float', 'vec2', 'vec3', 'vec4', 'int', 'bool'];

/** What a missing required property should hold, for the message that asks for it. */
const KEY_HINTS: Readonly<Record<string, string>> = {
  format: `"${FORMAT}"`,
  nodes: 'an array of nodes',
  id: 'an id (letters, digits, _ and -)',
  type: 'a node type such as "noise/perlin3"',
  position: '[x, y]',
  from: '{ "node": id, "port": name }',
  to: '{ "node": id, "port": name }',
  node: 'a node id',
  port: 'a port name',
  name: 'a name',
  interpolation: '"linear", "constant" or "smooth"',
  stops: 'an array of { "pos", "color" }',
  pos: 'a number in [0, 1]',
  color: 'a colour',
  zoom: 'a positive number',
  hash: 'the SHA-256 of the mesh file, 64 hex digits',
};

type Message = (issue: v.BaseIssue<unknown>) => string;

/** A message function: "expected <what>, got <value>", or "missing" when absent. */
function expected(what: string): Message {
  return (issue) =>
    issue.input === undefined ? `missing: expected ${what}` : `expected ${what}, got ${describeValue(issue.input)}`;
}

/** The message for an object schema's own issues: wrong type, or a missing required property. */
function objectMessage(what: string): Message {
  return (issue) => {
    if (issue.expected !== null && issue.expected.startsWith('"') && issue.input === undefined) {
      const key = issue.expected.slice(1, -1);
      const hint = KEY_HINTS[key];
      return `missing required property "${key}"${hint ? `: expected ${hint}` : ''}`;
    }
    return expected(what)(issue);
  };
}

const finiteNumber = (what = 'a number') =>
  v.pipe(v.number(expected(what)), v.finite(expected(`a finite ${what.replace(/^an? /, '')}`)));

/** Builds every schema, strict (unknown properties are issues) or lenient (they are dropped). */
function buildSchemas(strict: boolean) {
  const object = <const E extends v.ObjectEntries>(entries: E, what: string) =>
    strict ? v.strictObject(entries, objectMessage(what)) : v.object(entries, objectMessage(what));

  const rampStop = object(
    {
      pos: v.pipe(
        finiteNumber(),
        v.minValue(0, expected('a position in [0, 1]')),
        v.maxValue(1, expected('a position in [0, 1]')),
      ),
      color: v.strictTuple(
        [finiteNumber(), finiteNumber(), finiteNumber(), finiteNumber()],
        expected('an RGBA colour [r, g, b, a]'),
      ),
    },
    'a ramp stop { "pos", "color" }',
  );
  const ramp: v.GenericSchema<unknown, RampValue> = object(
    {
      interpolation: v.picklist(['linear', 'constant', 'smooth'], expected('"linear", "constant" or "smooth"')),
      stops: v.pipe(
        v.array(rampStop, expected('an array of ramp stops')),
        v.minLength(1, expected('at least one stop')),
        v.maxLength(
          MAX_RAMP_STOPS,
          (i) => `a colour ramp holds at most ${MAX_RAMP_STOPS} stops, got ${describeValue(i.input)}`,
        ),
      ),
    },
    'a colour ramp { "interpolation", "stops" }',
  );
  const numberArray = v.array(finiteNumber(), expected('an array of numbers'));
  const scalar = v.union(
    [finiteNumber(), v.boolean(), v.string()],
    expected('a number, boolean, string, array of numbers or colour ramp'),
  );
  // Chosen by the value's shape, so a broken ramp reports its own fields rather than "no union member matched".
  const paramValue: v.GenericSchema<unknown, ParamValue> = v.lazy((input) =>
    Array.isArray(input) ? numberArray : typeof input === 'object' && input !== null ? ramp : scalar,
  );
  const params = v.record(v.string(), paramValue, expected('an object of parameter values'));
  const position = v.strictTuple([finiteNumber(), finiteNumber()], expected('a position [x, y]'));

  const node: v.GenericSchema<unknown, NodeInstance> = object(
    {
      id: v.string(expected('a node id string')),
      type: v.pipe(
        v.string(expected('a node type string')),
        v.minLength(1, expected('a node type such as "noise/perlin3"')),
      ),
      label: v.optional(v.string(expected('a label string'))),
      color: v.optional(
        v.pipe(v.string(expected('a colour "#rrggbb"')), v.regex(/^#[0-9a-fA-F]{6}$/, expected('a colour "#rrggbb"'))),
      ),
      position,
      params: v.optional(params, () => ({})),
      settings: v.optional(
        v.record(v.string(), v.string(expected('a setting value string')), expected('an object of settings')),
      ),
      code: v.optional(v.string(expected('GLSL source text'))),
      group: v.optional(v.string(expected('a group definition id'))),
      preview: v.optional(
        v.picklist(['slice', 'raw', 'sphere', 'plot', 'off'], expected('"slice", "raw", "sphere", "plot" or "off"')),
      ),
    },
    'a node object',
  );
  const portRef: v.GenericSchema<unknown, PortRef> = object(
    { node: v.string(expected('a node id string')), port: v.string(expected('a port name string')) },
    'a port reference { "node", "port" }',
  );
  const edge: v.GenericSchema<unknown, Edge> = object(
    { id: v.string(expected('an edge id string')), from: portRef, to: portRef },
    'an edge object',
  );
  const nodes = v.array(node, expected('an array of nodes'));
  const edges = v.optional(v.array(edge, expected('an array of edges')), () => []);
  const interfacePort: v.GenericSchema<unknown, InterfacePort> = object(
    {
      name: v.pipe(v.string(expected('a port name string')), v.minLength(1, expected('a port name'))),
      type: v.picklist(PORT_TYPES, expected(PORT_TYPES.map((t) => `"${t}"`).join(', '))),
      default: v.optional(paramValue),
    },
    'an interface port { "name", "type" }',
  );
  const ports = v.optional(v.array(interfacePort, expected('an array of interface ports')), () => []);
  const origin = object(
    { id: v.string(expected('a saved node id string')), version: finiteNumber('a version number') },
    'an origin { "id", "version" }',
  );
  const group: v.GenericSchema<unknown, GroupDefinition> = object(
    {
      id: v.string(expected('a group id string')),
      name: v.string(expected('a group name string')),
      inputs: ports,
      outputs: ports,
      nodes,
      edges,
      origin: v.optional(origin),
    },
    'a group definition object',
  );
  const view: v.GenericSchema<unknown, ViewState> = object(
    {
      x: finiteNumber(),
      y: finiteNumber(),
      zoom: v.pipe(finiteNumber(), v.gtValue(0, expected('a positive zoom'))),
      path: v.optional(v.array(v.string(expected('a group node id string')), expected('an array of group node ids'))),
    },
    'a view { "x", "y", "zoom" }',
  );
  const vec3 = (what: string) =>
    v.strictTuple([finiteNumber(), finiteNumber(), finiteNumber()], expected(`${what} [x, y, z]`));
  const textureTransform: v.GenericSchema<unknown, TextureTransform> = object(
    {
      offset: v.optional(vec3('an offset'), () => [0, 0, 0] as const),
      scale: v.optional(v.pipe(finiteNumber(), v.gtValue(0, expected('a positive scale'))), 1),
      rotation: v.optional(vec3('a rotation in degrees'), () => [0, 0, 0] as const),
    },
    'a texture transform { "offset", "scale", "rotation" }',
  );
  const mesh: v.GenericSchema<unknown, DocumentMesh> = object(
    {
      name: v.pipe(v.string(expected('a file name string')), v.minLength(1, expected('a file name'))),
      hash: v.pipe(
        v.string(expected('the SHA-256 of the mesh file, 64 hex digits')),
        v.regex(/^[0-9a-f]{64}$/, expected('the SHA-256 of the mesh file, 64 lowercase hex digits')),
      ),
      transform: v.optional(textureTransform),
    },
    'a mesh { "name", "hash" }',
  );
  const document: v.GenericSchema<unknown, GraphDocument> = object(
    {
      format: v.literal(FORMAT, expected(`"${FORMAT}"`)),
      name: v.optional(v.string(expected('a document name string'))),
      nodes,
      edges,
      groups: v.optional(v.record(v.string(), group, expected('an object of group definitions by id')), () => ({})),
      view: v.optional(view),
      mesh: v.optional(mesh),
    },
    'a texgraph document object',
  );
  return { document, node, edge, group, paramValue, ramp, view, mesh, textureTransform };
}

const lenient = buildSchemas(false);
const strict = buildSchemas(true);

/** The texgraph/1 document schema; unknown properties are dropped. */
export const DocumentSchema = lenient.document;
/** The texgraph/1 document schema that reports unknown properties. */
export const StrictDocumentSchema = strict.document;
/** One node instance. */
export const NodeSchema = lenient.node;
/** One edge. */
export const EdgeSchema = lenient.edge;
/** One group definition (with its nested graph). */
export const GroupSchema = lenient.group;
/** A parameter value (number, boolean, string, number array or colour ramp). */
export const ParamValueSchema = lenient.paramValue;
/** A colour ramp value. */
export const RampValueSchema = lenient.ramp;
/** The saved editor view. */
export const ViewSchema = lenient.view;
/** The document's mesh reference. */
export const DocumentMeshSchema = lenient.mesh;
/** A texture transform on a mesh. */
export const TextureTransformSchema = lenient.textureTransform;
