/**
 * The main preview panel: the graph's result on a sphere, cube, cylinder or plane under an
 * orbit camera, or as a 2D view of a texture rectangle (the editor's mainPreviewInput turns
 * pointer input into setCamera / setSlice). Solids are displaced along the normal by the
 * output's displacement input (the compiler's vertex stage). A colour graph is lit by the
 * headlight; a material graph (output inputs beyond colour and displacement) is shaded as
 * glTF's metallic-roughness model (materialShading.ts), and the channel view shows one of
 * its channels alone, on every shape and in 2D; switching channels sets a uniform. Time
 * runs (play/pause) when the shaders read tg_time. A parameter edit updates uniforms only;
 * on a GLSL error the last good picture stays and `lastError` says why. It draws through
 * the Device interface: into its own device's canvas, through a shared device's scratch
 * canvas, or into a target read back into a 2D canvas. A user's mesh (setUserMesh) is one
 * more shape, 'mesh', framed like the others and textured at its texture-space position.
 */
import type { GraphDocument } from '../../graph/types';
import type { CompileResult, Diagnostic } from '../../compiler/types';
import { usesMaterialInputs } from '../../compiler/material';
import type { DeviceStats, MeshData, MeshHandle, TargetHandle, UniformInput } from '../Device';
import { DEFAULT_CAMERA, type OrbitCamera } from '../OrbitCamera';
import { materialShadingMain, materialViewUniforms, type MaterialView } from '../materialShading';
import { shapeMesh, type Shape } from '../shapes/shapeMesh';
import { viewUniforms, type SurfaceView } from '../surfaceView';
import { uniformInputs } from '../uniformInputs';
import { sliceVertexShader } from '../vertexShaders';
import { defaultPreviewCompiler } from './defaultPreviewCompiler';
import { displacedVertexShader } from './displacedVertexShader';
import { documentChange } from './documentChange';
import { gridPlaneMesh } from './gridPlaneMesh';
import { litFragment } from './litFragment';
import { litSolidUniforms, NO_DISPLACEMENT } from '../litSolid';
import type { PreviewCompiler } from './PreviewCompiler';
import { flipRows } from './PreviewSurface';
import { ProgramCache, type CachedProgram } from './ProgramCache';
import { ProgramSlot } from './ProgramSlot';
import type { PreviewDevice } from './PreviewService';
import { usesTime } from './usesTime';
import { squareTexelSlice } from './squareTexelSlice';
import { markOnce } from './markOnce';
import { GpuPacer } from './GpuPacer';

/** What the main preview shows the texture on. */
export type MainShape = 'plane' | 'sphere' | 'cube' | 'cylinder' | '2d';

/** What the preview shows: a built-in shape, or the user's mesh (set by setUserMesh, never a starting choice). */
export type ShownShape = MainShape | 'mesh';

/** A user's mesh as the main preview draws it (app/previewMesh.ts makes one from a SurfaceMesh). */
export interface PreviewMesh {
  readonly name: string;
  /** Object-space geometry, as the file has it. */
  readonly data: MeshData;
  /** Column-major mat4 from object space to model space: the box centred, its largest half-extent 1. */
  readonly model: Float32Array;
  /** Column-major mat4 from object space to the texture's position (the texture transform). */
  readonly textureSpace: Float32Array;
  /** The largest distance of a vertex from the origin in model space (for framing). */
  readonly radius: number;
  /** Whether the graph's displacement moves the vertices (a mesh dense enough to show it). */
  readonly displaced: boolean;
}

/** What the main preview draws with: any Device; a WebGL2Device adds the canvas paths. */
export interface MainPreviewDevice extends PreviewDevice {
  /** The device's canvas: when it is the preview's own, the preview draws straight into it and owns the device. */
  readonly canvas?: unknown;
  useCanvasAsDisplay?(): void;
  setCanvasSize?(width: number, height: number): void;
  readCanvasPixels?(rect?: readonly [number, number, number, number]): Uint8Array;
}

/** Options of a MainPreview. */
export interface MainPreviewOptions {
  readonly compiler?: PreviewCompiler;
  /** Runs a callback before the next frame; requestAnimationFrame by default. */
  readonly schedule?: (callback: () => void) => void;
  /** Milliseconds clock; performance.now by default. */
  readonly now?: () => number;
  /** Background behind solids, linear RGBA. */
  readonly background?: readonly [number, number, number, number];
}

interface Stage {
  readonly fragment: CompileResult;
  readonly vertex: CompileResult | null;
  readonly vertexSource: string;
  readonly fragmentSource: string;
  readonly program: CachedProgram;
  uniforms: Record<string, UniformInput>;
  readonly time: boolean;
  readonly solid: boolean;
  /** The material program (materialShading.ts): tg_materialView picks the channel. */
  readonly material: boolean;
}

const MIN_DISTANCE = 1.6;
/** Milliseconds without changes after which a reduced frame is redrawn in full. */
const SETTLE_MS = 200;
/** ...and at least this many frames without changes. */
const SETTLE_FRAMES = 3;
/** The coarsest reduced resolution, as a fraction of each side. */
const MIN_SCALE = 0.25;
const MAX_DISTANCE = 12;

/** The 3D/2D result panel; see the file comment. */
export class MainPreview {
  readonly canvas: HTMLCanvasElement;
  private readonly device: MainPreviewDevice;
  private readonly ownDevice: boolean;
  private readonly context2d: CanvasRenderingContext2D | null;
  private readonly cache: ProgramCache;
  private readonly compiler: PreviewCompiler;
  private readonly schedule: (callback: () => void) => void;
  private readonly now: () => number;
  private readonly background: readonly [number, number, number, number];
  private readonly meshes = new Map<string, MeshHandle>();
  private readonly listeners = new Set<() => void>();
  private readonly cleanups: (() => void)[] = [];
  private target: TargetHandle | null = null;
  private doc: GraphDocument | null = null;
  private shapeValue: ShownShape = 'sphere';
  private cameraValue: OrbitCamera = { ...DEFAULT_CAMERA, distance: framingDistance(1, DEFAULT_CAMERA.fovY) };
  private sliceValue: [number, number, number, number] = [0, 0, 1, 1];
  private displacementScale = 1;
  private timeValue = 0;
  private playing = false;
  private playOrigin = 0;
  private readonly slot: ProgramSlot<Stage>;
  private channelValue: MaterialView = 'shaded';
  /** Whether the document's output uses material inputs (then it is PBR-shaded, in 3D and 2D). */
  private materialInputs = false;
  private needsCompile = false;
  private needsUniforms = false;
  private needsDraw = false;
  private scheduled = false;
  private disposed = false;
  private errors: readonly Diagnostic[] = [];
  private frames = 0;
  private idleWaiters: (() => void)[] = [];
  /** Shared device: frames drawn in its scratch buffer and not yet arrived as snapshots. */
  private snapshots = 0;
  private issued = 0;
  private shown = 0;
  private readonly pacer: GpuPacer;
  /** When the picture last had to change (edits, camera, time); reduced resolution is used while these stream in. */
  private lastChange = Number.NEGATIVE_INFINITY;
  /** Frames run since the last change: on a slow GPU 200 ms can pass within one frame of a drag. */
  private quietFrames = 0;
  private changedSinceFrame = false;
  /** The last frame was drawn at reduced resolution: draw it again in full once things settle. */
  private needsRefine = false;
  /** The canvas's layout size, for when it has no CSS size to read. */
  private layoutSize: [number, number] | null = null;
  private userMesh: PreviewMesh | null = null;

  /**
   * `device` either draws into `canvas` itself (a WebGL2Device made on it: the preview owns
   * and disposes it) or is shared (the node previews'): then the picture goes to the
   * canvas's 2D context.
   */
  constructor(canvas: HTMLCanvasElement, device: MainPreviewDevice, options: MainPreviewOptions = {}) {
    this.canvas = canvas;
    this.ownDevice = device.canvas === canvas;
    this.device = device;
    if (this.ownDevice && !(device.useCanvasAsDisplay && device.setCanvasSize && device.readCanvasPixels))
      throw new Error(
        'MainPreview: a device on the preview canvas must draw to it (useCanvasAsDisplay, setCanvasSize)',
      );
    this.context2d = this.ownDevice ? null : canvas.getContext('2d');
    if (this.ownDevice) this.device.useCanvasAsDisplay?.();
    this.cache = new ProgramCache(this.device);
    this.slot = new ProgramSlot<Stage>(this.cache);
    this.compiler = options.compiler ?? defaultPreviewCompiler;
    this.schedule = options.schedule ?? ((cb) => requestAnimationFrame(() => cb()));
    this.now = options.now ?? (() => performance.now());
    this.background = options.background ?? [0.12, 0.12, 0.14, 1];
    const stop = this.device.onContextEvent?.((event) => this.onContextEvent(event));
    if (stop) this.cleanups.push(stop);
    // The main preview may queue more GPU work per frame than a node preview: it is one picture.
    this.pacer = new GpuPacer(this.device, this.now, { gpuBudgetMs: 12, initialUnits: Number.POSITIVE_INFINITY });
    if (typeof ResizeObserver !== 'undefined') {
      const observer = new ResizeObserver(() => this.invalidate());
      observer.observe(canvas);
      this.cleanups.push(() => observer.disconnect());
    }
  }

  /** Errors of the last failed compile (the picture stays the last good one); empty when all is well. */
  get lastError(): readonly Diagnostic[] {
    return this.errors;
  }

  /** Whether the graph reads tg_time, i.e. whether play/pause means anything. */
  get animated(): boolean {
    return this.slot.good?.time ?? this.slot.current?.time ?? false;
  }

  get isPlaying(): boolean {
    return this.playing;
  }

  get time(): number {
    return this.timeValue;
  }

  /** The texture rectangle the 2D view is centred on (panned and zoomed by the user); [0, 0, 1, 1] at first. */
  get slice(): readonly [number, number, number, number] {
    return this.sliceValue;
  }

  get shape(): ShownShape {
    return this.shapeValue;
  }

  /** The user's mesh, when one is set. */
  get meshShape(): PreviewMesh | null {
    return this.userMesh;
  }

  /**
   * Sets (or with null removes) the user's mesh, the 'mesh' shape. Without one, a preview on
   * 'mesh' goes back to the sphere.
   */
  setUserMesh(mesh: PreviewMesh | null): void {
    const old = this.userMesh;
    const handle = this.meshes.get('mesh');
    if (handle) this.device.deleteMesh(handle);
    this.meshes.delete('mesh');
    this.userMesh = mesh;
    if (!mesh) {
      if (this.shapeValue === 'mesh') this.setShape('sphere');
      return;
    }
    if (this.shapeValue === 'mesh') {
      if (old?.displaced !== mesh.displaced) this.needsCompile = true;
      this.cameraValue = { ...this.cameraValue, distance: this.framing('mesh', this.cameraValue.fovY) };
      this.invalidate();
    }
  }

  /** Moves the texture over the user's mesh (a uniform: nothing compiles). */
  setTextureSpace(matrix: Float32Array): void {
    if (!this.userMesh) return;
    this.userMesh = { ...this.userMesh, textureSpace: matrix };
    if (this.shapeValue === 'mesh') this.invalidate();
  }

  /** What the picture shows: 'shaded' (lit) or one material channel alone. */
  get channel(): MaterialView {
    return this.channelValue;
  }

  get camera(): OrbitCamera {
    return this.cameraValue;
  }

  /** Frames drawn so far. */
  get framesDrawn(): number {
    return this.frames;
  }

  /** Device counters (the main preview's own device, or the shared one). */
  get stats(): DeviceStats {
    return this.device.stats;
  }

  /** Called after every transaction: structural changes recompile, parameter changes update uniforms. */
  setDocument(doc: GraphDocument): void {
    if (doc === this.doc) return;
    const change = documentChange(this.doc, doc);
    this.doc = doc;
    const materialInputs = usesMaterialInputs(doc);
    if (materialInputs !== this.materialInputs) this.needsCompile = true;
    this.materialInputs = materialInputs;
    if (change.structural || !this.slot.current) this.needsCompile = true;
    else if (change.params) this.needsUniforms = true;
    this.invalidate();
  }

  /** Compiles again from the same document (the compiler's answer changed: held code may now run). */
  recompile(): void {
    this.needsCompile = true;
    this.invalidate();
  }

  /** Switches the shape; the camera keeps its angles and moves to frame the new shape whole. */
  setShape(shape: ShownShape): void {
    if (shape === this.shapeValue) return;
    if (shape === 'mesh' && !this.userMesh) return;
    // the 2D view, the shapes and a mesh each have their own vertex stage
    const stageOf = (s: ShownShape) => (s === '2d' ? '2d' : s === 'mesh' ? 'mesh' : 'solid');
    if (stageOf(shape) !== stageOf(this.shapeValue)) this.needsCompile = true;
    this.shapeValue = shape;
    if (shape !== '2d')
      this.cameraValue = { ...this.cameraValue, distance: this.framing(shape, this.cameraValue.fovY) };
    this.invalidate();
  }

  /**
   * Shows one material channel alone, or 'shaded' for the lit picture. Within the material
   * program this is a uniform (no compile); a colour graph compiles once into the material
   * program for a channel and back for 'shaded'.
   */
  setChannel(channel: MaterialView): void {
    if (channel === this.channelValue) return;
    const before = this.usesMaterialProgram();
    this.channelValue = channel;
    if (this.usesMaterialProgram() !== before) this.needsCompile = true;
    this.invalidate();
  }

  /** Back to the first view: the default camera framing the shape, or the whole texture in 2D. */
  resetView(): void {
    if (this.shapeValue === '2d') this.setSlice([0, 0, 1, 1]);
    else this.setCamera({ ...DEFAULT_CAMERA, distance: this.framing(this.shapeValue, DEFAULT_CAMERA.fovY) });
  }

  setCamera(camera: OrbitCamera): void {
    this.cameraValue = {
      ...camera,
      distance: Math.min(MAX_DISTANCE, Math.max(MIN_DISTANCE, camera.distance)),
      pitch: Math.max(-1.5, Math.min(1.5, camera.pitch)),
    };
    this.invalidate();
  }

  /** The texture-space rectangle the 2D view shows (before fitting the canvas aspect). */
  setSlice(rect: readonly [number, number, number, number]): void {
    this.sliceValue = [rect[0], rect[1], rect[2], rect[3]];
    this.invalidate();
  }

  /** How far 1 unit of displacement moves the surface; 1 by default. */
  setDisplacementScale(scale: number): void {
    this.displacementScale = scale;
    this.invalidate();
  }

  /** Sets tg_time (seconds); while playing, time continues from here. */
  setTime(seconds: number): void {
    this.timeValue = seconds;
    this.playOrigin = this.now() - seconds * 1000;
    this.invalidate();
  }

  play(): void {
    if (this.playing) return;
    this.playing = true;
    this.playOrigin = this.now() - this.timeValue * 1000;
    this.invalidate();
  }

  pause(): void {
    this.playing = false;
  }

  /** Listens for drawn frames and error changes; returns the unsubscribe function. */
  onChange(listener: () => void): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  /** Resolves when nothing is queued (a playing animation resolves after its next frame). */
  whenIdle(): Promise<void> {
    if (!this.scheduled && !this.hasWork() && this.snapshots === 0) return Promise.resolve();
    return new Promise((resolve) => this.idleWaiters.push(resolve));
  }

  /** Re-reads the canvas size and redraws (ResizeObserver calls this by itself). */
  resize(): void {
    this.invalidate();
  }

  /** The picture as shown, RGBA8 rows top to bottom (tests, thumbnails). */
  readPixels(): { width: number; height: number; data: Uint8ClampedArray } {
    const [w, h] = this.size();
    if (this.context2d) return { width: w, height: h, data: this.context2d.getImageData(0, 0, w, h).data };
    const pixels = this.device.readCanvasPixels?.([0, 0, w, h]) ?? new Uint8Array(w * h * 4);
    return { width: w, height: h, data: flipRows(pixels, w, h) };
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    for (const cleanup of this.cleanups) cleanup();
    this.slot.release();
    this.cache.dispose();
    for (const mesh of this.meshes.values()) this.device.deleteMesh(mesh);
    if (this.target) this.device.deleteTarget(this.target);
    if (this.ownDevice) this.device.dispose();
    this.listeners.clear();
    this.resolveIdle();
  }

  private invalidate(): void {
    this.needsDraw = true;
    this.lastChange = this.now();
    this.changedSinceFrame = true;
    if (this.scheduled || this.disposed) return;
    this.scheduled = true;
    this.schedule(() => this.frame());
  }

  private hasWork(): boolean {
    // Nothing can be drawn before a program first links: a pending draw without one is no work.
    return (
      (this.needsCompile && this.doc !== null) ||
      ((this.needsDraw || this.needsRefine) && this.slot.good !== null) ||
      this.slot.pending
    );
  }

  private frame(): void {
    this.scheduled = false;
    if (this.disposed || this.device.lost) return;
    if (this.needsCompile && this.doc) this.compile(this.doc);
    if (this.slot.poll()) this.settle();
    if (this.needsUniforms && this.doc) this.refreshUniforms(this.doc);
    if (this.playing && this.animated) this.timeValue = (this.now() - this.playOrigin) / 1000;
    const animating = this.playing && this.animated;
    this.quietFrames = this.changedSinceFrame ? 0 : this.quietFrames + 1;
    this.changedSinceFrame = false;
    const interacting = animating || this.now() - this.lastChange < SETTLE_MS || this.quietFrames < SETTLE_FRAMES;
    // Refine a reduced frame once changes stop; never queue a frame while the last is still on the GPU.
    const wanted = this.needsDraw || animating || (this.needsRefine && !interacting);
    const good = this.slot.good;
    if (wanted && good && this.pacer.ready()) this.draw(good, interacting);
    const again =
      this.slot.pending ||
      animating ||
      (this.needsCompile && this.doc !== null) ||
      ((this.needsDraw || this.needsRefine) && this.slot.good !== null);
    if (again) {
      this.scheduled = true;
      this.schedule(() => this.frame());
    }
    if ((!this.hasWork() || (this.playing && !this.needsCompile)) && this.snapshots === 0) this.resolveIdle();
  }

  private solid(): boolean {
    return this.shapeValue !== '2d';
  }

  /** A channel view, or a material lit (on a solid or in 2D), needs the material program. */
  private usesMaterialProgram(): boolean {
    return this.channelValue !== 'shaded' || this.materialInputs;
  }

  private compile(doc: GraphDocument): void {
    this.needsCompile = false;
    markOnce('tg:main-compile');
    const material = this.usesMaterialProgram();
    const fragment = material
      ? this.compiler.compileMaterial(doc)
      : this.compiler.compile(doc, { target: { kind: 'output' } });
    const errors = fragment.diagnostics.filter((d) => d.severity === 'error');
    if (errors.length > 0 || fragment.source === '') {
      this.slot.fallBack();
      this.setErrors(
        errors.length > 0
          ? errors
          : [
              {
                severity: 'error',
                code: 'no-source',
                message: 'The compiler produced no shader for the graph output and gave no reason.',
              },
            ],
      );
      return;
    }
    const solid = this.solid();
    let vertex: CompileResult | null = null;
    if (solid) {
      vertex = this.compiler.compile(doc, { target: { kind: 'output' }, stage: 'vertex', vertexMain: false });
      if (vertex.source === '' || vertex.diagnostics.some((d) => d.severity === 'error')) vertex = null;
    }
    const onMesh = this.shapeValue === 'mesh' && this.userMesh !== null;
    // a sparse mesh would tear and jag where displaced: it is drawn as it is
    if (onMesh && !this.userMesh!.displaced) vertex = null;
    const vertexSource = solid
      ? displacedVertexShader(vertex?.source ?? NO_DISPLACEMENT, { mesh: onMesh })
      : sliceVertexShader();
    const fragmentSource = material
      ? fragment.source + materialShadingMain()
      : solid
        ? litFragment(fragment.source, { shadingNormal: true })
        : fragment.source;
    const uniforms = { ...uniformInputs(vertex?.uniforms ?? []), ...uniformInputs(fragment.uniforms) };
    const current = this.slot.current;
    if (current && current.vertexSource === vertexSource && current.fragmentSource === fragmentSource) {
      current.uniforms = uniforms;
      if (current.program.state !== 'failed') this.setErrors([]);
      this.needsDraw = true;
      return;
    }
    const time = usesTime(fragment.source) || (vertex !== null && usesTime(vertex.source));
    const stage: Stage = {
      fragment,
      vertex,
      vertexSource,
      fragmentSource,
      program: this.cache.acquire(vertexSource, fragmentSource),
      uniforms,
      time,
      solid,
      material,
    };
    this.slot.adopt(stage);
    if (stage.program.state !== 'pending') this.settle();
  }

  private settle(): void {
    const current = this.slot.current;
    const state = this.slot.settle();
    if (!current) return;
    if (state === 'ready') {
      markOnce('tg:main-linked');
      this.needsDraw = true;
      this.setErrors([]);
    } else if (state === 'failed') {
      const error = current.program.error;
      const log = error?.log ?? '';
      const result = error?.stage === 'vertex' ? current.vertex : current.fragment;
      const mapped = error && error.stage !== 'link' && result ? this.compiler.mapGlslLog(log, result) : [];
      this.setErrors(
        mapped.length > 0
          ? mapped
          : [
              {
                severity: 'error',
                code: 'glsl',
                message: `The main preview's ${error?.stage ?? 'link'} stage failed: ${log.trim() || 'no log'}`,
              },
            ],
      );
    }
  }

  private refreshUniforms(doc: GraphDocument): void {
    this.needsUniforms = false;
    for (const stage of this.slot.stages()) {
      const vertex = stage.vertex ? this.compiler.uniformValues(doc, stage.vertex) : [];
      stage.uniforms = { ...uniformInputs(vertex), ...uniformInputs(this.compiler.uniformValues(doc, stage.fragment)) };
    }
    this.needsDraw = true;
  }

  /** The full-resolution size: the canvas's CSS size in device pixels (its attributes when it has none). */
  private size(): [number, number] {
    const dpr = typeof devicePixelRatio === 'number' ? devicePixelRatio : 1;
    const max = this.device.info.maxRenderbufferSize || 4096;
    let w: number;
    let h: number;
    if (this.canvas.clientWidth && this.canvas.clientHeight) {
      w = Math.round(this.canvas.clientWidth * dpr);
      h = Math.round(this.canvas.clientHeight * dpr);
    } else {
      // Reduced frames shrink the attributes, so remember the size first seen.
      this.layoutSize ??= [this.canvas.width, this.canvas.height];
      [w, h] = this.layoutSize;
    }
    return [Math.max(1, Math.min(max, w)), Math.max(1, Math.min(max, h))];
  }

  private draw(stage: Stage, interacting: boolean): void {
    this.needsDraw = false;
    const [fullW, fullH] = this.size();
    // While changes stream in, shade only as many pixels as the GPU managed in its budget.
    const allowance = this.pacer.allowance;
    const scale =
      interacting && fullW * fullH > allowance ? Math.max(MIN_SCALE, Math.sqrt(allowance / (fullW * fullH))) : 1;
    const w = Math.max(1, Math.round(fullW * scale));
    const h = Math.max(1, Math.round(fullH * scale));
    this.needsRefine = scale < 1;
    this.pacer.add(w * h);
    const view = this.view(w, h);
    const uniforms: Record<string, UniformInput> = { ...stage.uniforms, ...viewUniforms(view, w, h) };
    if (stage.solid) Object.assign(uniforms, litSolidUniforms(this.cameraValue, this.displacementScale));
    if (stage.material) Object.assign(uniforms, materialViewUniforms(this.channelValue, stage.solid));
    const user = this.shapeValue === 'mesh' ? this.userMesh : null;
    if (user) {
      uniforms.tg_model = { type: 'mat4', value: user.model };
      uniforms.tg_textureSpace = { type: 'mat4', value: user.textureSpace };
    }
    const params = {
      program: stage.program.program!,
      mesh: this.mesh(stage.solid ? this.shapeValue : '2d'),
      uniforms,
      clear: this.background,
      depthTest: stage.solid,
    };
    if (this.ownDevice) {
      this.device.setCanvasSize?.(w, h);
      this.device.draw({ ...params, target: null });
    } else {
      if (this.canvas.width !== fullW || this.canvas.height !== fullH) {
        this.canvas.width = fullW;
        this.canvas.height = fullH;
      }
      const { ensureCanvasSize, snapshot } = this.device;
      if (this.device.canvasIsScratch && ensureCanvasSize && snapshot) {
        // Draw in the shared device's scratch buffer and copy it over on the GPU (no read-back).
        ensureCanvasSize.call(this.device, w, h);
        this.device.draw({ ...params, target: null, viewport: [0, 0, w, h] });
        this.pacer.endFrame();
        this.present(snapshot.call(this.device, [0, 0, w, h]), fullW, fullH);
        return;
      }
      if (!this.target || this.target.width !== w || this.target.height !== h) {
        if (this.target) this.device.deleteTarget(this.target);
        this.target = this.device.createTarget(w, h, 'rgba8');
      }
      this.device.draw({ ...params, target: this.target });
      const pixels = flipRows(this.device.readPixels(this.target) as Uint8Array, w, h);
      const context = this.context2d;
      if (context) {
        const image = new ImageData(pixels as Uint8ClampedArray<ArrayBuffer>, w, h);
        if (w === fullW && h === fullH) context.putImageData(image, 0, 0);
        else
          void createImageBitmap(image).then(
            (bitmap) => (context.drawImage(bitmap, 0, 0, fullW, fullH), bitmap.close()),
          );
      }
    }
    this.pacer.endFrame();
    this.frameDrawn();
  }

  /** Puts a snapshot on the canvas when it arrives, unless a newer frame already did. */
  private present(snapshot: Promise<ImageBitmap>, width: number, height: number): void {
    const seq = ++this.issued;
    this.snapshots++;
    const done = () => {
      this.snapshots--;
      if (!this.scheduled && !this.hasWork() && this.snapshots === 0) this.resolveIdle();
    };
    snapshot.then(
      (bitmap) => {
        if (!this.disposed && seq > this.shown) {
          this.shown = seq;
          this.context2d?.drawImage(bitmap, 0, 0, width, height);
          this.frameDrawn();
        }
        bitmap.close();
        done();
      },
      () => done(),
    );
  }

  private frameDrawn(): void {
    markOnce('tg:main-shown');
    this.frames++;
    for (const listener of [...this.listeners]) listener();
  }

  private view(w: number, h: number): SurfaceView {
    if (this.shapeValue !== '2d')
      return { shape: shapeOf(this.shapeValue), camera: this.cameraValue, time: this.timeValue };
    return { shape: 'slice', sliceRect: squareTexelSlice(this.sliceValue, w, h), time: this.timeValue };
  }

  private mesh(shape: ShownShape): MeshHandle {
    let mesh = this.meshes.get(shape);
    if (!mesh) {
      const data: MeshData =
        shape === 'mesh' && this.userMesh
          ? this.userMesh.data
          : shape === 'plane'
            ? gridPlaneMesh()
            : shapeMesh(shape === '2d' || shape === 'mesh' ? 'slice' : shape);
      mesh = this.device.createMesh(data);
      this.meshes.set(shape, mesh);
    }
    return mesh;
  }

  private setErrors(errors: readonly Diagnostic[]): void {
    if (errors.length === 0 && this.errors.length === 0) return;
    this.errors = errors;
    for (const listener of [...this.listeners]) listener();
  }

  private onContextEvent(event: 'lost' | 'restored'): void {
    if (event === 'lost') return;
    this.pacer.reset();
    this.cache.forgetUnfinished();
    if (this.slot.restored()) this.needsCompile = true;
    this.invalidate();
  }

  /** The camera distance that frames `shape` whole (a mesh: its bounding sphere, seen from three-quarters like the cube). */
  private framing(shape: Exclude<ShownShape, '2d'>, fovY: number): number {
    const radius = shape === 'mesh' ? (this.userMesh?.radius ?? 1) * 0.95 : SHAPE_RADIUS[shape];
    return framingDistance(radius, fovY);
  }

  private resolveIdle(): void {
    const waiters = this.idleWaiters;
    this.idleWaiters = [];
    for (const resolve of waiters) resolve();
  }
}

function shapeOf(shape: Exclude<ShownShape, '2d'>): Shape {
  // The 3D plane and a user's mesh are drawn as solids (camera, displacement) with their own meshes.
  return shape === 'plane' || shape === 'mesh' ? 'sphere' : shape;
}

/** Roughly the radius each shape shows from a three-quarter view (the cube's corners reach sqrt 3, but never all at once). */
const SHAPE_RADIUS: Readonly<Record<Exclude<ShownShape, '2d' | 'mesh'>, number>> = {
  sphere: 1,
  cylinder: 1.3,
  cube: 1.45,
  plane: 1.15,
};

/** The camera distance at which a shape fills about 80% of the view's height, leaving room for displacement. */
function framingDistance(radius: number, fovY: number): number {
  return (1.25 * radius) / Math.sin(fovY / 2);
}
