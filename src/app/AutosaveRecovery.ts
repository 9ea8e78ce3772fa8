/**
 * Autosaved records set aside (autosave.ts): ones that did not open, and ones a shared link
 * opened in place of. A notice at start-up says why, with the record offered as a
 * .texgraph.json download, and File > "Recover set-aside autosave…" lists every record kept
 * until the user discards it.
 */
import type { Autosave, RecoveredRecord } from './autosave';
import { showDialog } from './Dialog';
import { problemList } from './diagnosticList';
import { download } from './download';
import type { Notices } from './Notices';

/** The menu entry's label. */
export const RECOVER_LABEL = 'Recover set-aside autosave…';

/** The records set aside, and the ways to get them back. */
export class AutosaveRecovery {
  private records: RecoveredRecord[] = [];

  constructor(
    private readonly autosave: Autosave,
    private readonly notices: Notices,
    private readonly root: HTMLElement,
    private readonly status: (message: string, kind: 'info' | 'error') => void,
    /** Opens a record's text as the document (its code waits for Run code unless `trusted`). */
    private readonly open: (text: string, trusted: boolean) => void,
  ) {}

  /** Reads the records kept from earlier sessions. */
  async refresh(): Promise<void> {
    this.records = await this.autosave.recovered();
  }

  /** Whether any record is kept (the File menu shows the entry then). */
  get available(): boolean {
    return this.records.length > 0;
  }

  /** The notice shown when this start-up's autosave did not open; `startedWith` says what opened instead. */
  announce(record: RecoveredRecord, startedWith: string): void {
    if (!this.records.some((r) => r.key === record.key)) this.records.push(record);
    this.notices.show({
      id: 'recovered',
      kind: 'error',
      message: `Your autosaved graph could not be opened, so texgraph started with ${startedWith}. The autosave is kept unchanged (File > ${RECOVER_LABEL}): download it to repair it or to open it in a newer texgraph.`,
      details: problemList(record.problems, 6),
      actions: [
        { label: 'Download it', primary: true, keepOpen: true, run: () => this.download(record) },
        { label: 'Discard it', keepOpen: true, run: () => void this.discard(record) },
      ],
    });
  }

  /** The notice shown when a shared link opened in place of the autosaved graph, which was set aside, not overwritten. */
  announceReplaced(record: RecoveredRecord, name: string, trusted: boolean): void {
    if (!this.records.some((r) => r.key === record.key)) this.records.push(record);
    this.notices.show({
      id: 'recovered',
      kind: 'info',
      message: `The shared link opened in place of your autosaved graph ${name}, which is kept (File > ${RECOVER_LABEL}).`,
      actions: [
        { label: 'Open it again', primary: true, run: () => this.open(record.text, trusted) },
        { label: 'Download it', keepOpen: true, run: () => this.download(record) },
      ],
    });
  }

  /** A notice for a record that could not be set aside: autosave stays paused so it is not overwritten. */
  announceUnkept(
    text: string,
    problems: readonly string[],
    reason: string,
    what = 'Your autosaved graph could not be opened',
  ): void {
    this.notices.show({
      id: 'recovered',
      kind: 'error',
      message: `${what}, and keeping a copy failed (${reason}). Autosave is paused so it does not overwrite it: download it, then resume autosave.`,
      details: problemList(problems, 6),
      actions: [
        {
          label: 'Download it',
          primary: true,
          keepOpen: true,
          run: () => download('autosave-recovered.texgraph.json', text),
        },
        {
          label: 'Resume autosave',
          run: () => {
            this.autosave.paused = false;
            void this.autosave.flush();
          },
        },
      ],
      closable: false,
    });
  }

  /** File > Recover unreadable autosave…: every record, each with Download and Discard. */
  async openDialog(): Promise<void> {
    await this.refresh();
    const body = document.createElement('div');
    const intro = document.createElement('p');
    intro.textContent = this.records.length
      ? 'These autosaved graphs were set aside: they did not open, or a shared link opened in their place. They stay here until you discard them.'
      : 'No autosave is set aside.';
    body.appendChild(intro);
    for (const record of this.records) body.appendChild(this.entry(record));
    await showDialog(this.root, 'Unreadable autosaves', body);
  }

  private entry(record: RecoveredRecord): HTMLElement {
    const box = document.createElement('div');
    box.className = 'tg-recovered';
    box.dataset.key = record.key;
    const title = document.createElement('strong');
    title.textContent = `Autosaved ${new Date(record.savedAt ?? record.recoveredAt).toLocaleString()} (${Math.ceil(record.text.length / 1024)} KB)`;
    const row = document.createElement('div');
    row.className = 'tg-recovered-actions';
    const get = Object.assign(document.createElement('button'), {
      className: 'tg-btn primary',
      textContent: 'Download',
    });
    get.addEventListener('click', () => this.download(record));
    const drop = Object.assign(document.createElement('button'), { className: 'tg-btn', textContent: 'Discard' });
    drop.addEventListener('click', () => void this.discard(record).then((gone) => gone && box.remove()));
    row.append(get, drop);
    if (record.reason === 'replaced') {
      const open = Object.assign(document.createElement('button'), { className: 'tg-btn', textContent: 'Open' });
      // a later look at it: whatever code it has waits for Run code
      open.addEventListener('click', () => this.open(record.text, false));
      row.prepend(open);
    }
    box.append(title, problemList(record.problems, 6), row);
    return box;
  }

  private download(record: RecoveredRecord): void {
    const day = new Date(record.savedAt ?? record.recoveredAt).toISOString().slice(0, 10);
    download(`autosave-recovered-${day}.texgraph.json`, record.text);
  }

  /** Discards a record once the user confirms; true when it is gone. */
  private async discard(record: RecoveredRecord): Promise<boolean> {
    const choice = await showDialog(
      this.root,
      'Discard the set-aside autosave?',
      'It is deleted from this browser and cannot be recovered afterwards.',
      [
        { label: 'Cancel', value: 'cancel' },
        { label: 'Discard', primary: true, value: 'discard' },
      ],
    );
    if (choice !== 'discard') return false;
    try {
      await this.autosave.discard(record.key);
      this.records = this.records.filter((r) => r.key !== record.key);
      this.notices.close('recovered');
      this.status('The set-aside autosave was discarded', 'info');
      return true;
    } catch (e) {
      this.status(`Could not discard the set-aside autosave: ${e instanceof Error ? e.message : String(e)}`, 'error');
      return false;
    }
  }
}
