/**
 * A command: what the keys, the menus, the context menu, the help overlay and the embed
 * API run. Each names its default keys once, here, so a shortcut cannot mean one thing in
 * a menu and another on the keyboard.
 */

/** Where a command's keys are heard: the graph editor's keyboard handler, or the page's (App). */
export type CommandScope = 'editor' | 'app';

export interface Command<T> {
  /** Stable id (menus, the context menu's data-command, the embed API). */
  readonly id: string;
  /** What it does, as menus and the help overlay say it. */
  readonly label: string;
  /** Default keys: modifiers then the key, e.g. 'Ctrl+Shift+Z', 'Shift+A', 'Delete', '.'. */
  readonly keys: readonly string[];
  readonly scope: CommandScope;
  /** The help overlay's section. */
  readonly section: string;
  /** Other ways to do it, for the help overlay (mouse gestures). */
  readonly also?: string;
  /** Whether it applies now: menus grey it out (a key runs it anyway, so it can say in the status bar why not). */
  readonly enabled?: (target: T) => boolean;
  readonly run: (target: T) => void;
}

/** A parsed key: which modifiers and which key (KeyboardEvent.key, letters lower case). */
export interface KeyChord {
  readonly ctrl: boolean;
  readonly shift: boolean;
  readonly alt: boolean;
  readonly key: string;
}

const NAMED = new Set([
  'Tab',
  'Delete',
  'Backspace',
  'Home',
  'End',
  'Escape',
  'Enter',
  'F1',
  'F2',
  'F3',
  'F4',
  'F5',
  'F6',
  'F7',
  'F8',
  'F9',
  'F10',
  'F11',
  'F12',
]);

/** Parses 'Ctrl+Shift+Z'; throws on a key no keyboard event names (the registry's test calls it for every key). */
export function parseKey(text: string): KeyChord {
  const parts = text === '+' ? ['+'] : text.endsWith('++') ? [...text.slice(0, -2).split('+'), '+'] : text.split('+');
  const key = parts.pop()!;
  const mods = new Set(parts);
  for (const m of mods)
    if (m !== 'Ctrl' && m !== 'Shift' && m !== 'Alt')
      throw new Error(`"${text}": unknown modifier "${m}" (use Ctrl, Shift, Alt)`);
  if (!(key.length === 1 || NAMED.has(key)))
    throw new Error(`"${text}": "${key}" is not a key (one character, or ${[...NAMED].join(', ')})`);
  return {
    ctrl: mods.has('Ctrl'),
    shift: mods.has('Shift'),
    alt: mods.has('Alt'),
    key: key.length === 1 ? key.toLowerCase() : key,
  };
}

/** Whether Shift is part of a key's meaning: for letters and named keys; a symbol such as '+' or '?' may need Shift to be typed at all. */
function shiftCounts(key: string): boolean {
  return key.length > 1 || /[a-z0-9]/.test(key);
}

/** Whether a keyboard event is this chord (Cmd counts as Ctrl). */
export function matchesKey(
  chord: KeyChord,
  e: Pick<KeyboardEvent, 'key' | 'ctrlKey' | 'metaKey' | 'shiftKey' | 'altKey'>,
): boolean {
  const key = e.key.length === 1 ? e.key.toLowerCase() : e.key;
  if (key !== chord.key || chord.ctrl !== (e.ctrlKey || e.metaKey) || chord.alt !== e.altKey) return false;
  return !shiftCounts(chord.key) || chord.shift === e.shiftKey;
}

/** The command of `scope` whose keys an event presses, or null. */
export function commandForKey<T>(
  commands: readonly Command<T>[],
  scope: CommandScope,
  e: Pick<KeyboardEvent, 'key' | 'ctrlKey' | 'metaKey' | 'shiftKey' | 'altKey'>,
): Command<T> | null {
  return commands.find((c) => c.scope === scope && c.keys.some((k) => matchesKey(parseKey(k), e))) ?? null;
}

/** A command's keys as menus show them ('Ctrl Shift Z'); the first key only unless `all`. */
export function keyLabel(command: Pick<Command<unknown>, 'keys'>, all = false): string {
  const shown = (k: string) =>
    (k === '+' ? '+' : k.replace(/\+(?!$)/g, ' ')).replace(/^-$/, '−').replace('Escape', 'Esc');
  return (all ? command.keys : command.keys.slice(0, 1)).map(shown).join('  ·  ');
}

/** The command with an id; throws when there is none (a misspelt id is a programming error). */
export function commandById<T>(commands: readonly Command<T>[], id: string): Command<T> {
  const c = commands.find((x) => x.id === id);
  if (!c) throw new Error(`there is no command "${id}"`);
  return c;
}
