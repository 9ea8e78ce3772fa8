/**
 * Shader info logs -> diagnostics on the nodes that caused them, using the compile
 * result's nodeLines. Understands glslang/ANGLE ("ERROR: 0:57: 'x' : undeclared
 * identifier") and Mesa ("0:57(12): error: `x' undeclared").
 */
import type { Diagnostic } from '../graph/diagnostic';
import type { CompileResult, NodeLineRange } from './types';

/** One message of an info log, at a 1-based source line (0: none given). */
export interface GlslLogEntry {
  readonly severity: 'error' | 'warning';
  readonly line: number;
  readonly message: string;
}

/** Parses an info log in glslang/ANGLE or Mesa format. Unlocated lines other than summaries become line-0 entries. */
export function parseGlslLog(log: string): GlslLogEntry[] {
  const entries: GlslLogEntry[] = [];
  for (const raw of log.split('\n')) {
    const line = raw.trim();
    if (!line) continue;
    const khronos = /^(ERROR|WARNING):\s*\d+:(\d+):\s*(.*)$/.exec(line);
    if (khronos) {
      if (/^'' : compilation terminated/.test(khronos[3])) continue;
      entries.push({
        severity: khronos[1] === 'ERROR' ? 'error' : 'warning',
        line: Number(khronos[2]),
        message: khronos[3].trim(),
      });
      continue;
    }
    const mesa = /^\d+:(\d+)\(\d+\):\s*(error|warning):\s*(.*)$/.exec(line);
    if (mesa) {
      entries.push({
        severity: mesa[2] === 'error' ? 'error' : 'warning',
        line: Number(mesa[1]),
        message: mesa[3].trim(),
      });
      continue;
    }
    if (/^ERROR:/.test(line) && !/compilation errors?\.|No code generated/.test(line)) {
      entries.push({ severity: 'error', line: 0, message: line.replace(/^ERROR:\s*/, '') });
    }
  }
  return entries;
}

// A code node's own text is the most precise place; a group function the least.
const PRIORITY: Readonly<Record<NodeLineRange['kind'], number>> = { code: 0, call: 1, library: 2, group: 3 };

/** The node range a source line belongs to (the innermost when ranges nest). */
export function rangeAt(nodeLines: readonly NodeLineRange[], line: number): NodeLineRange | undefined {
  let best: NodeLineRange | undefined;
  for (const r of nodeLines) {
    if (line < r.start || line > r.end) continue;
    if (
      !best ||
      PRIORITY[r.kind] < PRIORITY[best.kind] ||
      (PRIORITY[r.kind] === PRIORITY[best.kind] && r.end - r.start < best.end - best.start)
    )
      best = r;
  }
  return best;
}

/** Turns a driver or glslang info log into diagnostics on nodes (and lines of code nodes' own code). */
export function mapGlslLog(log: string, result: Pick<CompileResult, 'nodeLines'>): Diagnostic[] {
  const names = codeNames(result.nodeLines);
  return parseGlslLog(log).map((logged) => {
    const entry = { ...logged, message: logged.message.replace(/\bc\d+_\d+\b/g, (n) => names.get(n) ?? n) };
    const range = entry.line > 0 ? rangeAt(result.nodeLines, entry.line) : undefined;
    if (!range) {
      return {
        severity: entry.severity,
        code: 'glsl',
        message: entry.line > 0 ? `generated shader line ${entry.line}: ${entry.message}` : entry.message,
        ...(entry.line > 0 ? { line: entry.line } : {}),
      };
    }
    const where =
      range.kind === 'code'
        ? 'in its code'
        : range.kind === 'call'
          ? 'where the node is called'
          : range.kind === 'library'
            ? 'in its library function'
            : 'in its group function';
    if (range.kind === 'code') {
      const line = (range.codeLine ?? 1) + entry.line - range.start;
      return {
        severity: entry.severity,
        code: 'glsl',
        node: range.node,
        path: range.path,
        line,
        message: `line ${line} of the node's code: ${entry.message}`,
      };
    }
    return {
      severity: entry.severity,
      code: 'glsl',
      node: range.node,
      path: range.path,
      line: entry.line,
      message: `${where} (generated line ${entry.line}): ${entry.message}`,
    };
  });
}

/** The generated names of code nodes' functions (c0_1) -> the names their authors wrote. */
function codeNames(nodeLines: readonly NodeLineRange[]): Map<string, string> {
  const names = new Map<string, string>();
  for (const r of nodeLines) for (const [generated, name] of Object.entries(r.names ?? {})) names.set(generated, name);
  return names;
}
