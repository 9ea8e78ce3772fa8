/**
 * The page's entry point: restore the autosaved graph (else the marble example), start the
 * app, then open a shared link if the URL holds one. An autosave that does not open is set
 * aside before anything can save over it, and the app says why it did not open.
 */
import './styles.css';
import { App, startingDocument } from './App';
import { Autosave, recordText, type RecoveredRecord } from './autosave';
import { diagnosticLines } from './diagnosticList';
import { readDocument } from './readDocument';
import { decodeShareHash } from './shareLink';
import type { ParseResult } from '../graph/parseDocument';
import type { GraphDocument } from '../graph/types';

/** What start-up found in the autosave. */
type Restored =
  | { readonly kind: 'none' }
  | { readonly kind: 'ok'; readonly doc: GraphDocument; readonly result: ParseResult; readonly codeHeld: boolean }
  | { readonly kind: 'kept'; readonly record: RecoveredRecord }
  | { readonly kind: 'unkept'; readonly text: string; readonly problems: readonly string[]; readonly reason: string };

async function restore(autosave: Autosave): Promise<Restored> {
  const found = await autosave.read();
  if (found.kind === 'none') return { kind: 'none' };
  let problems: string[];
  let record: unknown = null;
  if (found.kind === 'unreadable')
    problems = [`(autosave): the browser could not read the autosaved state (${found.message})`];
  else {
    record = found.value;
    const saved = record as { doc?: unknown; view?: unknown; codeHeld?: unknown } | null;
    const result = saved && typeof saved === 'object' && 'doc' in saved ? readDocument(saved.doc) : null;
    if (result?.ok) {
      const view = saved?.view as GraphDocument['view'];
      return {
        kind: 'ok',
        doc: view ? { ...result.doc, view } : result.doc,
        result,
        codeHeld: saved?.codeHeld === true,
      };
    }
    problems = result ? diagnosticLines(result.diagnostics) : ['(autosave): the autosaved record holds no document'];
  }
  // never lose it: set it aside before the app exists (and so before its first save)
  try {
    return { kind: 'kept', record: await autosave.quarantine(record, problems) };
  } catch (e) {
    autosave.paused = true;
    return { kind: 'unkept', text: recordText(record), problems, reason: e instanceof Error ? e.message : String(e) };
  }
}

/** The shared link's document, read before the app starts (so no other graph compiles first); null when the URL has none. */
async function readShared(): Promise<{ text: string | null; result: ParseResult | null }> {
  if (!location.hash.startsWith('#g=')) return { text: null, result: null };
  try {
    const text = await decodeShareHash(location.hash);
    return { text, result: text === null ? null : readDocument(text) };
  } catch {
    return { text: null, result: null };
  }
}

/** Whether two documents hold the same graph (the view and the name aside). */
function sameGraph(a: GraphDocument, b: GraphDocument): boolean {
  return JSON.stringify([a.nodes, a.edges, a.groups]) === JSON.stringify([b.nodes, b.edges, b.groups]);
}

/** Keeps the autosaved graph a shared link replaces; when it cannot be kept, autosave pauses and the reason is returned. */
async function setAside(autosave: Autosave, doc: GraphDocument): Promise<RecoveredRecord | string> {
  try {
    return await autosave.quarantine(
      { doc },
      ['(document): set aside when a shared link opened in its place'],
      'replaced',
    );
  } catch (e) {
    autosave.paused = true;
    return e instanceof Error ? e.message : String(e);
  }
}

async function start(): Promise<void> {
  performance.mark('tg:main');
  const root = document.getElementById('app')!;
  const autosave = new Autosave();
  // the autosave opens even under a share link: if the link does not open, the user's graph is still there
  const [restored, shared] = await Promise.all([restore(autosave), readShared()]);
  const link = shared.result?.ok ? shared.result : null;
  const doc = link ? link.doc : restored.kind === 'ok' ? restored.doc : await startingDocument();
  // a link opening over the user's own graph: that graph is set aside before anything saves over it
  const replaced =
    link && restored.kind === 'ok' && !sameGraph(restored.doc, link.doc)
      ? await setAside(autosave, restored.doc)
      : null;
  performance.mark('tg:document');
  const app = new App(root, doc, { autosave });
  performance.mark('tg:app');
  // code from the link, or opened from elsewhere and not run before the reload, waits (set before the first preview frame)
  if (link || (restored.kind === 'ok' && restored.codeHeld)) app.trust.untrusted(doc);
  if (link) app.showWarnings(link, 'the shared link');
  else if (restored.kind === 'ok') app.showWarnings(restored.result, 'your autosaved graph');
  const instead = link ? 'the shared link' : doc.name ? `“${doc.name}”` : 'a new graph';
  if (restored.kind === 'kept') app.recovery.announce(restored.record, instead);
  if (restored.kind === 'unkept') app.recovery.announceUnkept(restored.text, restored.problems, restored.reason);
  if (replaced && restored.kind === 'ok') {
    if (typeof replaced === 'string')
      app.recovery.announceUnkept(
        recordText({ doc: restored.doc }),
        [],
        replaced,
        'A shared link opened in place of your autosaved graph',
      );
    else app.recovery.announceReplaced(replaced, restored.doc.name ? `“${restored.doc.name}”` : '', !restored.codeHeld);
  }
  // a link that does not open says why (and the graph stays the user's own)
  if (location.hash.startsWith('#g=') && !link) await app.openShareHash();
  if (link) app.save();
  // tests and the debug overlay read these
  (window as unknown as { __texgraph: unknown }).__texgraph = { app, editor: app.editor, stats: () => app.stats() };
}

void start();
