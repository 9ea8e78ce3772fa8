/**
 * The inspector's part for groups. On a group node: the group's name, its interface (each
 * input and output renamed in place, moved up or down, removed; new ones added with a
 * type), the way in (Tab), ungroup, and saving it to My nodes, with an update offered when
 * the saved node it came from has a newer version. On a node inside a group: a button per
 * wireable parameter that promotes it to a parameter of the group.
 */
import type { GroupDefinition, InterfacePort, NodeInstance, PortType } from '../graph/types';
import { GROUP_INPUT_TYPE, GROUP_OUTPUT_TYPE, GROUP_TYPE } from '../graph/types';
import type { Editor } from './Editor';
import type { SavedNodesHost } from './scopes/savedNode';
import type { ScopePath } from './scopes/scopePath';
import { graphAtPath } from './scopes/scopePath';
import { button, el, heading, row, textInput } from './inspectorDom';

const TYPES: readonly PortType[] = ['float', 'vec2', 'vec3', 'vec4', 'int', 'bool'];

/** The group section of a group node's inspector. */
export function groupSection(
  editor: Editor,
  node: NodeInstance,
  path: ScopePath,
  saved: SavedNodesHost | null,
): HTMLElement | null {
  if (node.type !== GROUP_TYPE || node.group === undefined || !Object.hasOwn(editor.doc.groups, node.group))
    return null;
  const def = editor.doc.groups[node.group];
  const g = editor.groups;
  const box = el('div', 'tg-insp-section tg-insp-group');
  box.appendChild(heading('Group'));
  const name = textInput(
    def.name,
    'Group name',
    (v) => v.trim() && v.trim() !== def.name && g.rename(def.id, v.trim()),
  );
  box.appendChild(row('Name', name));
  const uses = countInstances(editor, def.id);
  const info = el('p', 'tg-insp-desc');
  // the group's input and output nodes are its interface, not nodes the user grouped
  const inside = def.nodes.filter((n) => n.type !== GROUP_INPUT_TYPE && n.type !== GROUP_OUTPUT_TYPE).length;
  info.textContent = `${inside} node${inside === 1 ? '' : 's'} inside${uses > 1 ? `, ${uses} group nodes share them: an edit inside changes every one` : ''}. Zoom in on the frame, or Tab, to see and edit them.`;
  box.appendChild(info);
  const actions = el('div', 'tg-insp-actions');
  actions.append(
    button('Enter', () => g.enter([...path, node.id]), 'Zoom into the group (Tab)'),
    button(
      'Ungroup',
      () => {
        editor.setSelection([node.id], node.id, path);
        g.ungroupSelection();
      },
      'Put its nodes back in place of the group node (Ctrl+Alt+G)',
    ),
  );
  if (saved) {
    const from = saved.savedFor(def);
    const save = button(
      from ? 'Save again to My nodes' : 'Save to My nodes',
      () => saved.save(def),
      'Keep this group as a reusable node in the palette’s My nodes, across reloads',
    );
    save.dataset.action = 'save-group';
    actions.append(save);
    if (from && def.origin && from.version > def.origin.version) {
      const note = el('p', 'tg-insp-note');
      note.textContent = `“${from.name}” in My nodes is newer (version ${from.version}; this one is version ${def.origin.version}).`;
      const update = button(
        'Update',
        () => g.updateFromSaved(def.id, from),
        'Replace this group, in every group node that uses it, by the saved version',
      );
      update.dataset.action = 'update-group';
      note.appendChild(update);
      box.appendChild(note);
    }
  }
  box.appendChild(actions);
  for (const side of ['input', 'output'] as const) box.appendChild(portList(editor, def, side));
  return box;
}

/** The "promote" button for one parameter of a node inside a group; null when it cannot be promoted. */
export function promoteButton(
  editor: Editor,
  node: NodeInstance,
  param: string,
  path: ScopePath,
): HTMLButtonElement | null {
  if (path.length === 0) return null;
  const l = editor.layoutsAt(path).get(node.id);
  if (!l?.inputs.some((p) => p.name === param)) return null;
  const group = graphAtPath(editor.doc, path)?.group;
  const b = button(
    '⇡',
    () => editor.groups.promote(path, node.id, param),
    `Make “${param}” a parameter of ${group?.name ?? 'the group'}: each group node then sets its own value`,
  );
  b.className = 'tg-promote';
  b.dataset.promote = param;
  return b;
}

function portList(editor: Editor, def: GroupDefinition, side: 'input' | 'output'): HTMLElement {
  const g = editor.groups;
  const ports: readonly InterfacePort[] = side === 'input' ? def.inputs : def.outputs;
  const list = el('div', 'tg-insp-ports');
  list.dataset.side = side;
  const h = el('div', 'tg-insp-label tg-insp-ports-head');
  h.textContent = side === 'input' ? 'Inputs' : 'Outputs';
  list.appendChild(h);
  ports.forEach((p, i) => {
    const r = el('div', 'tg-insp-port');
    r.dataset.port = p.name;
    const name = textInput(
      p.name,
      `${side} name`,
      (v) => v.trim() && v.trim() !== p.name && g.renamePort(def.id, side, p.name, v.trim()),
    );
    const type = el('span', 'tg-insp-type');
    type.textContent = p.type;
    const up = button('↑', () => g.movePort(def.id, side, p.name, i - 1), 'Move up');
    up.disabled = i === 0;
    const down = button('↓', () => g.movePort(def.id, side, p.name, i + 1), 'Move down');
    down.disabled = i === ports.length - 1;
    const remove = button('×', () => g.removePort(def.id, side, p.name), `Remove this ${side} and its wires`);
    r.append(name, type, up, down, remove);
    list.appendChild(r);
  });
  const add = el('div', 'tg-insp-port tg-insp-add');
  const select = document.createElement('select');
  select.setAttribute('aria-label', `New ${side} type`);
  for (const t of TYPES) select.add(new Option(t, t, undefined, t === 'float'));
  add.append(
    select,
    button(`+ Add ${side}`, () => g.addPort(def.id, side, select.value as PortType)),
  );
  list.appendChild(add);
  return list;
}

function countInstances(editor: Editor, group: string): number {
  const doc = editor.doc;
  let n = doc.nodes.filter((x) => x.type === GROUP_TYPE && x.group === group).length;
  for (const id of Object.keys(doc.groups))
    n += doc.groups[id].nodes.filter((x) => x.type === GROUP_TYPE && x.group === group).length;
  return n;
}
