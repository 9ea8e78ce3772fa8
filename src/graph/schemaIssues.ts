/** Valibot issues -> diagnostics with JSON paths. */
import type * as v from 'valibot';
import type { Diagnostic } from './diagnostic';
import { atPath, type JsonPath } from './jsonPath';

/** The JSON path of an issue. */
export function issuePath(issue: v.BaseIssue<unknown>): JsonPath {
  return (issue.path ?? []).map((item) => (typeof item.key === 'number' ? item.key : String(item.key)));
}

/** Whether an issue only reports a property the schema does not know (a warning, not an error). */
export function isUnknownProperty(issue: v.BaseIssue<unknown>): boolean {
  return issue.type === 'strict_object' && issue.expected === 'never';
}

/** Diagnostics for schema issues; unknown properties become warnings. */
export function issuesToDiagnostics(issues: readonly v.BaseIssue<unknown>[], pathPrefix: JsonPath = []): Diagnostic[] {
  return issues.map((issue) => {
    const jsonPath = [...pathPrefix, ...issuePath(issue)];
    if (isUnknownProperty(issue)) {
      return {
        severity: 'warning',
        code: 'unknown-property',
        message: atPath(jsonPath, 'unknown property, ignored: check its spelling'),
        jsonPath,
      };
    }
    return { severity: 'error', code: 'schema', message: atPath(jsonPath, issue.message), jsonPath };
  });
}
