/** The errors a node shows: its own (the compiler's and the GLSL driver's) and, on a group node, the first of the nodes inside. */
import type { Diagnostic } from '../graph/diagnostic';
import type { NodeDiagnostics } from '../session/NodeDiagnostics';
import type { ScopePath } from './scopes/scopePath';

export function errorsShownOn(diagnostics: NodeDiagnostics, node: string, path: ScopePath): readonly Diagnostic[] {
  const own = diagnostics.errorsOf(path, node);
  const d = diagnostics.firstInside([...path, node]);
  if (!d) return own;
  return [
    ...own,
    {
      severity: 'error',
      code: 'inside-group',
      message: `inside the group, node "${d.node ?? ''}": ${d.message}`,
      ...(d.node !== undefined ? { node: d.node } : {}),
    },
  ];
}
