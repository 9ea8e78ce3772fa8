/**
 * Generated code-node text: valid GLSL ES 3.00 functions of random signatures (in and
 * out parameters of every port type, genType, ramps and arrays), helper functions the
 * entry point calls, typed expressions over built-ins and library functions, locals,
 * bounded loops and branches. The expected ports are returned with the text so a test
 * can check the compiler reads the same signature.
 */
import type { PortType } from '../../../src/graph/types';
import type { Choices } from './choices';

/** A type inside generated code. */
export type CodeType = PortType | 'genType';

/** A port the generated code should have. */
export interface ExpectedPort {
  readonly name: string;
  readonly type: CodeType | 'ramp' | 'float[16]' | 'vec4[16]';
}

/** A generated code node. */
export interface GeneratedCode {
  readonly code: string;
  readonly generic: boolean;
  readonly inputs: readonly ExpectedPort[];
  readonly outputs: readonly ExpectedPort[];
}

const WORDS = [
  'p',
  'q',
  'k',
  'v',
  'w',
  't',
  'amount',
  'scale',
  'seed',
  'mask',
  'value',
  'height',
  'col',
  'shade',
  'warp',
  'base',
  'edge',
  'rate',
  'mix',
  'uv',
];
const CONCRETE: readonly PortType[] = ['float', 'vec2', 'vec3', 'vec4', 'int', 'bool'];

interface Var {
  readonly name: string;
  readonly type: CodeType;
}

interface Helper {
  readonly name: string;
  readonly type: PortType;
}

/** Names made of a word and a counter: never a keyword, built-in or generated name. */
export class NameSource {
  private n = 0;
  constructor(private readonly ch: Choices) {}
  next(): string {
    return `${this.ch.pick(WORDS)}_${this.n++}`;
  }
}

const FLOAT_LIBRARY = [
  (v3: string) => `perlin3(${v3})`,
  (v3: string) => `simplex3(${v3})`,
  (v3: string) => `value3(${v3})`,
  (v3: string) => `perlin2((${v3}).xy)`,
  (v3: string) => `fbm(${v3}, 0.0, 3.0, 2.0, 0.5, vec3(256.0), false)`,
  (v3: string) => `checker(${v3}, 4.0)`,
];

class Exprs {
  constructor(
    private readonly ch: Choices,
    private readonly vars: Var[],
    private readonly helpers: readonly Helper[],
    private readonly arrays: readonly { name: string; type: 'float' | 'vec4' }[],
  ) {}

  private varsOf(type: CodeType): Var[] {
    return this.vars.filter((v) => v.type === type);
  }

  private num(): string {
    return (Math.round(this.ch.between(-4, 4) * 100) / 100).toFixed(2);
  }

  expr(type: CodeType, depth = 0): string {
    // Used-up draws end the expression: a shrunk case has short ones.
    const leaf = depth >= 3 || !this.ch.chance(0.65);
    const own = this.varsOf(type);
    if (leaf) {
      if (own.length && this.ch.chance(0.7)) return this.ch.pick(own).name;
      return this.literal(type);
    }
    const helper = this.helpers.find((h) => h.type === type);
    if (helper && this.ch.chance(0.2)) return `${helper.name}(${this.expr(type, depth + 1)})`;
    const d = depth + 1;
    switch (type) {
      case 'float':
        return this.floatExpr(d);
      case 'vec2':
      case 'vec3':
      case 'vec4':
        return this.vecExpr(type, d);
      case 'int':
        return this.ch.pick([
          () => `int(${this.expr('float', d)})`,
          () => `(${this.expr('int', d)} + ${this.ch.int(5)})`,
          () => `(${this.expr('int', d)} * 2)`,
          () => `int(sign(${this.expr('float', d)}))`,
        ])();
      case 'bool':
        return this.ch.pick([
          () => `(${this.expr('float', d)} > ${this.num()})`,
          () => `!${this.expr('bool', d)}`,
          () => `(${this.expr('bool', d)} && ${this.expr('bool', d)})`,
          () => `(${this.expr('int', d)} == 2)`,
        ])();
      default:
        return this.ch.pick([
          () => `genType(${this.expr('float', d)})`,
          () => `(${this.expr('genType', d)} + ${this.expr('genType', d)})`,
          () => `(${this.expr('genType', d)} * ${this.expr('float', d)})`,
          () => `sin(${this.expr('genType', d)})`,
          () => `fract(${this.expr('genType', d)})`,
          () => `mix(${this.expr('genType', d)}, ${this.expr('genType', d)}, 0.25)`,
          () => `max(${this.expr('genType', d)}, 0.0)`,
        ])();
    }
  }

  private literal(type: CodeType): string {
    switch (type) {
      case 'float':
        return this.num();
      case 'int':
        return String(this.ch.int(9) - 4);
      case 'bool':
        return this.ch.chance(0.5) ? 'true' : 'false';
      case 'genType':
        return `genType(${this.num()})`;
      default:
        return `${type}(${this.num()})`;
    }
  }

  private floatExpr(d: number): string {
    const vecs = this.vars.filter((v) => v.type === 'vec2' || v.type === 'vec3' || v.type === 'vec4');
    const options: (() => string)[] = [
      () => `sin(${this.expr('float', d)})`,
      () => `(${this.expr('float', d)} + ${this.expr('float', d)})`,
      () => `(${this.expr('float', d)} * ${this.num()})`,
      () => `abs(${this.expr('float', d)})`,
      () => `clamp(${this.expr('float', d)}, 0.0, 1.0)`,
      () => `length(${this.expr('vec3', d)})`,
      () => `dot(${this.expr('vec2', d)}, vec2(0.5))`,
      () => `float(${this.expr('int', d)})`,
      () => `(${this.expr('bool', d)} ? ${this.expr('float', d)} : ${this.num()})`,
      () => this.ch.pick(FLOAT_LIBRARY)(this.expr('vec3', d)),
    ];
    if (vecs.length) options.push(() => `${this.ch.pick(vecs).name}.${this.ch.pick(['x', 'y'])}`);
    if (this.vars.some((v) => v.type === 'genType')) options.push(() => `length(${this.expr('genType', d)})`);
    const floats = this.arrays.filter((a) => a.type === 'float');
    if (floats.length) options.push(() => `${this.ch.pick(floats).name}[${this.ch.int(16)}]`);
    return this.ch.pick(options)();
  }

  private vecExpr(type: 'vec2' | 'vec3' | 'vec4', d: number): string {
    const options: (() => string)[] = [
      () => `${type}(${this.expr('float', d)})`,
      () => `(${this.expr(type, d)} + ${this.expr(type, d)})`,
      () => `(${this.expr(type, d)} * ${this.expr('float', d)})`,
      () => `sin(${this.expr(type, d)})`,
      () => `normalize(${this.expr(type, d)} + ${type}(1.5))`,
    ];
    if (type === 'vec3')
      options.push(
        () => `vec3(${this.expr('vec2', d)}, ${this.expr('float', d)})`,
        () => `${this.expr('vec4', d)}.xyz`,
      );
    if (type === 'vec2') options.push(() => `${this.expr('vec3', d)}.zy`);
    if (type === 'vec4') {
      options.push(() => `vec4(${this.expr('vec3', d)}, 1.0)`);
      const colours = this.arrays.filter((a) => a.type === 'vec4');
      if (colours.length) options.push(() => `${this.ch.pick(colours).name}[${this.ch.int(16)}]`);
    }
    return this.ch.pick(options)();
  }
}

/** A random valid code node. `maxParams` bounds the entry point's parameters. */
export function generateCode(ch: Choices, maxParams = 5): GeneratedCode {
  const names = new NameSource(ch);
  const generic = ch.chance(0.2);
  const lines: string[] = [];
  if (ch.chance(0.3)) lines.push(`// ${ch.pick(['a code node', 'generated', 'noise and more'])}`);

  const helpers: Helper[] = [];
  const helperCount = ch.int(3);
  for (let h = 0; h < helperCount; h++) {
    const type = ch.pick(CONCRETE);
    const name = names.next();
    const arg = names.next();
    const body = new Exprs(ch, [{ name: arg, type }], helpers, []).expr(type);
    lines.push(`${type} ${name}(${type} ${arg}) {`, `    return ${body};`, '}');
    helpers.push({ name, type });
  }

  const types: CodeType[] = generic ? [...CONCRETE, 'genType', 'genType'] : [...CONCRETE];
  const inputs: ExpectedPort[] = [];
  const outputs: ExpectedPort[] = [];
  const params: string[] = [];
  const vars: Var[] = [];
  const arrays: { name: string; type: 'float' | 'vec4' }[] = [];
  const outParams: Var[] = [];
  const count = ch.int(maxParams + 1);
  for (let i = 0; i < count; i++) {
    const kind = ch.int(20);
    if (kind === 0) {
      const base = names.next();
      params.push(`vec4 ${base}_colors[16]`, `float ${base}_positions[16]`, `int ${base}_count`, `int ${base}_mode`);
      arrays.push({ name: `${base}_colors`, type: 'vec4' }, { name: `${base}_positions`, type: 'float' });
      vars.push({ name: `${base}_count`, type: 'int' });
      inputs.push({ name: base, type: 'ramp' });
    } else if (kind === 1) {
      const name = names.next();
      const type = ch.pick(['float', 'vec4'] as const);
      params.push(`${type} ${name}[16]`);
      arrays.push({ name, type });
      inputs.push({ name, type: `${type}[16]` });
    } else if (kind < 5) {
      const v = { name: names.next(), type: ch.pick(types) };
      params.push(`out ${v.type} ${v.name}`);
      outParams.push(v);
    } else {
      const v = { name: names.next(), type: ch.pick(types) };
      params.push(`${ch.chance(0.3) ? 'in ' : ''}${v.type} ${v.name}`);
      vars.push(v);
      inputs.push(v);
    }
  }
  const returnType: CodeType | 'void' = outParams.length && ch.chance(0.3) ? 'void' : ch.pick(types);
  if (returnType !== 'void') outputs.push({ name: 'out', type: returnType });
  outputs.push(...outParams);

  const entry = names.next();
  const body: string[] = [];
  const exprs = new Exprs(ch, vars, helpers, arrays);
  const signatureGeneric = returnType === 'genType' || params.some((p) => p.includes('genType'));
  // A genType local in a function without genType ports stands for float (fixture wellformed-c48132147f).
  if (ch.chance(0.4)) {
    const local = { name: names.next(), type: ch.pick(types) };
    body.push(`    ${local.type} ${local.name} = ${exprs.expr(local.type)};`);
    vars.push(local);
  }
  if (ch.chance(0.3)) {
    const acc = names.next();
    const i = names.next();
    body.push(
      `    float ${acc} = 0.0;`,
      `    for (int ${i} = 0; ${i} < ${1 + ch.int(8)}; ${i}++) {`,
      `        ${acc} += float(${i}) * ${exprs.expr('float')};`,
      '    }',
    );
    vars.push({ name: acc, type: 'float' });
  }
  if (ch.chance(0.2)) {
    const flag = names.next();
    body.push(
      `    float ${flag} = 1.0;`,
      `    if (${exprs.expr('bool')}) {`,
      `        ${flag} = ${exprs.expr('float')};`,
      '    }',
    );
    vars.push({ name: flag, type: 'float' });
  }
  for (const o of outParams) body.push(`    ${o.name} = ${exprs.expr(o.type)};`);
  if (returnType !== 'void') body.push(`    return ${exprs.expr(returnType)};`);
  lines.push(`${returnType} ${entry}(${params.join(', ')}) {`, ...body, '}');
  if (ch.chance(0.2)) lines.push('/* end */');
  return {
    code: lines.join('\n') + (ch.chance(0.7) ? '\n' : ''),
    generic: generic && signatureGeneric,
    inputs,
    outputs,
  };
}
