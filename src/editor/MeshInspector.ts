/**
 * The inspector's mesh section, shown when no node is selected and the document has a
 * mesh: the texture transform (offset, scale, rotation) that places the solid texture on
 * it, and Remove. Each committed field is one undo step (a setMesh operation); the preview
 * follows with a uniform, nothing compiles.
 */
import type { DocumentMesh, TextureTransform } from '../graph/types';
import type { Editor } from './Editor';
import { button, el, heading, input, row } from './inspectorDom';
import { formatNumber } from './widgetValues';

const IDENTITY: TextureTransform = { offset: [0, 0, 0], scale: 1, rotation: [0, 0, 0] };

/** The mesh section for `mesh`, editing it through `editor`'s store. */
export function meshSection(editor: Editor, mesh: DocumentMesh): HTMLElement {
  const t = mesh.transform ?? IDENTITY;
  const sec = el('div', 'tg-insp-section tg-insp-mesh');
  sec.appendChild(heading('Mesh'));
  const name = el('p', 'tg-insp-desc');
  name.textContent = `${mesh.name}: the texture is evaluated at the mesh's position, its bounding box scaled to the sphere's size, then moved as below.`;
  sec.appendChild(name);
  const set = (next: TextureTransform, label: string) =>
    editor.store.dispatch({ ops: [{ kind: 'setMesh', mesh: { ...mesh, transform: next } }], label });
  const vector = (label: string, key: 'offset' | 'rotation', step: number) => {
    const fields = [0, 1, 2].map((i) => {
      const f = numberField(t[key][i], step, `${label} ${'xyz'[i]}`, (v) => {
        const value = [...t[key]] as [number, number, number];
        value[i] = v;
        return set({ ...t, [key]: value }, `Texture ${label.toLowerCase()}`);
      });
      return f;
    });
    sec.appendChild(row(label, ...fields));
  };
  vector('Offset', 'offset', 0.1);
  sec.appendChild(
    row(
      'Scale',
      numberField(t.scale, 0.1, 'Scale', (v) => v > 0 && set({ ...t, scale: v }, 'Texture scale')),
    ),
  );
  vector('Rotation', 'rotation', 5);
  const reset = button('Reset', () => set(IDENTITY, 'Reset texture placement'), 'The bounding box alone');
  reset.disabled = !mesh.transform;
  const remove = button(
    'Remove mesh',
    () => editor.store.dispatch({ ops: [{ kind: 'setMesh' }], label: 'Remove mesh' }),
    'Show the graph on the built-in shapes again (undo brings the mesh back)',
  );
  sec.appendChild(row('', reset, remove));
  return sec;
}

/** A number input committing on change; a value `commit` refuses (returns false) goes back to the old one. */
function numberField(value: number, step: number, label: string, commit: (v: number) => unknown): HTMLInputElement {
  const i = input('number', formatNumber(value));
  i.step = String(step);
  i.className = 'tg-num tg-insp-number';
  i.setAttribute('aria-label', label);
  i.addEventListener('keydown', (e) => {
    if (e.key === 'Enter') i.blur();
  });
  i.addEventListener('change', () => {
    const v = Number(i.value);
    if (!Number.isFinite(v) || i.value.trim() === '' || commit(v) === false) i.value = formatNumber(value);
  });
  return i;
}
