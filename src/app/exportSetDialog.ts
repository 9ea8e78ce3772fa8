/**
 * File → Export texture set…: the dialog, and the export it runs (exportTextureSet.ts) into
 * one .zip download. Its form: preset, size, tileable, GLB, and which of the
 * preset's maps, each listed with its file name and engine slot; the line under the preset
 * says its normal convention (OpenGL +Y or DirectX -Y) and colour spaces. Everything it
 * lists comes from the export presets (src/export/presets.ts). With a mesh loaded, "Bake onto
 * the mesh" bakes the material into its UV atlas instead and downloads the mesh as one GLB
 * with its maps (bakeInBrowser.ts).
 */
import { fileName, mapSpec, PRESET_NAMES, PRESETS, setName, type MapId, type PresetName } from '../export/index';
import type { GraphDocument } from '../graph/types';
import type { WebGL2Device } from '../render/webgl2/WebGL2Device';
import { showDialog } from './Dialog';
import { download, fileBase } from './download';
import { exportTextureSet, zipFiles } from './exportTextureSet';
import { bakeInBrowser } from './bakeInBrowser';
import type { SurfaceMesh } from '../mesh/surfaceMesh';

export interface ExportSetChoice {
  readonly preset: PresetName;
  readonly size: number;
  readonly tileable: boolean;
  readonly glb: boolean;
  readonly maps: readonly MapId[];
  /** Bake onto the loaded mesh (a GLB of it) instead of exporting the set. */
  readonly bake: boolean;
}

const SIZES = [256, 512, 1024, 2048, 4096];

/** What the preset's normal map is, in words. */
export function normalConvention(preset: PresetName): string {
  const files = PRESETS[preset].files;
  if (files.some((f) => f.map === 'normalDirectX')) return 'DirectX (−Y: green points down the image)';
  if (files.some((f) => f.map === 'normalOpenGL')) return 'OpenGL (+Y: green points up the image)';
  return 'none';
}

/** The form and a reader of its current choice; `name` fills in the file names shown. */
export function exportSetForm(
  name: string,
  initial: PresetName = 'gltf',
  meshName: string | null = null,
): { form: HTMLElement; read(): ExportSetChoice } {
  const form = document.createElement('div');
  form.className = 'tg-form tg-export-set';
  form.innerHTML = `<div class="tg-export-row">
  <label>Preset <select name="preset">${PRESET_NAMES.map((p) => `<option value="${p}">${p}</option>`).join('')}</select></label>
  <label>Size <select name="size">${SIZES.map((s) => `<option value="${s}"${s === 1024 ? ' selected' : ''}>${s} × ${s}</option>`).join('')}</select></label>
  <label class="tg-check"><input name="tileable" type="checkbox"> Tileable</label>
  <label class="tg-check"><input name="glb" type="checkbox"> GLB (glTF plane)</label>
</div>
<p class="tg-export-about"></p>
<p class="tg-export-normal"></p>
<fieldset class="tg-export-maps"><legend>Maps</legend></fieldset>${meshName === null ? '' : '<label class="tg-check tg-export-bake"><input name="bake" type="checkbox"> <span></span></label>'}`;
  const bakeLabel = form.querySelector('.tg-export-bake span');
  if (bakeLabel) bakeLabel.textContent = `Bake onto the mesh ${meshName}: one GLB of it with the glTF maps`;
  // a bake writes the glTF maps into the GLB: the set's own choices do not apply to it
  const bake = form.querySelector<HTMLInputElement>('[name=bake]');
  bake?.addEventListener('change', () => {
    for (const c of form.querySelectorAll<HTMLInputElement | HTMLSelectElement>('input, select'))
      if (c !== bake && c.name !== 'size') c.disabled = bake.checked;
  });
  const preset = form.querySelector<HTMLSelectElement>('[name=preset]')!;
  preset.value = initial;
  const list = () => {
    const p = preset.value as PresetName;
    form.querySelector('.tg-export-about')!.textContent = PRESETS[p].description;
    form.querySelector('.tg-export-normal')!.textContent = `Normal map: ${normalConvention(p)}`;
    const maps = form.querySelector('.tg-export-maps')!;
    maps.replaceChildren(maps.querySelector('legend')!);
    for (const f of PRESETS[p].files) {
      const spec = mapSpec(f.map);
      const row = document.createElement('label');
      row.className = 'tg-check';
      row.innerHTML = `<input type="checkbox" checked name="map" value="${f.map}"> <span></span>`;
      row.querySelector('span')!.textContent =
        `${fileName(f.file, name)} — ${f.slot} (${spec.bitDepth}-bit, ${spec.colorSpace === 'srgb' ? 'sRGB' : 'linear'})`;
      maps.appendChild(row);
    }
  };
  preset.addEventListener('change', list);
  list();
  return {
    form,
    read: () => ({
      preset: preset.value as PresetName,
      size: Number(form.querySelector<HTMLSelectElement>('[name=size]')!.value),
      tileable: form.querySelector<HTMLInputElement>('[name=tileable]')!.checked,
      glb: form.querySelector<HTMLInputElement>('[name=glb]')!.checked,
      maps: [...form.querySelectorAll<HTMLInputElement>('[name=map]:checked')].map((i) => i.value as MapId),
      bake: form.querySelector<HTMLInputElement>('[name=bake]')?.checked ?? false,
    }),
  };
}

/** What the dialog needs of the app. */
export interface ExportSetHost {
  readonly root: HTMLElement;
  readonly device: WebGL2Device | null;
  readonly doc: GraphDocument;
  /** Code nodes whose code has not run yet (the set would render without them). */
  readonly codeHeld: boolean;
  /** The mesh the preview shows, when one is loaded: the dialog offers to bake onto it. */
  readonly mesh?: SurfaceMesh | null;
  status(message: string, kind: 'info' | 'error'): void;
}

let lastPreset: PresetName = 'gltf';

/** Shows the dialog; on Export renders the set and offers `{name}_{preset}.zip`. */
export async function exportSetDialog(host: ExportSetHost): Promise<void> {
  const title = 'Export texture set';
  if (!host.device) return host.status(`${title} needs WebGL2`, 'error');
  if (host.codeHeld)
    return host.status(
      `${title}: the graph has code nodes whose code has not run; choose Run code in the notice first`,
      'error',
    );
  const name = setName(fileBase(host.doc.name ?? 'material'));
  const { form, read } = exportSetForm(name, lastPreset, host.mesh?.name ?? null);
  const answer = await showDialog(host.root, title, form, [
    { label: 'Cancel', value: 'cancel' },
    { label: 'Export', primary: true, value: 'ok' },
  ]);
  if (answer !== 'ok') return;
  const choice = read();
  lastPreset = choice.preset;
  if (choice.bake && host.mesh) return bakeOnto(host, host.mesh, name, choice.size);
  if (!choice.maps.length && !choice.glb) return host.status(`${title}: choose at least one map`, 'error');
  host.status(`Rendering the ${choice.preset} set at ${choice.size}×${choice.size}…`, 'info');
  const files = await exportTextureSet(host.device, host.doc, { ...choice, name });
  if (typeof files === 'string') return host.status(`${title}: ${files}`, 'error');
  const zip = zipFiles(files);
  download(`${name}_${choice.preset}.zip`, new Blob([zip as Uint8Array<ArrayBuffer>], { type: 'application/zip' }));
  host.status(`Exported the ${choice.preset} set: ${files.length} files at ${choice.size}×${choice.size}`, 'info');
}

/** Bakes onto the mesh and offers `{name}.glb`; UV problems go to the status bar with the result. */
async function bakeOnto(host: ExportSetHost, mesh: SurfaceMesh, name: string, size: number): Promise<void> {
  host.status(`Baking onto ${mesh.name} at ${size}×${size}…`, 'info');
  const baked = await bakeInBrowser(host.device!, host.doc, mesh, { size, name });
  if (typeof baked === 'string') return host.status(`Bake onto ${mesh.name}: ${baked}`, 'error');
  download(baked.glb.file, new Blob([baked.glb.bytes as Uint8Array<ArrayBuffer>], { type: 'model/gltf-binary' }));
  host.status(
    `Baked onto ${mesh.name} at ${size}×${size}: ${baked.glb.file}${baked.warnings.length ? `; ${baked.warnings.join(' ')}` : ''}`,
    baked.warnings.length ? 'error' : 'info',
  );
}
