/**
 * Migration of older formats to the current one ("texgraph/1"). Each known version has
 * one step to the next; a file without a format or from a newer version is an error that
 * says what to do. See legacyV0.ts for the "texgraph/0" shape.
 */
import * as v from 'valibot';
import type { Diagnostic } from './diagnostic';
import { FORMAT } from './types';
import { describeValue } from './describeValue';
import { atPath } from './jsonPath';
import { issuesToDiagnostics } from './schemaIssues';
import { LegacyV0Schema, type LegacyV0Document } from './legacyV0';

/** The raw current-format value (not yet validated) with notes about what changed, or why it cannot be read. */
export type MigrateResult =
  | { readonly ok: true; readonly value: unknown; readonly diagnostics: Diagnostic[] }
  | { readonly ok: false; readonly diagnostics: Diagnostic[] };

const CURRENT_VERSION = Number(FORMAT.slice('texgraph/'.length));
const FORMAT_PATTERN = /^texgraph\/(0|[1-9][0-9]{0,8})$/;

/** Brings a raw parsed document to the current format; never throws. */
export function migrate(raw: unknown): MigrateResult {
  const error = (code: string, message: string, jsonPath: (string | number)[] = []): MigrateResult => ({
    ok: false,
    diagnostics: [{ severity: 'error', code, message: atPath(jsonPath, message), jsonPath }],
  });
  if (typeof raw !== 'object' || raw === null || Array.isArray(raw)) {
    return error(
      'not-a-document',
      `expected a texgraph document (a JSON object with "format": "${FORMAT}"), got ${describeValue(raw)}`,
    );
  }
  const format = (raw as Record<string, unknown>).format;
  if (format === undefined)
    return error(
      'format-missing',
      `this is not a texgraph document: it has no "format"; a texgraph file starts with { "format": "${FORMAT}", ... }`,
    );
  const match = typeof format === 'string' ? FORMAT_PATTERN.exec(format) : null;
  if (match === null)
    return error(
      'format-unknown',
      `unknown format ${describeValue(format)}: this version of texgraph reads "texgraph/0" to "${FORMAT}"`,
      ['format'],
    );
  const version = Number(match[1]);
  if (version > CURRENT_VERSION) {
    return error(
      'format-newer',
      `this file is ${format}, newer than this version of texgraph (${FORMAT}): update texgraph to open it`,
      ['format'],
    );
  }
  if (version === CURRENT_VERSION) return { ok: true, value: raw, diagnostics: [] };
  // version 0; later versions add their steps here, each taking the previous one's output.
  const parsed = v.safeParse(LegacyV0Schema, raw, { abortEarly: false });
  if (!parsed.success) return { ok: false, diagnostics: issuesToDiagnostics(parsed.issues) };
  const note: Diagnostic = {
    severity: 'warning',
    code: 'migrated',
    message: `document: converted from texgraph/0 to ${FORMAT}; saving writes ${FORMAT} (later paths refer to the converted document)`,
    jsonPath: ['format'],
  };
  return { ok: true, value: migrateV0(parsed.output), diagnostics: [note] };
}

/** texgraph/0 -> texgraph/1: nodes keyed by id become an array, inputs become params, tuple edges get ids. */
export function migrateV0(doc: LegacyV0Document): unknown {
  const nodes = Object.entries(doc.nodes).map(([id, n]) => ({
    id,
    type: n.type,
    ...(n.label !== undefined ? { label: n.label } : {}),
    ...(n.color !== undefined ? { color: n.color } : {}),
    position: [n.pos.x, n.pos.y],
    params: n.inputs ?? {},
    ...(n.settings !== undefined ? { settings: n.settings } : {}),
    ...(n.code !== undefined ? { code: n.code } : {}),
  }));
  const edges = doc.edges.map(([fromNode, fromPort, toNode, toPort], i) => ({
    id: `e${i + 1}`,
    from: { node: fromNode, port: fromPort },
    to: { node: toNode, port: toPort },
  }));
  return {
    format: FORMAT,
    ...(doc.name !== undefined ? { name: doc.name } : {}),
    nodes,
    edges,
    groups: {},
    ...(doc.view !== undefined ? { view: doc.view } : {}),
  };
}
