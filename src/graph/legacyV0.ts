/**
 * The legacy format "texgraph/0", kept readable so old files still open. It predates
 * groups; its shape:
 *
 *   {
 *     "format": "texgraph/0",
 *     "name"?: string,
 *     "nodes": { "<id>": { "type": string, "label"?: string, "color"?: "#rrggbb",
 *                          "pos": { "x": number, "y": number },
 *                          "inputs"?: { "<name>": value }, "settings"?: { "<name>": string },
 *                          "code"?: string } },
 *     "edges"?: [ [fromNode, fromPort, toNode, toPort], ... ],
 *     "view"?: { "x": number, "y": number, "zoom": number }
 *   }
 *
 * Nodes are an object keyed by id (in file order), `inputs` became `params`, `pos`
 * became the `position` pair, and edges were bare tuples without ids.
 */
import * as v from 'valibot';
import { ParamValueSchema, ViewSchema } from './schema';
import { describeValue } from './describeValue';

const expected = (what: string) => (issue: v.BaseIssue<unknown>) =>
  issue.input === undefined ? `missing: expected ${what}` : `expected ${what}, got ${describeValue(issue.input)}`;
const finite = v.pipe(v.number(expected('a number')), v.finite(expected('a finite number')));

/** A texgraph/0 node. */
const LegacyNodeSchema = v.object(
  {
    type: v.pipe(v.string(expected('a node type string')), v.minLength(1, expected('a node type'))),
    label: v.optional(v.string(expected('a label string'))),
    color: v.optional(v.string(expected('a colour "#rrggbb"'))),
    pos: v.object({ x: finite, y: finite }, expected('a position { "x", "y" }')),
    inputs: v.optional(v.record(v.string(), ParamValueSchema, expected('an object of input values'))),
    settings: v.optional(
      v.record(v.string(), v.string(expected('a setting value string')), expected('an object of settings')),
    ),
    code: v.optional(v.string(expected('GLSL source text'))),
  },
  expected('a node object'),
);

const name = (what: string) => v.string(expected(what));

/** A texgraph/0 document. */
export const LegacyV0Schema = v.object(
  {
    format: v.literal('texgraph/0'),
    name: v.optional(v.string(expected('a document name string'))),
    nodes: v.record(v.string(), LegacyNodeSchema, expected('an object of nodes keyed by id')),
    edges: v.optional(
      v.array(
        v.strictTuple(
          [name('a node id'), name('a port name'), name('a node id'), name('a port name')],
          expected('[fromNode, fromPort, toNode, toPort]'),
        ),
        expected('an array of edges'),
      ),
      () => [],
    ),
    view: v.optional(ViewSchema),
  },
  expected('a texgraph/0 document object'),
);

/** A texgraph/0 document after validation. */
export type LegacyV0Document = v.InferOutput<typeof LegacyV0Schema>;
