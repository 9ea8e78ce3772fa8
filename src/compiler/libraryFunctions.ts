/**
 * Library function texts ready to emit: settings bound (identifiers substituted as whole
 * tokens, the function renamed `<fn>_<option>`), genType made concrete, and the other
 * shaders/ functions the text calls (its function calls naming the functions shaders/
 * files define). Prepared texts are cached: the library does not change at run time.
 *
 * A library function called by other code (another library function or a code node)
 * rather than by a node instance gets its node definition's default options under its
 * own name (`fbm` with `basis_noise` bound to the default basis), so no setting
 * placeholder is ever left unbound; a node instance gets `<fn>_<option>` as before.
 */
import type { NodeInstance } from '../graph/types';
import { libraryNodes } from '../nodes/library';
import { shaderSources } from '../nodes/shaderSources.generated';
import type { NodeDefinition } from '../nodes/types';
import { parseFunctions } from '../nodes/signature';
import { shaderFunctionName, shaderPathsByFunction } from '../nodes/shaderFunction';

/** A library function specialised for one settings choice and one concrete genType. */
export interface LibraryFunction {
  /** Cache and emission key. */
  readonly key: string;
  /** The GLSL name to call. */
  readonly name: string;
  readonly text: string;
  /** shaders/ paths of the library functions the text calls. */
  readonly deps: readonly string[];
  /**
   * A generic file's global declarations (constant tables): emitted once however many
   * genType overloads are, since a second copy would be a redefinition.
   */
  readonly globals?: LibraryFunction;
}

/** The setting choice of an instance: option values by setting name plus the identifier bindings. */
export interface SettingsChoice {
  readonly suffix: string;
  readonly bind: Readonly<Record<string, string>>;
}

/** A setting value the instance holds that the definition does not offer. */
export interface SettingProblem {
  readonly setting: string;
  readonly message: string;
}

/** shaders/ path by the name of the function it defines. */
export function libraryFunctionPaths(): ReadonlyMap<string, string> {
  return shaderPathsByFunction();
}

/** Whether a shaders/ file is generic (uses genType). */
export function isGeneric(path: string): boolean {
  return /\bgenType\b/.test(shaderSources[path] ?? '');
}

const NO_SETTINGS: SettingsChoice = { suffix: '', bind: {} };

let defaults: Map<string, SettingsChoice> | null = null;

/** The settings a library function gets when other code calls it: its definition's default options, its name unchanged. */
export function defaultChoice(path: string): SettingsChoice {
  if (!defaults) {
    defaults = new Map();
    for (const def of libraryNodes) {
      if (!def.settings?.length || defaults.has(def.shader)) continue;
      const bind: Record<string, string> = {};
      for (const spec of def.settings) Object.assign(bind, spec.options.find((o) => o.value === spec.default)?.bind);
      defaults.set(def.shader, { suffix: '', bind });
    }
  }
  return defaults.get(path) ?? NO_SETTINGS;
}

let placeholders: Set<string> | null = null;

/** Identifiers that settings bind (`basis_noise`): placeholders, not functions anyone can call. */
export function settingPlaceholders(): ReadonlySet<string> {
  if (!placeholders) {
    placeholders = new Set();
    for (const def of libraryNodes)
      for (const spec of def.settings ?? [])
        for (const o of spec.options) for (const key of Object.keys(o.bind)) placeholders.add(key);
  }
  return placeholders;
}

// Choices by definition, then by the instance's option values (one value: itself; more: joined).
const choices = new WeakMap<NodeDefinition, Map<string, SettingsChoice>>();

/** The settings choice of an instance of `def`, or the problems with its settings (the same object for the same values). */
export function settingsChoice(def: NodeDefinition, node: NodeInstance): SettingsChoice | SettingProblem[] {
  const specs = def.settings;
  if (!specs?.length) return NO_SETTINGS;
  let key = '';
  for (let i = 0; i < specs.length; i++) {
    const value: unknown = node.settings?.[specs[i].name] ?? specs[i].default;
    if (typeof value !== 'string') return choose(def, node); // not an offered value: reported, not cached
    key = i === 0 ? value : `${key}\u0000${value}`;
  }
  let byKey = choices.get(def);
  if (!byKey) choices.set(def, (byKey = new Map()));
  const hit = byKey.get(key);
  if (hit) return hit;
  const result = choose(def, node);
  if (!Array.isArray(result)) byKey.set(key, result); // only offered values: the cache stays as small as the options
  return result;
}

function choose(def: NodeDefinition, node: NodeInstance): SettingsChoice | SettingProblem[] {
  if (!def.settings?.length) return NO_SETTINGS;
  const parts: string[] = [];
  const bind: Record<string, string> = {};
  const problems: SettingProblem[] = [];
  for (const spec of def.settings) {
    const value = node.settings?.[spec.name] ?? spec.default;
    const index = spec.options.findIndex((o) => o.value === value);
    if (index < 0) {
      problems.push({
        setting: spec.name,
        message: `setting "${spec.name}" is "${value}", which ${def.type} does not offer; choose one of ${spec.options.map((o) => o.value).join(', ')}`,
      });
      continue;
    }
    const option = spec.options[index];
    // The option value becomes part of a GLSL name; fall back to its index if it is not a plain word.
    parts.push(/^[A-Za-z0-9]+$/.test(option.value) ? option.value : `o${index}`);
    Object.assign(bind, option.bind);
  }
  return problems.length ? problems : { suffix: parts.join('_'), bind };
}

// By path, then settings suffix, then genType: no string building on the hot path.
const prepared = new Map<string, Map<string, (LibraryFunction | undefined)[]>>();
const TYPE_SLOT: Readonly<Record<string, number>> = { float: 1, vec2: 2, vec3: 3, vec4: 4, int: 5, bool: 6 };

/** The function of shaders/`path` with `choice` bound and genType set to `genType` (null: not generic). The same object for the same arguments. */
export function libraryFunction(path: string, choice: SettingsChoice, genType: string | null): LibraryFunction {
  let bySuffix = prepared.get(path);
  if (!bySuffix) prepared.set(path, (bySuffix = new Map()));
  let slots = bySuffix.get(choice.suffix);
  if (!slots) bySuffix.set(choice.suffix, (slots = []));
  const slot = genType === null ? 0 : (TYPE_SLOT[genType] ?? 0);
  let hit = slots[slot];
  if (!hit) {
    const base = choice.suffix ? `${path}|${choice.suffix}` : path;
    hit = prepare(path, choice, genType, `${base}|${genType ?? ''}`);
    slots[slot] = hit;
  }
  return hit;
}

function prepare(path: string, choice: SettingsChoice, genType: string | null, key: string): LibraryFunction {
  const fn = shaderFunctionName(path);
  const name = choice.suffix ? `${fn}_${choice.suffix}` : fn;
  const replacements: Record<string, string> = { ...choice.bind };
  if (name !== fn) replacements[fn] = name;
  if (genType !== null) replacements.genType = genType;
  const source = shaderSources[path] ?? '';
  const split = genType === null ? null : splitGlobals(path, source);
  const text = substitute(split ? split.functions : source, replacements);
  const result = { key, name, text, deps: dependencies(text, path, name) };
  if (!split) return result;
  const globals = substitute(split.globals, choice.bind);
  return {
    ...result,
    globals: { key: `${path}|${choice.suffix}|globals`, name, text: globals, deps: dependencies(globals, path, name) },
  };
}

function substitute(text: string, replacements: Readonly<Record<string, string>>): string {
  const words = Object.keys(replacements);
  const out = words.length
    ? text.replace(new RegExp(`\\b(?:${words.join('|')})\\b`, 'g'), (word) => replacements[word])
    : text;
  return out.endsWith('\n') ? out : `${out}\n`;
}

function dependencies(text: string, path: string, name: string): string[] {
  const paths = libraryFunctionPaths();
  const deps = new Set<string>();
  for (const call of calledNames(text)) {
    const dep = paths.get(call);
    if (dep !== undefined && dep !== path && call !== name) deps.add(dep);
  }
  return [...deps].sort();
}

/**
 * Names followed by `(` outside comments and not after a `.`: the functions a library text
 * calls. The library is reviewed code in which no variable is called, so this equals the
 * parser's function calls (a test checks every file and setting), at a tiny fraction of a
 * parse: the first compile of a graph no longer parses each library file it uses (about
 * half a second at start-up on a slow machine). Code nodes, which are user text, go
 * through the parser (codeNames.ts).
 */
export function calledNames(text: string): Set<string> {
  const code = text.replace(/\/\*[\s\S]*?\*\//g, ' ').replace(/\/\/[^\n]*/g, ' ');
  const names = new Set<string>();
  for (const m of code.matchAll(/(?<![.\w])([A-Za-z_]\w*)\s*\(/g)) names.add(m[1]);
  return names;
}

const reads = new Map<string, string | null>();
const INTERFACE_READ = /\btg_(?:position|normal|uv|time)\b/;

/** The shader input (tg_position, tg_uv, tg_normal, tg_time) shaders/`path` reads, itself or through what it calls; null when none. */
export function interfaceRead(path: string): string | null {
  let hit = reads.get(path);
  if (hit !== undefined) return hit;
  reads.set(path, null); // the library has no call cycles; this only stops a broken one
  const source = shaderSources[path] ?? '';
  hit = INTERFACE_READ.exec(source.replace(/\/\*[\s\S]*?\*\//g, ' ').replace(/\/\/[^\n]*/g, ' '))?.[0] ?? null;
  if (hit === null) {
    for (const dep of libraryFunction(path, defaultChoice(path), isGeneric(path) ? 'float' : null).deps) {
      hit = interfaceRead(dep);
      if (hit !== null) break;
    }
  }
  reads.set(path, hit);
  return hit;
}

const splits = new Map<string, { readonly globals: string; readonly functions: string } | null>();

/** A generic file's text split into its global declarations and its functions; null when it has no globals. */
function splitGlobals(path: string, source: string): { readonly globals: string; readonly functions: string } | null {
  if (splits.has(path)) return splits.get(path) ?? null;
  let result: { globals: string; functions: string } | null = null;
  const parsed = parseFunctions(source); // offsets match the source: genType is swapped for a same-length name
  if (parsed.ok && parsed.program.program.some((st) => st.type !== 'function')) {
    const first = parsed.program.program[0]?.location?.start.offset ?? 0;
    result = { globals: source.slice(0, first), functions: '' };
    for (const statement of parsed.program.program) {
      const text = source.slice(statement.location?.start.offset ?? 0, statement.location?.end.offset ?? 0);
      if (statement.type === 'function') result.functions += text;
      else result.globals += text;
    }
  }
  splits.set(path, result);
  return result;
}
