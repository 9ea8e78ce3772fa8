/**
 * The untrusted-code notice: a graph from a share link, a file or a paste that holds GLSL
 * code nodes says so before any of that code runs (CodeGate holds it back), with Review
 * code (frames the first code node so its code can be read; the code overlay needs no GPU)
 * and Run code. The user's own graphs (autosave, examples, New) are trusted.
 */
import type { GroupDefinition, NodeInstance } from '../graph/types';
import type { Editor } from '../editor/Editor';
import { codeNodesOf, type CodeNodeRef } from './codeNodes';
import type { CodeGate } from './CodeGate';
import type { Notices } from './Notices';

/** The notice's id (tests look for [data-notice=code]). */
export const CODE_NOTICE = 'code';

/** Trust decisions for one app. */
export class CodeTrust {
  constructor(
    private readonly gate: CodeGate,
    private readonly notices: Notices,
    private readonly editor: () => Editor,
    /** Makes the previews compile again (after Run code). */
    private readonly recompile: () => void,
  ) {}

  /**
   * Before `doc` from someone else reaches the previews: holds its code back and shows the
   * notice (`what` begins its sentence; `only` picks the code nodes that count); false when it has none.
   */
  untrusted(
    doc: { readonly nodes: readonly NodeInstance[]; readonly groups?: Readonly<Record<string, GroupDefinition>> },
    what = 'This graph contains',
    only: (ref: CodeNodeRef) => boolean = () => true,
  ): boolean {
    const code = codeNodesOf(doc).filter(only);
    if (code.length === 0) return false;
    this.gate.hold();
    const labels =
      code
        .slice(0, 5)
        .map((c) => c.label)
        .join(', ') + (code.length > 5 ? ` and ${code.length - 5} more` : '');
    this.notices.show({
      id: CODE_NOTICE,
      kind: 'warning',
      message: `${what} ${code.length} GLSL code node${code.length > 1 ? 's' : ''}: ${labels}. Their code has not run.`,
      actions: [
        { label: 'Review code', keepOpen: true, run: () => this.review() },
        { label: 'Run code', primary: true, run: () => this.run() },
      ],
      closable: false,
    });
    return true;
  }

  /** The document is the user's own (autosave, example, New): code runs. */
  trusted(): void {
    if (this.gate.holding) this.run();
  }

  /** Whether code is held back now. */
  get holding(): boolean {
    return this.gate.holding;
  }

  /** Frames the first code node that is on a graph (a group's definition without an instance cannot be shown). */
  review(): void {
    const ed = this.editor();
    const first = codeNodesOf(ed.doc).find((c) => c.path !== null);
    if (!first || first.path === null)
      return ed.notify(
        'The code nodes are inside group definitions with no instance: save the file and read it in a text editor',
        'info',
      );
    ed.setSelection([first.node], first.node, first.path);
    ed.view.zoomToCode(first.node, true, first.path);
  }

  /** The user agreed: code runs, the previews compile again. */
  run(): void {
    this.gate.release();
    this.notices.close(CODE_NOTICE);
    this.recompile();
  }
}
