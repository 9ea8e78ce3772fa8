/** `--target [GROUP/...]NODE[:PORT]` as a CompileTarget. */
import type { CompileTarget } from '../compiler/types';
import { ID_PATTERN } from '../graph/types';
import { usageError } from './exitCodes';

/** Parses a target: node ids (group instances first, '/'-separated) and an optional output port after ':'. */
export function parseTarget(text: string | undefined, command: string): CompileTarget {
  if (text === undefined || text === 'output') return { kind: 'output' };
  const [where, port, extra] = text.split(':');
  const ids = where.split('/');
  if (
    extra !== undefined ||
    !ids.every((id) => ID_PATTERN.test(id)) ||
    (port !== undefined && !/^[A-Za-z_][A-Za-z0-9_]*$/.test(port))
  ) {
    throw usageError(
      `--target must be NODE, NODE:PORT or GROUP/NODE[:PORT] with node ids from the graph (e.g. --target fbm1:out), got "${text}"`,
      command,
    );
  }
  const node = ids[ids.length - 1];
  return { kind: 'node', node, ...(port ? { port } : {}), ...(ids.length > 1 ? { path: ids.slice(0, -1) } : {}) };
}
