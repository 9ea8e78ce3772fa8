/**
 * A node's ports, derived from its GLSL function's signature plus its definition's
 * metadata. Library signatures are parsed once and cached.
 */
import type { ParamValue, PortType } from '../graph/types';
import type { InputSpec, NodeDefinition } from './types';
import { shaderFunctionName } from './shaderFunction';
import { shaderSources } from './shaderSources.generated';
import { parseFunctions, type Signature, type SignatureParam } from './signature';

/** A port type as declared: a concrete type or the generic genType. */
export type DeclaredType = PortType | 'genType';

/** An input of a node: a connectable port or a parameter-only widget. */
export interface InputPort {
  readonly name: string;
  readonly type: DeclaredType | 'ramp' | 'float[16]' | 'vec4[16]';
  /** False for parameters that can only be set by a widget (arrays, ramps, paramOnly). */
  readonly connectable: boolean;
  readonly default: ParamValue;
  readonly spec: InputSpec;
}

/** An output of a node. `out` is the return value; others are `out` parameters. */
export interface OutputPort {
  readonly name: string;
  readonly type: DeclaredType;
}

export interface NodePorts {
  readonly inputs: readonly InputPort[];
  readonly outputs: readonly OutputPort[];
  /** The parsed signature of the function the node calls. */
  readonly signature: Signature;
}

const PORT_TYPES: readonly string[] = ['float', 'vec2', 'vec3', 'vec4', 'int', 'bool', 'genType'];
const RAMP_SUFFIXES = ['_colors', '_positions', '_count', '_mode'] as const;

/** The name of the GLSL function a definition's node calls. */
export function functionName(def: NodeDefinition): string {
  return shaderFunctionName(def.shader);
}

const cache = new Map<string, NodePorts>();

/** The ports of a library node definition. Throws when the library itself is broken (a bug, not user input). */
export function definitionPorts(def: NodeDefinition): NodePorts {
  const hit = cache.get(def.type);
  if (hit) return hit;
  const source = shaderSources[def.shader];
  if (source === undefined) throw new Error(`node ${def.type}: shader file shaders/${def.shader}.glsl does not exist`);
  const parsed = parseFunctions(source);
  if (!parsed.ok) throw new Error(`shaders/${def.shader}.glsl:${parsed.error.line}: ${parsed.error.message}`);
  const name = functionName(def);
  const signature = parsed.functions.find((f) => f.name === name);
  if (!signature) throw new Error(`shaders/${def.shader}.glsl does not define ${name}()`);
  const ports = portsOfSignature(signature, def.inputs ?? {});
  cache.set(def.type, ports);
  return ports;
}

/** Ports of any signature (library or code node): `in` params are inputs, `out` params and the return value outputs. */
export function portsOfSignature(signature: Signature, specs: Readonly<Record<string, InputSpec>> = {}): NodePorts {
  const inputs: InputPort[] = [];
  const outputs: OutputPort[] = [];
  if (signature.returnType !== 'void') outputs.push({ name: 'out', type: signature.returnType as DeclaredType });
  const rampNames = new Set<string>();
  for (const p of signature.params) {
    if (p.qualifier !== 'in') {
      outputs.push({ name: p.name, type: p.type as DeclaredType });
      continue;
    }
    const ramp = rampName(p, signature.params);
    if (ramp !== null) {
      if (!rampNames.has(ramp)) {
        rampNames.add(ramp);
        const spec = specs[ramp] ?? {};
        inputs.push({
          name: ramp,
          type: 'ramp',
          connectable: false,
          default: spec.default ?? defaultRamp,
          spec: { widget: 'ramp', ...spec },
        });
      }
      continue;
    }
    inputs.push(inputOf(p, specs[p.name] ?? {}));
  }
  return { inputs, outputs, signature };
}

function inputOf(p: SignatureParam, spec: InputSpec): InputPort {
  const arrayType = p.arraySize !== undefined ? (`${p.type}[${p.arraySize}]` as InputPort['type']) : undefined;
  const type = arrayType ?? (p.type as DeclaredType);
  const connectable = arrayType === undefined && PORT_TYPES.includes(p.type) && spec.paramOnly !== true;
  return { name: p.name, type, connectable, default: spec.default ?? zeroValue(type), spec };
}

/** The ramp parameter a signature parameter belongs to, when it is one of a complete `<name>_colors/_positions/_count/_mode` set. */
function rampName(p: SignatureParam, all: readonly SignatureParam[]): string | null {
  const suffix = RAMP_SUFFIXES.find((s) => p.name.endsWith(s));
  if (!suffix) return null;
  const base = p.name.slice(0, -suffix.length);
  const names = new Set(all.map((q) => q.name));
  return RAMP_SUFFIXES.every((s) => names.has(base + s)) ? base : null;
}

const defaultRamp: ParamValue = {
  interpolation: 'linear',
  stops: [
    { pos: 0, color: [0, 0, 0, 1] },
    { pos: 1, color: [1, 1, 1, 1] },
  ],
};

/** The zero value of a port or parameter type: what an input holds when nothing sets it. */
export function zeroValue(type: InputPort['type']): ParamValue {
  switch (type) {
    case 'vec2':
      return [0, 0];
    case 'vec3':
      return [0, 0, 0];
    case 'vec4':
      return [0, 0, 0, 0];
    case 'bool':
      return false;
    case 'float[16]':
      return new Array<number>(16).fill(0);
    case 'vec4[16]':
      return new Array<number>(64).fill(0);
    default:
      return 0;
  }
}
