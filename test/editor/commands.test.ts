import { describe, expect, it } from 'vitest';
import { commandForKey, keyLabel, parseKey, type Command } from '../../src/editor/commands/command';
import { EDITOR_COMMANDS } from '../../src/editor/commands/editorCommands';
import { APP_COMMANDS } from '../../src/app/appCommands';

const ALL = [...EDITOR_COMMANDS, ...APP_COMMANDS] as readonly Command<unknown>[];

/** The keydown a keyboard sends for a key as the registry writes it. */
function press(text: string): Pick<KeyboardEvent, 'key' | 'ctrlKey' | 'metaKey' | 'shiftKey' | 'altKey'> {
  const k = parseKey(text);
  return {
    key: k.key.length === 1 && k.shift ? k.key.toUpperCase() : k.key,
    ctrlKey: k.ctrl,
    metaKey: false,
    shiftKey: k.shift,
    altKey: k.alt,
  };
}

describe('the command registry', () => {
  it('gives every command an id, a label, a help section and at least one key', () => {
    const missing = ALL.filter((c) => !c.id || !c.label.trim() || !c.section || c.keys.length === 0).map((c) => c.id);
    expect(missing).toEqual([]);
    expect(new Set(ALL.map((c) => c.id)).size).toBe(ALL.length);
  });

  it('reaches every command by each of its keys (pressing the key finds that command)', () => {
    const unreachable: string[] = [];
    for (const c of ALL)
      for (const key of c.keys)
        if (commandForKey(ALL, c.scope, press(key))?.id !== c.id) unreachable.push(`${c.id}: ${key}`);
    expect(unreachable).toEqual([]);
  });

  it('lets no two commands claim the same key in the same scope', () => {
    const seen = new Map<string, string>();
    const clashes: string[] = [];
    for (const c of ALL) {
      for (const key of c.keys) {
        const k = parseKey(key);
        const chord = `${c.scope}:${k.ctrl ? 'C' : ''}${k.alt ? 'A' : ''}${k.shift ? 'S' : ''}:${k.key}`;
        const other = seen.get(chord);
        if (other && other !== c.id) clashes.push(`${key}: ${other} and ${c.id}`);
        seen.set(chord, c.id);
      }
    }
    expect(clashes).toEqual([]);
  });

  it('tells Shift apart on letters and ignores it on symbols typed with it', () => {
    expect(commandForKey(ALL, 'editor', press('A'))?.id).toBe('select-all');
    expect(commandForKey(ALL, 'editor', press('Shift+A'))?.id).toBe('add-node');
    expect(commandForKey(ALL, 'editor', press('Alt+A'))?.id).toBe('select-none');
    expect(
      commandForKey(ALL, 'editor', { key: 'a', ctrlKey: true, metaKey: false, shiftKey: false, altKey: false }),
    ).toBeNull();
    expect(
      commandForKey(ALL, 'editor', { key: '+', ctrlKey: false, metaKey: false, shiftKey: true, altKey: false })?.id,
    ).toBe('zoom-in');
    expect(
      commandForKey(ALL, 'app', { key: '?', ctrlKey: false, metaKey: false, shiftKey: true, altKey: false })?.id,
    ).toBe('help');
    // Cmd counts as Ctrl
    expect(
      commandForKey(ALL, 'editor', { key: 'z', ctrlKey: false, metaKey: true, shiftKey: false, altKey: false })?.id,
    ).toBe('undo');
  });

  it('refuses keys no keyboard event names', () => {
    expect(() => parseKey('Hyper+K')).toThrow(/unknown modifier "Hyper"/);
    expect(() => parseKey('Ctrl+PageDown')).toThrow(/"PageDown" is not a key/);
  });

  it('shows keys as the menus write them', () => {
    expect(keyLabel({ keys: ['Ctrl+Shift+Z', 'Ctrl+Y'] })).toBe('Ctrl Shift Z');
    expect(keyLabel({ keys: ['Ctrl+Shift+Z', 'Ctrl+Y'] }, true)).toBe('Ctrl Shift Z  ·  Ctrl Y');
    expect(keyLabel({ keys: ['-'] })).toBe('−');
    expect(keyLabel({ keys: ['+'] })).toBe('+');
  });
});
