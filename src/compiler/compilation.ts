/**
 * The state of one compile: diagnostics, the function blocks emitted so far (each once,
 * dependencies before their users), and the uniforms with their bindings. Emission only
 * appends, so the order of everything follows the deterministic walk of the graph.
 */
import type { Diagnostic } from '../graph/diagnostic';
import type { GraphDocument, PortType } from '../graph/types';
import { analyseCode, renamedCode } from './codeNode';
import {
  defaultChoice,
  isGeneric,
  libraryFunction,
  type LibraryFunction,
  type SettingsChoice,
} from './libraryFunctions';
import type { CompileStage, NodeLineRange, UniformBinding } from './types';

/** A line range of a block, relative to the block's first line (0-based, inclusive). */
export type BlockRange = Omit<NodeLineRange, 'start' | 'end'> & { readonly start: number; readonly end: number };

/** A global piece of source: one library function, one code node's functions or one group function. */
export interface Block {
  readonly lines: readonly string[];
  readonly ranges: BlockRange[];
}

/** Who asked for a function: the first user is where a library error is shown. */
export interface User {
  readonly path: readonly string[];
  readonly node: string;
}

/** A group definition's emitted function. */
export interface GroupFunction {
  readonly name: string;
}

const ALL_TYPES: readonly PortType[] = ['float', 'vec2', 'vec3', 'vec4'];

export class Compilation {
  readonly diagnostics: Diagnostic[] = [];
  readonly blocks: Block[] = [];
  /** Uniforms in declaration order, each once (shared uniforms keep their first binding's instance path). */
  readonly uniforms: UniformBinding[] = [];
  /** The uniform name prefix of each typed node and the names declared for it, by input slot (emitScope.ts). */
  readonly uniformSlots = new Map<object, { readonly prefix: string; readonly names: (string | undefined)[] }>();
  private readonly libraryEmitted = new Set<LibraryFunction>();
  private readonly libraryKeys = new Set<string>();
  private readonly codeBlocks = new Map<string, { readonly k: number; readonly block: Block }>();

  constructor(
    readonly doc: GraphDocument,
    readonly stage: CompileStage,
  ) {}

  /** Emits a library function (and its dependencies) once; returns the name to call. */
  library(path: string, choice: SettingsChoice, genType: PortType | null, user: User): string {
    const fn = libraryFunction(path, choice, genType);
    if (this.libraryEmitted.has(fn)) return fn.name;
    this.libraryEmitted.add(fn);
    if (fn.globals && !this.libraryKeys.has(fn.globals.key)) {
      this.libraryKeys.add(fn.globals.key);
      this.dependencies(fn.globals.deps, null, user);
      const lines = splitLines(fn.globals.text);
      this.blocks.push({
        lines,
        ranges: [{ kind: 'library', path: user.path, node: user.node, start: 0, end: lines.length - 1 }],
      });
    }
    this.dependencies(fn.deps, genType, user);
    const lines = splitLines(fn.text);
    this.blocks.push({
      lines,
      ranges: [{ kind: 'library', path: user.path, node: user.node, start: 0, end: lines.length - 1 }],
    });
    return fn.name;
  }

  /**
   * Library functions called by emitted text. A generic dependency is emitted for the
   * caller's genType, or for every type when the caller is not generic (its argument types
   * are not known without type-checking its body; GLSL overloading picks the right one).
   * A dependency with settings gets its definition's defaults (libraryFunctions.ts).
   */
  dependencies(deps: readonly string[], genType: PortType | null, user: User): void {
    for (const dep of deps) {
      const choice = defaultChoice(dep);
      if (!isGeneric(dep)) this.library(dep, choice, null, user);
      else for (const t of genType !== null ? [genType] : ALL_TYPES) this.library(dep, choice, t, user);
    }
  }

  /** Emits a code node's functions once per distinct text and genType; returns the entry point's name. */
  code(code: string, genType: PortType | null, user: User): string {
    const analysis = analyseCode(code);
    if (!analysis.ok) throw new Error('code() called on code that failed analysis'); // typecheck rejects it first
    const key = `${genType ?? ''}|${code}`;
    const entry = analysis.defined.indexOf(analysis.entry.name);
    let hit = this.codeBlocks.get(key);
    if (!hit) {
      const k = this.codeBlocks.size;
      this.dependencies(analysis.libraryCalls, genType, user);
      const lines = splitLines(renamedCode(code, k, genType));
      hit = { k, block: { lines, ranges: [] } };
      this.codeBlocks.set(key, hit);
      this.blocks.push(hit.block);
    }
    const { block } = hit;
    block.ranges.push({
      kind: 'code',
      path: user.path,
      node: user.node,
      start: 0,
      end: block.lines.length - 1,
      codeLine: 1,
      names: Object.fromEntries(analysis.defined.map((name, i) => [`c${hit.k}_${i}`, name])),
    });
    return `c${hit.k}_${entry}`;
  }

  /** Reports an error. */
  error(d: Omit<Diagnostic, 'severity'>): void {
    // Absent rather than undefined fields, so diagnostics compare and serialise cleanly.
    const clean = Object.fromEntries(Object.entries(d).filter(([, v]) => v !== undefined)) as Omit<
      Diagnostic,
      'severity'
    >;
    this.diagnostics.push({ severity: 'error', ...clean });
  }

  /** Set by compile(): emits (once) the function of a group definition. */
  groupFunction: (group: string, instancePath: readonly string[]) => GroupFunction | null = () => null;
}

/** Lines of a text that ends with a newline (the last, empty piece dropped). */
export function splitLines(text: string): string[] {
  const lines = text.split('\n');
  if (lines.length > 1 && lines[lines.length - 1] === '') lines.pop();
  return lines;
}
