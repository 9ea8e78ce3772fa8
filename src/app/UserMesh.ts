/**
 * The user's mesh in the app: opening one (File → Open mesh…, or files dropped on the
 * window), keeping its files in the mesh cache, and following the document's `mesh`
 * reference: whenever the document changes (open, undo, an autosave restored, a shared
 * link), the main preview shows the mesh it names, or the sphere with a notice when this
 * browser does not have it. A mesh that does not read changes nothing: not the graph, not
 * the mesh shown.
 */
import type { DocumentMesh, GraphDocument, TextureTransform } from '../graph/types';
import { hashMeshFiles, MeshError, readMesh, type MeshFile } from '../mesh/readMesh';
import type { SurfaceMesh } from '../mesh/surfaceMesh';
import { textureSpaceMatrix } from '../mesh/textureSpace';
import { previewMesh } from '../render/preview/previewMesh';
import type { DocumentSession } from '../session/DocumentSession';
import { showDialog } from './Dialog';
import { MeshCache } from './meshCache';
import type { Notices } from './Notices';
import { showActiveShape, showMeshShape } from './previewBar';

/** What the app lends the mesh controller. */
export interface UserMeshHost {
  readonly root: HTMLElement;
  readonly session: DocumentSession;
  readonly notices: Notices;
  status(message: string, kind: 'info' | 'error'): void;
  /** File → Open mesh… (the notice of a missing mesh offers it). */
  openMeshDialog(): void;
}

/** File names that are a mesh's main file. */
export const MESH_FILE = /\.(glb|gltf|obj)$/i;

/** What the file chooser of Open mesh… offers: the mesh files and what a .gltf may name. */
export const MESH_ACCEPT = '.glb,.gltf,.obj,.bin,.png,.jpg,.jpeg,.webp,.ktx2';

/** The mesh the preview shows, with the hash it is cached under. */
interface Loaded {
  readonly hash: string;
  readonly mesh: SurfaceMesh;
}

export class UserMesh {
  readonly cache = new MeshCache();
  private loaded: Loaded | null = null;
  /** The hash being read from the cache, so one change does not start a second read. */
  private loading: string | null = null;
  private pending: Promise<void> = Promise.resolve();

  constructor(private readonly host: UserMeshHost) {
    host.session.onChange(({ doc }) => this.follow(doc));
    this.follow(host.session.doc);
  }

  /** The mesh shown, when there is one. */
  get current(): SurfaceMesh | null {
    return this.loaded?.mesh ?? null;
  }

  /** Resolves when the mesh the document names is read (or known to be missing): tests wait on it. */
  whenSettled(): Promise<void> {
    return this.pending;
  }

  /**
   * Opens a mesh from files the user gave (one .glb or .obj, or a .gltf with its files);
   * true when it opened. On failure a dialog says why and nothing changes.
   */
  async open(files: readonly File[]): Promise<boolean> {
    const main = files.find((f) => MESH_FILE.test(f.name));
    const what = main?.name ?? files[0]?.name ?? 'The file';
    let read: MeshFile[];
    let result: Awaited<ReturnType<typeof readMesh>>;
    try {
      read = await Promise.all(
        files.map(async (f) => ({ name: f.name, bytes: new Uint8Array(await f.arrayBuffer()) })),
      );
      result = await readMesh(read);
    } catch (e) {
      await this.refuse(what, e);
      return false;
    }
    const hash = await hashMeshFiles(read);
    const mesh = result.mesh;
    try {
      await this.cache.put({ hash, name: mesh.name, files: read });
      this.host.notices.close('mesh-cache');
    } catch (e) {
      this.host.notices.show({
        id: 'mesh-cache',
        kind: 'warning',
        message: `${mesh.name} is shown, but this browser did not keep a copy (${e instanceof Error ? e.message : String(e)}): after a reload, open it again.`,
      });
    }
    // the same mesh opened again keeps its texture placement; another starts from the bounding box
    const old = this.host.session.doc.mesh;
    const transform = old?.hash === hash ? old.transform : undefined;
    this.show({ hash, mesh }, transform);
    const ref: DocumentMesh = { name: mesh.name, hash, ...(transform ? { transform } : {}) };
    this.host.session.store.dispatch({ ops: [{ kind: 'setMesh', mesh: ref }], label: 'Open mesh' });
    const triangles = mesh.indices.length / 3;
    this.host.status(
      `Opened the mesh ${mesh.name} (${triangles.toLocaleString('en')} triangles)${result.warnings.length ? `; ${result.warnings[0]}` : ''}`,
      'info',
    );
    return true;
  }

  /** Says why a mesh did not open; nothing else changes. */
  private async refuse(what: string, error: unknown): Promise<void> {
    const reason = error instanceof MeshError || error instanceof Error ? error.message : String(error);
    const body = document.createElement('div');
    const intro = document.createElement('p');
    intro.textContent = `${what} could not be opened as a mesh; your graph and the mesh shown are unchanged.`;
    const why = document.createElement('p');
    why.className = 'tg-mesh-error';
    why.textContent = reason;
    body.append(intro, why);
    this.host.status(reason, 'error');
    await showDialog(this.host.root, 'This mesh did not open', body);
  }

  /** Shows the mesh the document names: the loaded one moved by its transform, one from the cache, or the sphere. */
  private follow(doc: GraphDocument): void {
    const ref = doc.mesh;
    const main = this.host.session.main;
    if (!ref) {
      this.host.notices.close('mesh-missing');
      if (this.loaded) this.show(null, undefined);
      return;
    }
    if (this.loaded?.hash === ref.hash) {
      main?.setTextureSpace(textureSpaceMatrix(this.loaded.mesh.bounds, ref.transform));
      return;
    }
    if (this.loading === ref.hash) return;
    this.loading = ref.hash;
    this.pending = this.restore(ref).finally(() => {
      if (this.loading === ref.hash) this.loading = null;
    });
  }

  /** Reads the mesh `ref` names from the cache and shows it, unless the document has moved on meanwhile. */
  private async restore(ref: DocumentMesh): Promise<void> {
    const cached = await this.cache.get(ref.hash);
    let mesh: SurfaceMesh | null = null;
    let problem = '';
    if (cached) {
      try {
        mesh = (await readMesh(cached.files)).mesh;
      } catch (e) {
        problem = e instanceof Error ? e.message : String(e);
      }
    }
    const now = this.host.session.doc.mesh;
    if (now?.hash !== ref.hash) return;
    if (mesh) {
      this.host.notices.close('mesh-missing');
      this.show({ hash: ref.hash, mesh }, now.transform);
      return;
    }
    this.show(null, undefined);
    this.host.notices.show({
      id: 'mesh-missing',
      kind: 'warning',
      message: cached
        ? `This graph is shown on the mesh ${ref.name}, whose copy in this browser no longer reads (${problem}): showing the sphere. Open the mesh file again to see it; the graph is unchanged.`
        : `This graph is shown on the mesh ${ref.name}, which this browser does not have: showing the sphere. Open the mesh file to see it; the graph and its mesh reference are kept.`,
      actions: [{ label: 'Open mesh…', primary: true, run: () => this.host.openMeshDialog() }],
    });
  }

  /** Puts `loaded` in the main preview (on the Mesh shape), or takes the mesh away (back to the sphere). */
  private show(loaded: Loaded | null, transform: TextureTransform | undefined): void {
    this.loaded = loaded;
    const main = this.host.session.main;
    showMeshShape(this.host.root, loaded?.mesh.name ?? null);
    if (!main) return;
    main.setUserMesh(loaded ? previewMesh(loaded.mesh, transform) : null);
    if (loaded) main.setShape('mesh');
    showActiveShape(this.host.root, main.shape);
  }
}
