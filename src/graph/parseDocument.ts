/**
 * Reading a document: JSON text (or an already parsed value) -> migration -> schema ->
 * semantic checks. Every problem found is returned, each with a JSON path and a message
 * that says how to fix it; nothing throws, whatever the input.
 */
import * as v from 'valibot';
import type { Diagnostic } from './diagnostic';
import type { GraphDocument, Scope } from './types';
import type { PortResolver } from './portResolver';
import { parseJsonText } from './parseJsonText';
import { migrate } from './migrate';
import { DocumentSchema, StrictDocumentSchema } from './schema';
import { issuesToDiagnostics, isUnknownProperty } from './schemaIssues';
import { findReservedKeys } from './reservedKeys';
import { validateDocument } from './validateDocument';

/** A node kept although its type is unknown (ParseOptions.keepUnknown): data to save unchanged, nothing to run. */
export interface Placeholder {
  readonly scope: Scope;
  readonly node: string;
}

/** The document and its warnings, or every problem that stops it from opening. */
export type ParseResult =
  | {
      readonly ok: true;
      readonly doc: GraphDocument;
      readonly diagnostics: Diagnostic[];
      /** With keepUnknown: the nodes whose type no library defines (each also has an 'unknown-node-type' warning). */
      readonly placeholders?: readonly Placeholder[];
    }
  | { readonly ok: false; readonly diagnostics: Diagnostic[] };

/** Options of parseDocument. */
export interface ParseOptions {
  /** Enables the port checks: unknown node types, missing ports, wire type mismatches, parameter types. */
  readonly resolvePorts?: PortResolver;
  /**
   * Keep nodes of unknown types (a file from a newer library or a plug-in) as placeholders
   * instead of refusing the file: their 'unknown-node-type' problems become warnings, the
   * nodes stay in the document exactly as read (so saving writes them back), and they are
   * listed in `placeholders`. The compiler reports such a node only when a target needs it.
   */
  readonly keepUnknown?: boolean;
}

/** Parses a texgraph document from JSON text or a parsed JSON value. */
export function parseDocument(input: string | unknown, options: ParseOptions = {}): ParseResult {
  try {
    return capped(parseUnsafe(input, options));
  } catch (error) {
    // A last resort for inputs no check foresaw (throwing getters, revoked proxies).
    const reason = error instanceof Error ? error.message : String(error);
    return {
      ok: false,
      diagnostics: [
        { severity: 'error', code: 'unreadable', message: `document: could not be read: ${reason}`, jsonPath: [] },
      ],
    };
  }
}

function parseUnsafe(input: unknown, options: ParseOptions): ParseResult {
  let raw = input;
  if (typeof input === 'string') {
    const text = parseJsonText(input);
    if (!text.ok) return { ok: false, diagnostics: [text.diagnostic] };
    raw = text.value;
  }
  // On the raw input, before migration, because valibot records silently drop these keys.
  const reserved = typeof input === 'string' && !mayHoldReservedKey(input) ? [] : findReservedKeys(raw);
  const migrated = migrate(raw);
  if (!migrated.ok) return { ok: false, diagnostics: [...migrated.diagnostics, ...reserved] };
  const diagnostics = [...migrated.diagnostics, ...reserved];
  const strict = v.safeParse(StrictDocumentSchema, migrated.value, { abortEarly: false });
  let doc: GraphDocument;
  if (strict.success) doc = strict.output;
  else {
    diagnostics.push(...issuesToDiagnostics(strict.issues));
    if (!strict.issues.every(isUnknownProperty)) return { ok: false, diagnostics };
    // Only unknown properties: read it again leniently, which drops them.
    const lenient = v.safeParse(DocumentSchema, migrated.value);
    if (!lenient.success) return { ok: false, diagnostics: [...diagnostics, ...issuesToDiagnostics(lenient.issues)] };
    doc = lenient.output;
  }
  if (diagnostics.some((d) => d.severity === 'error')) return { ok: false, diagnostics };
  diagnostics.push(...validateDocument(doc, options));
  if (diagnostics.some((d) => d.severity === 'error')) return { ok: false, diagnostics };
  if (!options.keepUnknown) return { ok: true, doc, diagnostics };
  return { ok: true, doc, diagnostics, placeholders: placeholdersOf(diagnostics) };
}

/** The placeholders named by unknown-type warnings (their JSON paths say the scope). */
function placeholdersOf(diagnostics: readonly Diagnostic[]): Placeholder[] {
  const out: Placeholder[] = [];
  for (const d of diagnostics) {
    if (d.code !== 'unknown-node-type' || d.severity !== 'warning' || d.node === undefined) continue;
    const path = d.jsonPath ?? [];
    out.push({ scope: path[0] === 'groups' ? { kind: 'group', id: String(path[1]) } : { kind: 'root' }, node: d.node });
  }
  return out;
}

/** The most diagnostics a parse returns: a hostile file can have a problem per node, and nobody reads 100,000 lines. */
export const MAX_DIAGNOSTICS = 1000;

/** Keeps errors before warnings up to MAX_DIAGNOSTICS (each group in document order) and says how many were left out. */
function capped(result: ParseResult): ParseResult {
  const all = result.diagnostics;
  if (all.length <= MAX_DIAGNOSTICS) return result;
  const errors = all.filter((d) => d.severity === 'error');
  const kept = new Set([...errors, ...all.filter((d) => d.severity !== 'error')].slice(0, MAX_DIAGNOSTICS - 1));
  const diagnostics = all.filter((d) => kept.has(d));
  const leftErrors = errors.length - diagnostics.filter((d) => d.severity === 'error').length;
  const left = all.length - diagnostics.length;
  diagnostics.push({
    severity: leftErrors > 0 ? 'error' : 'warning',
    code: 'more-problems',
    message: `document: ${left} more problems (${leftErrors} of them errors) are not listed; fix the ones above and open the file again to see the rest`,
    jsonPath: [],
  });
  return { ...result, diagnostics };
}

/**
 * Whether JSON text can hold a reserved key: it names one, or it has \u escapes (which
 * could spell one). Most documents do neither, and skipping the walk over every value
 * is a large part of reading a big one.
 */
function mayHoldReservedKey(text: string): boolean {
  return (
    text.includes('\\u') || text.includes('__proto__') || text.includes('constructor') || text.includes('prototype')
  );
}
