/** The main preview's header controls (shape buttons, channel view, play/pause), shared by the app and createEditor. */
import type { MaterialView } from '../render/materialShading';
import type { MainPreview, MainShape, ShownShape } from '../render/preview/MainPreview';

/** The shapes the main preview offers, in button order, with their labels. */
export const PREVIEW_SHAPES: readonly (readonly [ShownShape, string])[] = [
  ['sphere', 'Sphere'],
  ['cube', 'Cube'],
  ['cylinder', 'Cylinder'],
  ['plane', 'Plane'],
  // shown only while a mesh is loaded (showMeshShape), named after it
  ['mesh', 'Mesh'],
  ['2d', '2D'],
];

/** What the channel view offers: the lit picture, or one material channel alone. */
export const PREVIEW_CHANNELS: readonly (readonly [MaterialView, string])[] = [
  ['shaded', 'Lit'],
  ['baseColor', 'Base colour'],
  ['roughness', 'Roughness'],
  ['metallic', 'Metallic'],
  ['normal', 'Normal'],
  ['height', 'Height'],
  ['occlusion', 'Occlusion'],
  ['emission', 'Emission'],
];

/**
 * Fills `root`'s `.tg-shapes` with one button per shape (the `initial` one active) followed
 * by the channel view (a select, `.tg-channel`), and wires its `.tg-play` button to play/pause `main`; `onPlayToggled` runs after each toggle
 * (to refresh the button and the error line).
 */
export function buildPreviewBar(
  root: ParentNode,
  main: MainPreview | null,
  initial: MainShape,
  onPlayToggled: () => void,
): void {
  const holder = root.querySelector('.tg-shapes')!;
  const doc = holder.ownerDocument;
  for (const [shape, label] of PREVIEW_SHAPES) {
    const b = doc.createElement('button');
    b.className = `tg-seg${shape === initial ? ' active' : ''}`;
    b.textContent = label;
    b.dataset.shape = shape;
    if (shape === 'mesh') b.hidden = true;
    b.addEventListener('click', () => {
      main?.setShape(shape);
      showActiveShape(root, main?.shape ?? shape);
    });
    holder.appendChild(b);
  }
  const channel = doc.createElement('select');
  channel.className = 'tg-channel';
  channel.title = 'What the preview shows: the lit material or one channel alone';
  for (const [value, label] of PREVIEW_CHANNELS) {
    const option = doc.createElement('option');
    option.value = value;
    option.textContent = label;
    channel.appendChild(option);
  }
  channel.value = main?.channel ?? 'shaded';
  channel.addEventListener('change', () => main?.setChannel(channel.value as MaterialView));
  holder.after(channel);
  root.querySelector('.tg-play')!.addEventListener('click', () => {
    if (!main) return;
    if (main.isPlaying) main.pause();
    else main.play();
    onPlayToggled();
  });
}

/**
 * Shows `main`'s state in `root`'s header and error line: the first error (over the last
 * good picture, or in place of one when nothing could be drawn yet) and the play button.
 */
export function showPreviewState(root: ParentNode, main: MainPreview | null): void {
  const errors = main?.lastError ?? [];
  const box = root.querySelector<HTMLElement>('.tg-main-error')!;
  box.hidden = errors.length === 0;
  const shown = (main?.framesDrawn ?? 0) > 0 ? 'Showing the last good picture' : 'Nothing to show yet';
  box.textContent = errors.length ? `${shown} — ${errors[0].message}` : '';
  const play = root.querySelector<HTMLButtonElement>('.tg-play')!;
  play.disabled = !main?.animated;
  play.textContent = main?.isPlaying ? '❚❚' : '▶';
}

/** Marks `shape`'s button as the active one (after the app switched shape itself). */
export function showActiveShape(root: ParentNode, shape: ShownShape): void {
  root
    .querySelectorAll<HTMLElement>('.tg-shapes .tg-seg')
    .forEach((x) => x.classList.toggle('active', x.dataset.shape === shape));
}

/** Shows the Mesh button, labelled with the mesh's name, while one is loaded; hides it with null. */
export function showMeshShape(root: ParentNode, name: string | null): void {
  const b = root.querySelector<HTMLButtonElement>('.tg-shapes [data-shape="mesh"]');
  if (!b) return;
  b.hidden = name === null;
  b.textContent = name === null ? 'Mesh' : name.replace(/\.(glb|gltf|obj)$/i, '');
  b.title = name === null ? '' : `Your mesh, ${name}`;
}
