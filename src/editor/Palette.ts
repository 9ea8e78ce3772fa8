/**
 * The node palette (critique 6.1.2: organised by type and easily searched). Empty query:
 * categories on the left, their nodes on the right. Typing: one ranked list from
 * searchNodes. Arrow keys move, Enter adds, Escape closes. Opened from a dropped wire it
 * lists only nodes with an input that wire can feed.
 */
import { categories } from '../nodes/library';
import { searchNodes } from '../nodes/search';
import type { NodeCategory } from '../nodes/types';
import { compatibleInput, paletteEntries, type PaletteEntry } from './paletteEntries';

/** What the palette was opened for. */
export interface PaletteRequest {
  /** Where to show it (client px). */
  readonly clientX: number;
  readonly clientY: number;
  /** Only entries with an input this type converts to. */
  readonly fromType?: string;
  /** Called with the chosen entry and, when filtered, the input to connect. */
  readonly choose: (entry: PaletteEntry, input: string | null) => void;
  /** Called when the palette closes, chosen or not. */
  readonly closed?: () => void;
}

export class Palette {
  readonly element: HTMLDivElement;
  private readonly input: HTMLInputElement;
  private readonly cats: HTMLDivElement;
  private readonly list: HTMLDivElement;
  private readonly desc: HTMLDivElement;
  private request: PaletteRequest | null = null;
  private category: NodeCategory = 'input';
  private items: PaletteEntry[] = [];
  private index = 0;
  /** Entries beyond the library (the app's "My nodes"). */
  private extra: () => readonly PaletteEntry[] = () => [];

  constructor(parent: HTMLElement) {
    this.element = document.createElement('div');
    this.element.className = 'tg-palette';
    this.element.hidden = true;
    this.element.innerHTML = `<div class="tg-palette-search"><span class="tg-icon-search"></span><input type="text" spellcheck="false" autocomplete="off" placeholder="Search nodes…" aria-label="Search nodes"></div>
      <div class="tg-palette-filter" hidden></div>
      <div class="tg-palette-body"><div class="tg-palette-cats" role="listbox"></div><div class="tg-palette-list" role="listbox"></div></div>
      <div class="tg-palette-desc"></div>`;
    parent.appendChild(this.element);
    this.input = this.element.querySelector('input')!;
    this.cats = this.element.querySelector('.tg-palette-cats')!;
    this.list = this.element.querySelector('.tg-palette-list')!;
    this.desc = this.element.querySelector('.tg-palette-desc')!;
    this.input.addEventListener('input', () => {
      this.index = 0;
      this.render();
    });
    this.input.addEventListener('keydown', (e) => this.onKey(e));
    this.element.addEventListener('pointerdown', (e) => e.stopPropagation());
    document.addEventListener('pointerdown', this.closeOutside);
  }

  private readonly closeOutside = (e: PointerEvent) => {
    if (!this.element.hidden && !this.element.contains(e.target as Node)) this.close();
  };

  /** Removes the palette and its document listener (Editor.dispose). */
  dispose(): void {
    document.removeEventListener('pointerdown', this.closeOutside);
    this.element.remove();
  }

  /** Adds entries to the library's (saved groups: the "My nodes" section). */
  setExtraEntries(entries: () => readonly PaletteEntry[]): void {
    this.extra = entries;
  }

  /** Whether the palette is showing. */
  get open(): boolean {
    return !this.element.hidden;
  }

  /** Opens the palette for a request, focused on its search field. */
  show(req: PaletteRequest): void {
    this.request = req;
    this.input.value = '';
    this.index = 0;
    const filter = this.element.querySelector<HTMLDivElement>('.tg-palette-filter')!;
    filter.hidden = req.fromType === undefined;
    filter.textContent = req.fromType !== undefined ? `Nodes that take a ${req.fromType}` : '';
    const available = this.available();
    if (!available.some((e) => e.category === this.category)) this.category = available[0]?.category ?? 'input';
    this.element.hidden = false;
    this.render();
    const parent = this.parentRect();
    const w = this.element.offsetWidth,
      h = this.element.offsetHeight;
    const x = Math.min(Math.max(8, req.clientX - parent.left - 40), parent.width - w - 8);
    const y = Math.min(Math.max(8, req.clientY - parent.top - 20), parent.height - h - 8);
    this.element.style.left = `${x}px`;
    this.element.style.top = `${y}px`;
    this.input.focus();
  }

  private parentRect(): { left: number; top: number; width: number; height: number } {
    return (
      this.element.offsetParent?.getBoundingClientRect() ?? { left: 0, top: 0, width: innerWidth, height: innerHeight }
    );
  }

  /** Moves the palette up when it has grown past the bottom (a longer description, another list). */
  private keepInside(): void {
    if (this.element.hidden) return;
    const limit = this.parentRect().height - this.element.offsetHeight - 8;
    if (this.element.offsetTop > limit) this.element.style.top = `${Math.max(8, limit)}px`;
  }

  close(): void {
    const wasOpen = !this.element.hidden;
    // hand the keyboard back (a hidden input could keep the focus and swallow shortcuts)
    if (this.element.contains(document.activeElement)) this.input.blur();
    this.element.hidden = true;
    const req = this.request;
    this.request = null;
    if (wasOpen) req?.closed?.();
  }

  private available(): PaletteEntry[] {
    const from = this.request?.fromType;
    const all = [...paletteEntries().filter((e) => e.category !== 'output'), ...this.extra()];
    return from === undefined ? all : all.filter((e) => compatibleInput(e, from) !== null);
  }

  private render(): void {
    const query = this.input.value.trim();
    const available = this.available();
    this.cats.hidden = query !== '';
    if (query === '') {
      this.cats.replaceChildren(
        ...categories
          .filter((c) => available.some((e) => e.category === c.id))
          .map((c) => {
            const el = document.createElement('div');
            el.className = 'tg-palette-cat' + (c.id === this.category ? ' selected' : '');
            el.innerHTML = `<span class="tg-dot" style="background:${c.color}"></span>`;
            el.dataset.category = c.id;
            el.append(categoryTitle(c.id, c.title));
            el.addEventListener('pointerenter', () => this.setCategory(c.id));
            el.addEventListener('click', () => this.setCategory(c.id));
            return el;
          }),
      );
      this.items = available.filter((e) => e.category === this.category);
    } else this.items = searchNodes(query, available);
    this.index = Math.min(this.index, Math.max(0, this.items.length - 1));
    const colorOf = (cat: NodeCategory) => categories.find((c) => c.id === cat)?.color ?? '#666';
    this.list.replaceChildren(
      ...this.items.map((entry, i) => {
        const el = document.createElement('div');
        el.className = 'tg-palette-item' + (i === this.index ? ' selected' : '');
        el.setAttribute('role', 'option');
        el.dataset.type = entry.type;
        if (entry.saved) el.dataset.saved = entry.saved.id;
        el.innerHTML = `<span class="tg-dot" style="background:${colorOf(entry.category)}"></span><span class="tg-palette-title"></span>${query ? `<span class="tg-palette-chip"></span>` : ''}`;
        el.querySelector('.tg-palette-title')!.textContent = entry.title;
        const chip = el.querySelector('.tg-palette-chip');
        if (chip)
          chip.textContent = categoryTitle(
            entry.category,
            categories.find((c) => c.id === entry.category)?.title ?? '',
          );
        el.addEventListener('pointermove', () => {
          if (this.index !== i) {
            this.index = i;
            this.highlight();
          }
        });
        el.addEventListener('click', () => this.choose(entry));
        return el;
      }),
    );
    if (this.items.length === 0) {
      const empty = document.createElement('div');
      empty.className = 'tg-palette-empty';
      empty.textContent = 'No node matches';
      this.list.appendChild(empty);
    }
    this.highlight();
  }

  private setCategory(c: NodeCategory): void {
    if (this.category === c) return;
    this.category = c;
    this.index = 0;
    this.render();
  }

  private highlight(): void {
    [...this.list.children].forEach((el, i) => el.classList.toggle('selected', i === this.index));
    const item = this.list.children[this.index] as HTMLElement | undefined;
    item?.scrollIntoView({ block: 'nearest' });
    this.desc.textContent = this.items[this.index]?.description ?? '';
    this.keepInside();
  }

  private choose(entry: PaletteEntry): void {
    const req = this.request;
    this.close();
    if (!req) return;
    req.choose(entry, req.fromType !== undefined ? compatibleInput(entry, req.fromType) : null);
  }

  private onKey(e: KeyboardEvent): void {
    e.stopPropagation();
    const query = this.input.value.trim();
    if (e.key === 'ArrowDown') {
      this.index = Math.min(this.items.length - 1, this.index + 1);
      this.highlight();
    } else if (e.key === 'ArrowUp') {
      this.index = Math.max(0, this.index - 1);
      this.highlight();
    } else if ((e.key === 'ArrowRight' || e.key === 'ArrowLeft') && query === '') {
      const cats = categories.filter((c) => this.available().some((en) => en.category === c.id)).map((c) => c.id);
      const i = cats.indexOf(this.category);
      const next = cats[(i + (e.key === 'ArrowRight' ? 1 : cats.length - 1)) % cats.length];
      if (next) this.setCategory(next);
    } else if (e.key === 'Enter') {
      const entry = this.items[this.index];
      if (entry) this.choose(entry);
    } else if (e.key === 'Escape') this.close();
    else return;
    e.preventDefault();
  }
}

/** The palette's name of a category: groups in the palette are the user's saved ones. */
function categoryTitle(id: NodeCategory, title: string): string {
  return id === 'group' ? 'My nodes' : title;
}
