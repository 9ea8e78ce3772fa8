// The built-in node library as a whole: every definition (all categories, whoever wrote
// it) against its shaders/ file, the shaders/ tree's naming rules, and every function
// compiled by glslangValidator on its own.
import { beforeAll, describe, expect, it } from 'vitest';
import { categories, libraryNodes } from '../../src/nodes/library';
import { definitionPorts, functionName, type InputPort } from '../../src/nodes/ports';
import { parseFunctions } from '../../src/nodes/signature';
import { shaderFunctionName } from '../../src/nodes/shaderFunction';
import type { NodeDefinition } from '../../src/nodes/types';
import type { ParamValue, RampValue } from '../../src/graph/types';
import { GLSL_BUILTIN_FUNCTIONS, GLSL_KEYWORDS } from './libraryGlslNames';
import { excerpt, libraryUnit, readShaderTree, validateFragment } from './libraryGlslUnit';
import { requireGlslang } from '../support/requireTools';

const tree = readShaderTree();
// Files whose header does not state a range yet, by owner's decision pending: the graph
// output returns its colour input unchanged. Remove an entry once its header says it.
const HEADER_WITHOUT_RANGE: ReadonlySet<string> = new Set(['output/surface']);
const basename = (path: string): string => path.slice(path.lastIndexOf('/') + 1);
// A node's file is named after its node type (checked in shaderFunction.test.ts), a helper's
// after its function: what each file must define.
const nodeShaders: ReadonlySet<string> = new Set(libraryNodes.map((d) => d.shader));
const fnOf = (path: string): string => (nodeShaders.has(path) ? shaderFunctionName(path) : basename(path));
const isNumberArray = (v: ParamValue, n: number): boolean =>
  Array.isArray(v) && v.length === n && v.every((x) => typeof x === 'number' && Number.isFinite(x));

/** The leading comment of a shader file, or '' when the file does not start with one. */
function headerComment(text: string): string {
  const m = /^\s*((?:\/\/[^\n]*\n\s*)+|\/\*[\s\S]*?\*\/)/.exec(text);
  return m ? m[1] : '';
}

function isRamp(v: ParamValue): v is RampValue {
  return typeof v === 'object' && !Array.isArray(v) && 'stops' in v;
}

/** Why a default does not fit its port, or null when it does. */
function defaultProblem(port: InputPort): string | null {
  const v = port.default;
  switch (port.type) {
    case 'float':
      return typeof v === 'number' && Number.isFinite(v) ? null : 'a finite number';
    case 'genType':
      // Resolved per instance; an unconnected generic input splats a scalar default.
      return typeof v === 'number' && Number.isFinite(v) ? null : 'a number (splatted to the resolved genType)';
    case 'int':
      return typeof v === 'number' && Number.isInteger(v) ? null : 'an integer';
    case 'bool':
      return typeof v === 'boolean' ? null : 'a boolean';
    case 'vec2':
    case 'vec3':
    case 'vec4':
      return isNumberArray(v, Number(port.type[3])) ? null : `${port.type[3]} numbers`;
    case 'float[16]':
      return isNumberArray(v, 16) ? null : '16 numbers';
    case 'vec4[16]':
      return isNumberArray(v, 64) ? null : '64 numbers';
    case 'ramp': {
      if (!isRamp(v)) return 'a RampValue';
      const ok =
        v.stops.length >= 1 &&
        v.stops.length <= 16 &&
        ['linear', 'constant', 'smooth'].includes(v.interpolation) &&
        v.stops.every((s) => s.pos >= 0 && s.pos <= 1 && isNumberArray(s.color, 4));
      return ok ? null : '1 to 16 stops with positions in [0, 1] and RGBA colours';
    }
  }
}

function specProblems(def: NodeDefinition, port: InputPort): string[] {
  const s = port.spec;
  const out: string[] = [];
  const where = `${def.type} input ${port.name}`;
  if (s.min !== undefined && s.max !== undefined && s.min > s.max) out.push(`${where}: min > max`);
  if (s.softMin !== undefined && s.softMax !== undefined && s.softMin > s.softMax)
    out.push(`${where}: softMin > softMax`);
  if (typeof port.default === 'number') {
    if (s.min !== undefined && port.default < s.min) out.push(`${where}: default below min`);
    if (s.max !== undefined && port.default > s.max) out.push(`${where}: default above max`);
  }
  if (s.widget === 'enum') {
    if (port.type !== 'int') out.push(`${where}: an enum must be an int parameter, is ${port.type}`);
    if (!s.options?.length) out.push(`${where}: an enum needs options`);
    else if (!s.options.some((o) => o.value === port.default)) out.push(`${where}: default is not one of the options`);
    if (s.options && new Set(s.options.map((o) => o.value)).size !== s.options.length)
      out.push(`${where}: duplicate option values`);
  }
  if (s.widget === 'color' && port.type !== 'vec4' && port.type !== 'vec3')
    out.push(`${where}: a colour widget needs vec3/vec4, is ${port.type}`);
  return out;
}

describe('library definitions', () => {
  it('has unique types, in palette (category) order', () => {
    const types = libraryNodes.map((d) => d.type);
    expect(new Set(types).size).toBe(types.length);
    const order = categories.map((c) => c.id);
    const indices = libraryNodes.map((d) => order.indexOf(d.category));
    expect(indices.every((i) => i >= 0)).toBe(true);
    expect([...indices].sort((a, b) => a - b)).toEqual(indices);
  });

  it('covers every category this library delivers', () => {
    for (const c of ['input', 'math', 'vector', 'coord', 'pattern', 'color', 'output'] as const) {
      expect(libraryNodes.filter((d) => d.category === c).length, c).toBeGreaterThan(0);
    }
  });

  describe.each(libraryNodes.map((d) => [d.type, d] as const))('%s', (_type, def) => {
    const text = tree.get(def.shader) ?? '';
    const name = functionName(def);

    it('is typed category/name with a title, description and keywords', () => {
      expect(def.type).toMatch(/^[a-z]+\/[a-z0-9_]+$/);
      expect(def.type.split('/')[0]).toBe(def.category);
      expect(def.title.trim()).not.toBe('');
      expect(def.description.trim()).not.toBe('');
      expect(def.keywords.every((k) => k.trim() !== '')).toBe(true);
    });

    it('has a shader file defining exactly its function', () => {
      expect(tree.has(def.shader), `shaders/${def.shader}.glsl`).toBe(true);
      const parsed = parseFunctions(text);
      expect(parsed.ok, parsed.ok ? '' : parsed.error.message).toBe(true);
      if (parsed.ok) expect(parsed.functions.map((f) => f.name)).toEqual([name]);
    });

    it('has a header comment naming the function and its range, and no mediump/lowp', () => {
      const header = headerComment(text);
      expect(header, 'header comment').not.toBe('');
      expect(header).toContain(name);
      if (!HEADER_WITHOUT_RANGE.has(def.shader)) expect(header).toMatch(/range/i);
      expect(text.replace(/\/\/[^\n]*|\/\*[\s\S]*?\*\//g, '')).not.toMatch(/\b(mediump|lowp)\b/);
    });

    it('has its signature found at the function header, not in a comment', () => {
      // ports.ts finds genType positions by scanning the text for "<type> name(".
      const m = new RegExp(`(\\w+)\\s+${name}\\s*\\(`).exec(text);
      expect(m).not.toBeNull();
      expect(m!.index).toBeGreaterThanOrEqual(headerComment(text).length - 1);
    });

    it('has input specs for real parameters, with defaults of the right shape', () => {
      const ports = definitionPorts(def);
      const inputNames = ports.inputs.map((p) => p.name);
      for (const key of Object.keys(def.inputs ?? {})) expect(inputNames, `spec "${key}"`).toContain(key);
      const problems: string[] = [];
      for (const port of ports.inputs) {
        const want = defaultProblem(port);
        if (want)
          problems.push(
            `${def.type} input ${port.name} (${port.type}): default ${JSON.stringify(port.default)} should be ${want}`,
          );
        problems.push(...specProblems(def, port));
      }
      expect(problems).toEqual([]);
      expect(ports.outputs.length).toBeGreaterThan(0);
    });

    it('has settings that bind identifiers of its text to library functions', () => {
      for (const s of def.settings ?? []) {
        expect(s.options.map((o) => o.value)).toContain(s.default);
        for (const o of s.options) {
          for (const [from, to] of Object.entries(o.bind)) {
            expect(text, `${s.name}=${o.value}: ${from}`).toMatch(new RegExp(`\\b${from}\\b`));
            // A bound callee may be another engineer's function still being written: then it
            // must at least be a legal, non-built-in name.
            expect(GLSL_BUILTIN_FUNCTIONS.has(to) || GLSL_KEYWORDS.has(to)).toBe(false);
          }
        }
      }
    });
  });
});

/** The shader interface and prelude names (compiler/types.ts, assemble.ts), which no library function may take. */
const INTERFACE_NAMES: ReadonlySet<string> = new Set([
  'tg_position',
  'tg_normal',
  'tg_uv',
  'tg_time',
  'tg_fragColor',
  'tg_footprint',
  'tg_pixel_dx',
  'tg_pixel_dy',
  'tg_main',
  'tg_displacement',
]);

describe('shaders/ tree', () => {
  it('defines one function per file (a helper file named like it), unique across the tree', () => {
    const problems: string[] = [];
    const owner = new Map<string, string>();
    for (const [path, text] of tree) {
      const parsed = parseFunctions(text);
      if (!parsed.ok) {
        problems.push(`shaders/${path}.glsl:${parsed.error.line}: ${parsed.error.message}`);
        continue;
      }
      const names = parsed.functions.map((f) => f.name);
      if (names.length !== 1 || names[0] !== fnOf(path))
        problems.push(`shaders/${path}.glsl defines [${names.join(', ')}], should define only ${fnOf(path)}`);
      for (const n of names) {
        const other = owner.get(n);
        if (other) problems.push(`function ${n} is defined in shaders/${other}.glsl and shaders/${path}.glsl`);
        owner.set(n, path);
      }
    }
    expect(problems).toEqual([]);
  });

  it('uses no GLSL built-in, keyword or reserved name for a function', () => {
    const bad = [...tree.keys()]
      .map(fnOf)
      .filter(
        (n) => GLSL_BUILTIN_FUNCTIONS.has(n) || GLSL_KEYWORDS.has(n) || /^gl_|__/.test(n) || INTERFACE_NAMES.has(n),
      );
    expect(bad).toEqual([]);
  });

  it('prefixes helpers with tg_ (the prefix code nodes may not use for names of their own), and only helpers', () => {
    // A helper is a function no node runs and no setting binds: callees such as the hash.
    // Bare names like pcg3d could clash with a function in the code that links the output.
    const named = new Set([
      ...libraryNodes.map((d) => shaderFunctionName(d.shader)),
      ...libraryNodes.flatMap((d) =>
        (d.settings ?? []).flatMap((s) => s.options.flatMap((o) => Object.values(o.bind))),
      ),
    ]);
    const wrong = [...tree.keys()].map(fnOf).filter((n) => named.has(n) === n.startsWith('tg_'));
    expect(wrong).toEqual([]);
    expect([...tree.keys()].map(fnOf)).toContain('tg_pcg3d');
  });

  it('the name lists hold what they must (the checks above can fail)', () => {
    for (const n of ['sin', 'mod', 'smoothstep', 'fwidth', 'noise3']) expect(GLSL_BUILTIN_FUNCTIONS.has(n)).toBe(true);
    for (const n of ['flat', 'sample', 'input', 'output', 'filter']) expect(GLSL_KEYWORDS.has(n)).toBe(true);
  });
});

describe('glslangValidator', () => {
  beforeAll(() => {
    requireGlslang();
  });
  // Each definition's function with its callees; helper files are checked as callees.
  // Settings options whose callee has not landed yet are left out.
  const units: [string, string][] = [];
  const names = new Set([...tree.keys()].map(fnOf));
  for (const def of libraryNodes) {
    if (!tree.has(def.shader)) continue; // reported by 'has a shader file'
    const choices = (def.settings ?? []).flatMap((s) =>
      s.options.map((o) => [`${s.name}=${o.value}`, o.bind] as const),
    );
    if (choices.length === 0) units.push([def.type, libraryUnit(tree, def.shader)]);
    for (const [label, bind] of choices) {
      if (Object.values(bind).every((fn) => names.has(fn)))
        units.push([`${def.type} (${label})`, libraryUnit(tree, def.shader, bind)]);
    }
  }

  it.each(units)('compiles %s with every genType', (_label, source) => {
    const r = validateFragment(source);
    expect(r.ok, `${r.log}\n${excerpt(source, r.log)}`).toBe(true);
  });

  it('rejects a broken function (the check can fail)', () => {
    const broken = new Map([
      ['math/broken', '// broken: no. Range: none.\nfloat broken(float x) { return x + vec2(1.0); }\n'],
    ]);
    expect(validateFragment(libraryUnit(broken, 'math/broken')).ok).toBe(false);
  });
});
