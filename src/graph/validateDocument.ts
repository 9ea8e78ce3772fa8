/**
 * Semantic checks of a structurally valid document: everything the schema cannot say.
 * Each scope (the root graph and every group definition) is checked on its own; all
 * problems are returned, each with a JSON path and a message saying how to fix it.
 */
import type { Diagnostic } from './diagnostic';
import type { GraphDocument, NodeInstance, Scope } from './types';
import { CODE_TYPE, GROUP_INPUT_TYPE, GROUP_OUTPUT_TYPE, GROUP_TYPE, ID_PATTERN, OUTPUT_TYPE } from './types';
import { codeTextProblem } from './codeText';
import { deepestGroup, MAX_GROUP_DEPTH } from './groupDepth';

export { MAX_GROUP_DEPTH };
import type { PortResolver, ResolvedPorts } from './portResolver';
import { isPortsError } from './portResolver';
import { atPath, type JsonPath } from './jsonPath';
import { describeValue } from './describeValue';
import { findCycles } from './findCycles';
import { portCompatible } from './portCompatible';
import { checkParamValue } from './checkParamValue';
import { allScopes, groupDefinition, scopeGraph, scopeName, scopePath } from './scopeGraph';

/** Options of validateDocument. */
export interface ValidateOptions {
  /** Enables the port checks (unknown types, missing ports, type mismatches, parameter types). */
  readonly resolvePorts?: PortResolver;
  /** Unknown node types are warnings (placeholders), not errors. */
  readonly keepUnknown?: boolean;
}

type Report = (
  severity: Diagnostic['severity'],
  code: string,
  path: JsonPath,
  message: string,
  extra?: { node?: string; port?: string; line?: number },
) => void;

/** All semantic problems of a document (errors and warnings). */
export function validateDocument(doc: GraphDocument, options: ValidateOptions = {}): Diagnostic[] {
  const out: Diagnostic[] = [];
  const report: Report = (severity, code, jsonPath, message, extra = {}) =>
    out.push({ severity, code, message: atPath(jsonPath, message), jsonPath, ...extra });
  checkGroupDefinitions(doc, report);
  for (const scope of allScopes(doc)) checkScope(doc, scope, options, report);
  checkGroupNesting(doc, report);
  return out;
}

const idRule = 'use 1 to 64 letters, digits, "_" or "-"';

function checkGroupDefinitions(doc: GraphDocument, report: Report): void {
  for (const [key, def] of Object.entries(doc.groups)) {
    if (!ID_PATTERN.test(key))
      report('error', 'invalid-id', ['groups', key], `group id ${describeValue(key)} is not valid: ${idRule}`);
    if (def.id !== key)
      report(
        'error',
        'group-id-mismatch',
        ['groups', key, 'id'],
        `the group stored under "${key}" has id ${describeValue(def.id)}: make the id and the key the same`,
      );
    for (const side of ['inputs', 'outputs'] as const) {
      const seen = new Map<string, number>();
      def[side].forEach((port, i) => {
        const first = seen.get(port.name);
        if (first !== undefined)
          report(
            'error',
            'duplicate-interface-port',
            ['groups', key, side, i, 'name'],
            `interface ${side === 'inputs' ? 'input' : 'output'} "${port.name}" is already defined at ${side}[${first}]: rename one of them`,
          );
        else seen.set(port.name, i);
        if (port.default !== undefined) {
          const problem = checkParamValue(port.default, port.type);
          if (problem !== null)
            report('error', 'param-type', ['groups', key, side, i, 'default'], `${problem} (the port is ${port.type})`);
        }
      });
    }
  }
}

function checkScope(doc: GraphDocument, scope: Scope, options: ValidateOptions, report: Report): void {
  const graph = scopeGraph(doc, scope)!;
  const base = scopePath(scope);
  const where = scopeName(scope);
  const nodeAt = (i: number): JsonPath => [...base, 'nodes', i];
  const edgeAt = (j: number): JsonPath => [...base, 'edges', j];

  const byId = new Map<string, { node: NodeInstance; index: number }>();
  const outputs: number[] = [];
  const io = new Map<string, number>();
  graph.nodes.forEach((node, i) => {
    if (!ID_PATTERN.test(node.id))
      report('error', 'invalid-id', [...nodeAt(i), 'id'], `node id ${describeValue(node.id)} is not valid: ${idRule}`, {
        node: node.id,
      });
    const first = byId.get(node.id);
    if (first !== undefined)
      report(
        'error',
        'duplicate-node-id',
        [...nodeAt(i), 'id'],
        `node id "${node.id}" is already used by nodes[${first.index}] in ${where}: give this node another id`,
        { node: node.id },
      );
    else byId.set(node.id, { node, index: i });

    if (node.type === CODE_TYPE && node.code !== undefined) {
      const problem = codeTextProblem(node.code);
      if (problem)
        report(
          'error',
          'code-characters',
          [...nodeAt(i), 'code'],
          `code node "${node.id}", line ${problem.line} of its code: ${problem.message}`,
          { node: node.id, line: problem.line },
        );
    }
    if (node.type === GROUP_TYPE) {
      if (node.group === undefined)
        report(
          'error',
          'missing-group',
          nodeAt(i),
          `group node "${node.id}" has no "group": set it to the id of a group definition`,
          { node: node.id },
        );
      else if (groupDefinition(doc, node.group) === undefined) {
        const known = Object.keys(doc.groups);
        report(
          'error',
          'missing-group',
          [...nodeAt(i), 'group'],
          `group node "${node.id}" refers to group definition "${node.group}", which does not exist (${known.length ? `defined: ${known.join(', ')}` : 'the document defines no groups'}): fix the id or remove the node`,
          { node: node.id },
        );
      }
    } else if (node.type === GROUP_INPUT_TYPE || node.type === GROUP_OUTPUT_TYPE) {
      if (scope.kind === 'root')
        report(
          'error',
          'group-io-outside-group',
          [...nodeAt(i), 'type'],
          `node "${node.id}" is a ${node.type} node, which belongs inside a group definition, not in the root graph: remove it`,
          { node: node.id },
        );
      else if (io.has(node.type))
        report(
          'error',
          'duplicate-group-io',
          nodeAt(i),
          `group "${scope.id}" already has a ${node.type} node (nodes[${io.get(node.type)}]): a group has at most one; remove node "${node.id}"`,
          { node: node.id },
        );
      else io.set(node.type, i);
    } else if (node.type === OUTPUT_TYPE) {
      if (scope.kind === 'root') outputs.push(i);
      else
        report(
          'warning',
          'output-in-group',
          nodeAt(i),
          `node "${node.id}" is an ${OUTPUT_TYPE} node inside group "${scope.id}" and is ignored: the graph output lives in the root graph; use a group/output node here`,
          { node: node.id },
        );
    }
  });
  if (scope.kind === 'root') {
    if (outputs.length === 0)
      report(
        'warning',
        'no-output',
        ['nodes'],
        `the graph has no "${OUTPUT_TYPE}" node, so it renders nothing: add one and connect its color input`,
      );
    // A bounded list: every extra output gets a message, and each must not name them all.
    const ids = listSome(outputs.map((i) => graph.nodes[i].id));
    for (const i of outputs.slice(1))
      report(
        'error',
        'multiple-outputs',
        nodeAt(i),
        `the graph has ${outputs.length} "${OUTPUT_TYPE}" nodes (${ids}) but renders exactly one: remove node "${graph.nodes[i].id}" or the others`,
        { node: graph.nodes[i].id },
      );
  }

  const ports = options.resolvePorts
    ? resolveAll(doc, scope, graph.nodes, byId, options.resolvePorts, options.keepUnknown === true, nodeAt, report)
    : undefined;

  const edgeIds = new Map<string, number>();
  const intoInput = new Map<string, number>();
  const successors = new Map<string, string[]>();
  graph.edges.forEach((edge, j) => {
    if (!ID_PATTERN.test(edge.id))
      report('error', 'invalid-id', [...edgeAt(j), 'id'], `edge id ${describeValue(edge.id)} is not valid: ${idRule}`);
    const first = edgeIds.get(edge.id);
    if (first !== undefined)
      report(
        'error',
        'duplicate-edge-id',
        [...edgeAt(j), 'id'],
        `edge id "${edge.id}" is already used by edges[${first}] in ${where}: give this edge another id`,
      );
    else edgeIds.set(edge.id, j);
    const from = byId.get(edge.from.node);
    const to = byId.get(edge.to.node);
    if (!from)
      report(
        'error',
        'missing-node',
        [...edgeAt(j), 'from', 'node'],
        `edge "${edge.id}" starts at node "${edge.from.node}", which does not exist in ${where}: fix the id or remove the edge`,
        { node: edge.from.node },
      );
    if (!to)
      report(
        'error',
        'missing-node',
        [...edgeAt(j), 'to', 'node'],
        `edge "${edge.id}" ends at node "${edge.to.node}", which does not exist in ${where}: fix the id or remove the edge`,
        { node: edge.to.node },
      );
    const inputKey = `${edge.to.node}\u0000${edge.to.port}`;
    const earlier = intoInput.get(inputKey);
    if (earlier !== undefined)
      report(
        'error',
        'multiple-inputs',
        edgeAt(j),
        `input "${edge.to.port}" of node "${edge.to.node}" already has an incoming edge ("${graph.edges[earlier].id}", edges[${earlier}]); an input takes one wire: remove one of them`,
        { node: edge.to.node, port: edge.to.port },
      );
    else intoInput.set(inputKey, j);
    if (!from || !to) return;
    const list = successors.get(from.node.id) ?? [];
    if (!list.includes(to.node.id)) list.push(to.node.id);
    successors.set(from.node.id, list);
    if (ports) checkEdgePorts(edge, j, ports, byId, edgeAt, report);
  });

  const cycles = findCycles([...byId.keys()], (id) => successors.get(id) ?? []);
  // First edge index per (from, to) pair, built only when there are cycles to name: a
  // search of all edges per cycle would be quadratic in a graph made of many small cycles.
  const firstEdge = new Map<string, number>();
  if (cycles.length) {
    graph.edges.forEach((e, j) => {
      const key = `${e.from.node}\u0000${e.to.node}`;
      if (!firstEdge.has(key)) firstEdge.set(key, j);
    });
  }
  for (const cycle of cycles) {
    const closing = [...cycle, cycle[0]];
    const edgeIndices = cycle.map((id, k) => firstEdge.get(`${id}\u0000${closing[k + 1]}`) as number);
    const names = listSome(edgeIndices.map((j) => `"${graph.edges[j].id}"`));
    const path =
      closing.length <= 12
        ? closing.join(' -> ')
        : `${closing.slice(0, 10).join(' -> ')} -> ... (${cycle.length} nodes) -> ${cycle[0]}`;
    report(
      'error',
      'cycle',
      edgeAt(edgeIndices[edgeIndices.length - 1]),
      `cycle in ${where}: ${path}; a node cannot depend on its own output: remove one of the edges ${names}`,
      { node: cycle[0] },
    );
  }
}

function resolveAll(
  doc: GraphDocument,
  scope: Scope,
  nodes: readonly NodeInstance[],
  byId: ReadonlyMap<string, { node: NodeInstance; index: number }>,
  resolvePorts: PortResolver,
  keepUnknown: boolean,
  nodeAt: (i: number) => JsonPath,
  report: Report,
): Map<string, ResolvedPorts> {
  const ports = new Map<string, ResolvedPorts>();
  nodes.forEach((node, i) => {
    // Reported above already; resolving them would only repeat the problem.
    if (node.type === GROUP_TYPE && (node.group === undefined || groupDefinition(doc, node.group) === undefined))
      return;
    if ((node.type === GROUP_INPUT_TYPE || node.type === GROUP_OUTPUT_TYPE) && scope.kind === 'root') return;
    let resolved: ResolvedPorts | undefined;
    try {
      resolved = resolvePorts(node, scope, doc);
    } catch (error) {
      resolved = { error: `resolving its ports failed: ${error instanceof Error ? error.message : String(error)}` };
    }
    if (resolved === undefined) {
      if (keepUnknown)
        report(
          'warning',
          'unknown-node-type',
          [...nodeAt(i), 'type'],
          `node "${node.id}" has unknown type "${node.type}": kept as a placeholder, saved unchanged; anything that depends on it cannot be computed until a library that defines "${node.type}" is loaded`,
          { node: node.id },
        );
      else
        report(
          'error',
          'unknown-node-type',
          [...nodeAt(i), 'type'],
          `node "${node.id}" has unknown type "${node.type}": no library node has that type; check the spelling or remove the node`,
          { node: node.id },
        );
      return;
    }
    if (isPortsError(resolved)) {
      report('error', 'node-ports', nodeAt(i), `node "${node.id}" (${node.type}): ${resolved.error}`, {
        node: node.id,
      });
      return;
    }
    if (byId.get(node.id)?.index === i) ports.set(node.id, resolved);
    for (const [name, value] of Object.entries(node.params)) {
      const input = resolved.inputs.find((p) => p.name === name);
      const path = [...nodeAt(i), 'params', name];
      if (!input) {
        const names = resolved.inputs.map((p) => p.name).join(', ');
        report(
          'warning',
          'unknown-param',
          path,
          `node "${node.id}" (${node.type}) has no input "${name}", so the value is ignored (${names ? `inputs: ${names}` : 'it has no inputs'})`,
          { node: node.id, port: name },
        );
        continue;
      }
      const problem = checkParamValue(value, input.type);
      if (problem !== null)
        report('error', 'param-type', path, `${problem} (input "${name}" of node "${node.id}" is ${input.type})`, {
          node: node.id,
          port: name,
        });
    }
  });
  return ports;
}

function checkEdgePorts(
  edge: GraphDocument['edges'][number],
  j: number,
  ports: ReadonlyMap<string, ResolvedPorts>,
  byId: ReadonlyMap<string, { node: NodeInstance; index: number }>,
  edgeAt: (i: number) => JsonPath,
  report: Report,
): void {
  const fromPorts = ports.get(edge.from.node);
  const toPorts = ports.get(edge.to.node);
  if (!fromPorts || !toPorts || isPortsError(fromPorts) || isPortsError(toPorts)) return;
  const fromType = byId.get(edge.from.node)!.node.type;
  const toType = byId.get(edge.to.node)!.node.type;
  const output = fromPorts.outputs.find((p) => p.name === edge.from.port);
  const input = toPorts.inputs.find((p) => p.name === edge.to.port);
  if (!output) {
    const names = fromPorts.outputs.map((p) => p.name).join(', ');
    report(
      'error',
      'missing-port',
      [...edgeAt(j), 'from', 'port'],
      `edge "${edge.id}" starts at output "${edge.from.port}" of node "${edge.from.node}" (${fromType}), which has no such output (${names ? `outputs: ${names}` : 'it has no outputs'}): connect another port`,
      { node: edge.from.node, port: edge.from.port },
    );
  }
  if (!input) {
    const names = toPorts.inputs
      .filter((p) => p.connectable)
      .map((p) => p.name)
      .join(', ');
    report(
      'error',
      'missing-port',
      [...edgeAt(j), 'to', 'port'],
      `edge "${edge.id}" ends at input "${edge.to.port}" of node "${edge.to.node}" (${toType}), which has no such input (${names ? `inputs: ${names}` : 'it has no inputs'}): connect another port`,
      { node: edge.to.node, port: edge.to.port },
    );
  } else if (!input.connectable) {
    report(
      'error',
      'not-connectable',
      [...edgeAt(j), 'to', 'port'],
      `input "${edge.to.port}" of node "${edge.to.node}" (${toType}) is a parameter set by its widget and cannot take a wire: remove the edge "${edge.id}"`,
      { node: edge.to.node, port: edge.to.port },
    );
  }
  if (output && input && input.connectable && !portCompatible(output.type, input.type)) {
    report(
      'error',
      'type-mismatch',
      edgeAt(j),
      `edge "${edge.id}" joins output "${output.name}" (${output.type}) of node "${edge.from.node}" to input "${input.name}" (${input.type}) of node "${edge.to.node}", and no conversion turns ${output.type} into ${input.type}: connect a port of a matching type or convert in between`,
      { node: edge.to.node, port: edge.to.port },
    );
  }
}

/** Up to five items and how many more there are. */
function listSome(items: readonly string[]): string {
  return items.length <= 5 ? items.join(', ') : `${items.slice(0, 5).join(', ')} and ${items.length - 5} more`;
}

function checkGroupNesting(doc: GraphDocument, report: Report): void {
  const ids = Object.keys(doc.groups);
  const refs = (id: string) => {
    const def = doc.groups[id];
    const out: string[] = [];
    for (const node of def.nodes) {
      if (
        node.type === GROUP_TYPE &&
        node.group !== undefined &&
        groupDefinition(doc, node.group) &&
        !out.includes(node.group)
      )
        out.push(node.group);
    }
    return out;
  };
  let recursive = false;
  for (const cycle of findCycles(ids, refs)) {
    const chain = [...cycle, cycle[0]];
    const owner = cycle[cycle.length - 1];
    const nodeIndex = doc.groups[owner].nodes.findIndex((n) => n.type === GROUP_TYPE && n.group === cycle[0]);
    const node = doc.groups[owner].nodes[nodeIndex];
    const how = cycle.length === 1 ? 'directly' : 'through nesting';
    report(
      'error',
      'recursive-group',
      ['groups', owner, 'nodes', nodeIndex, 'group'],
      `group "${cycle[0]}" contains itself ${how}: ${chain.join(' -> ')}; a group cannot be nested in itself: remove group node "${node.id}" from group "${owner}"`,
      { node: node.id },
    );
    recursive = true;
  }
  if (!recursive) checkGroupDepth(doc, report);
}

/** Reports the most deeply nesting group when it is deeper than MAX_GROUP_DEPTH. */
function checkGroupDepth(doc: GraphDocument, report: Report): void {
  const deepest = deepestGroup(doc);
  if (deepest && deepest.depth > MAX_GROUP_DEPTH) {
    report(
      'error',
      'group-too-deep',
      ['groups', deepest.id],
      `group "${deepest.id}" nests groups ${deepest.depth} levels deep, more than the ${MAX_GROUP_DEPTH} texgraph supports: ungroup some of the inner groups`,
    );
  }
}
