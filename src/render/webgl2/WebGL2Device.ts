/**
 * The Device interface on a WebGL2 context (an HTMLCanvasElement or an OffscreenCanvas).
 *
 * Handles stay valid across a context loss: the device keeps every program's sources,
 * every mesh's data and every target's size, rebuilds the GL objects after
 * `webglcontextrestored` (programs lazily, on their next draw) and tells listeners, who
 * re-render. Counts of compiles, links and draws are what the tests and the debug
 * overlay read: a parameter edit must add none of the first two.
 */
import type {
  Device,
  DeviceInfo,
  DeviceStats,
  DrawParams,
  MeshData,
  MeshHandle,
  ProgramError,
  ProgramHandle,
  ProgramResult,
  TargetFormat,
  TargetHandle,
  UniformInput,
} from '../Device';
import { attachmentFormats, targetAttachments } from '../Device';
import { clearViewport } from './clearViewport';
import { uploadUniform } from './uploadUniform';

/** Attribute slots, bound before linking so one VAO serves every program. */
export const ATTRIBUTE_LOCATIONS = { a_position: 0, a_normal: 1, a_uv: 2, a_tangent: 3 } as const;

/** KHR_parallel_shader_compile's query (the extension object exposes no constants we can rely on). */
const COMPLETION_STATUS_KHR = 0x91b1;

/** Options for the WebGL2 context. */
export interface WebGL2DeviceOptions {
  /** Keep the canvas contents after compositing (screenshots, toDataURL); default true. */
  readonly preserveDrawingBuffer?: boolean;
  readonly antialias?: boolean;
}

/** What happened to the context: listeners re-render after 'restored'. */
export type ContextEvent = 'lost' | 'restored';

/** A program whose compile and link were issued but may not have finished (KHR_parallel_shader_compile). */
export interface PendingProgram {
  readonly id: number;
}

interface ProgramRecord {
  readonly vertexSource: string;
  readonly fragmentSource: string;
  program: WebGLProgram | null;
  shaders: WebGLShader[];
  readonly locations: Map<string, WebGLUniformLocation | null>;
}

interface MeshRecord {
  readonly data: MeshData;
  vao: WebGLVertexArrayObject | null;
  buffers: WebGLBuffer[];
  readonly count: number;
}

interface TargetRecord {
  readonly handle: TargetHandle;
  /** One texture per colour attachment. */
  textures: WebGLTexture[];
  depth: WebGLRenderbuffer | null;
  framebuffer: WebGLFramebuffer | null;
}

type AnyCanvas = HTMLCanvasElement | OffscreenCanvas;

/** A Device on WebGL2; see the file comment for context-loss behaviour. */
export class WebGL2Device implements Device {
  readonly canvas: AnyCanvas;
  readonly gl: WebGL2RenderingContext;
  private infoCache: DeviceInfo | null = null;
  private compiles = 0;
  private links = 0;
  private drawCount = 0;
  private nextId = 1;
  private readonly programs = new Map<number, ProgramRecord>();
  private readonly pending = new Map<number, ProgramRecord>();
  private readonly meshes = new Map<number, MeshRecord>();
  private readonly targets = new Map<number, TargetRecord>();
  private readonly listeners = new Set<(event: ContextEvent) => void>();
  private parallel: object | null = null;
  private floatOk = false;
  private lostFlag = false;
  private disposed = false;
  private display = false;
  private currentProgram: WebGLProgram | null = null;
  private readonly onLost = (event: Event) => {
    // Without preventDefault the browser never restores the context.
    event.preventDefault();
    this.lostFlag = true;
    this.forgetGlObjects();
    this.emit('lost');
  };
  private readonly onRestored = () => {
    this.lostFlag = false;
    this.setUpContext();
    this.rebuildAfterRestore();
    this.emit('restored');
  };

  constructor(canvas: AnyCanvas, options: WebGL2DeviceOptions = {}) {
    this.canvas = canvas;
    const attributes: WebGLContextAttributes = {
      alpha: true,
      antialias: options.antialias ?? false,
      depth: true,
      premultipliedAlpha: false,
      preserveDrawingBuffer: options.preserveDrawingBuffer ?? true,
    };
    const gl = canvas.getContext('webgl2', attributes) as WebGL2RenderingContext | null;
    if (!gl) {
      throw new Error(
        'WebGL2 is not available in this browser (getContext("webgl2") returned null); previews need WebGL2 — try a current Chrome, Firefox or Safari, or enable hardware acceleration.',
      );
    }
    this.gl = gl;
    canvas.addEventListener('webglcontextlost', this.onLost as EventListener);
    canvas.addEventListener('webglcontextrestored', this.onRestored as EventListener);
    this.setUpContext();
  }

  /** Renderer strings and limits, read once. */
  get info(): DeviceInfo {
    if (!this.infoCache) {
      const gl = this.gl;
      const debug = gl.getExtension('WEBGL_debug_renderer_info');
      const renderer = debug ? gl.getParameter(debug.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER);
      this.infoCache = {
        kind: 'webgl2',
        renderer: String(renderer ?? 'unknown'),
        version: String(gl.getParameter(gl.VERSION) ?? 'unknown'),
        maxTextureSize: Number(gl.getParameter(gl.MAX_TEXTURE_SIZE) ?? 0),
        maxRenderbufferSize: Number(gl.getParameter(gl.MAX_RENDERBUFFER_SIZE) ?? 0),
      };
    }
    return this.infoCache;
  }

  /** A snapshot of the counters (compare two snapshots to see what an operation cost). */
  get stats(): DeviceStats {
    return { shaderCompiles: this.compiles, programLinks: this.links, draws: this.drawCount };
  }

  /** Whether the context is lost right now (draws are skipped until it is restored). */
  get lost(): boolean {
    return this.lostFlag || this.gl.isContextLost();
  }

  /** Whether RGBA32F targets can be rendered to (EXT_color_buffer_float). */
  get floatTargets(): boolean {
    return this.floatOk;
  }

  /** Whether compiles can finish in the background (KHR_parallel_shader_compile). */
  get parallelCompile(): boolean {
    return this.parallel !== null;
  }

  /** Listens for context loss and restoration; returns the unsubscribe function. */
  onContextEvent(listener: (event: ContextEvent) => void): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  createProgram(vertexSource: string, fragmentSource: string): ProgramResult {
    const pending = this.beginProgram(vertexSource, fragmentSource);
    return this.finishProgram(pending, true) as ProgramResult;
  }

  /** Issues compile and link without waiting for them; poll with `pollProgram`. */
  beginProgram(vertexSource: string, fragmentSource: string): PendingProgram {
    const record: ProgramRecord = { vertexSource, fragmentSource, program: null, shaders: [], locations: new Map() };
    const id = this.nextId++;
    this.pending.set(id, record);
    if (!this.lost) this.issueBuild(record);
    return { id };
  }

  /** The result once the driver has finished, or null while it is still compiling. */
  pollProgram(pending: PendingProgram): ProgramResult | null {
    return this.finishProgram(pending, false);
  }

  deleteProgram(program: ProgramHandle): void {
    const record = this.programs.get(program.id) ?? this.pending.get(program.id);
    if (!record) return;
    this.releaseProgram(record);
    this.programs.delete(program.id);
    this.pending.delete(program.id);
  }

  createMesh(data: MeshData): MeshHandle {
    const count = data.indices ? data.indices.length : data.positions.length / 3;
    const record: MeshRecord = { data, vao: null, buffers: [], count };
    const id = this.nextId++;
    this.meshes.set(id, record);
    if (!this.lost) this.buildMesh(record);
    return { id };
  }

  deleteMesh(mesh: MeshHandle): void {
    const record = this.meshes.get(mesh.id);
    if (!record) return;
    this.releaseMesh(record);
    this.meshes.delete(mesh.id);
  }

  createTarget(width: number, height: number, format: TargetFormat | readonly TargetFormat[]): TargetHandle {
    const formats = attachmentFormats(format);
    if (formats.includes('rgba32f') && !this.floatOk) {
      throw new Error(
        'RGBA32F render targets need the WebGL extension EXT_color_buffer_float, which this browser does not offer; use an rgba8 target (values are then clamped to [0, 1]).',
      );
    }
    const w = Math.max(1, Math.floor(width));
    const h = Math.max(1, Math.floor(height));
    const handle: TargetHandle = {
      id: this.nextId++,
      width: w,
      height: h,
      format: formats[0],
      ...(formats.length > 1 ? { attachments: formats } : {}),
    };
    const record: TargetRecord = { handle, textures: [], depth: null, framebuffer: null };
    this.targets.set(handle.id, record);
    if (!this.lost) this.buildTarget(record);
    return handle;
  }

  deleteTarget(target: TargetHandle): void {
    const record = this.targets.get(target.id);
    if (!record) return;
    this.releaseTarget(record);
    this.targets.delete(target.id);
  }

  draw(params: DrawParams): void {
    if (this.lost || this.disposed) return;
    const gl = this.gl;
    const program = this.programs.get(params.program.id);
    const mesh = this.meshes.get(params.mesh.id);
    if (!program)
      throw new Error(
        `draw: program ${params.program.id} does not exist (deleted, or not finished: call pollProgram until it returns a result).`,
      );
    if (!mesh) throw new Error(`draw: mesh ${params.mesh.id} does not exist (deleted?).`);
    if (!program.program) this.rebuildProgram(program);
    if (!mesh.vao) this.buildMesh(mesh);
    let width = gl.drawingBufferWidth;
    let height = gl.drawingBufferHeight;
    if (params.target) {
      const target = this.targets.get(params.target.id);
      if (!target) throw new Error(`draw: target ${params.target.id} does not exist (deleted?).`);
      if (!target.framebuffer) this.buildTarget(target);
      gl.bindFramebuffer(gl.FRAMEBUFFER, target.framebuffer);
      width = target.handle.width;
      height = target.handle.height;
    } else {
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    }
    const [x, y, w, h] = params.viewport ?? [0, 0, width, height];
    gl.viewport(x, y, w, h);
    // Clear only the viewport: tiles and scratch-buffer users share one framebuffer.
    if (params.clear) clearViewport(gl, [x, y, w, h], params.clear);
    if (params.depthTest) gl.enable(gl.DEPTH_TEST);
    else gl.disable(gl.DEPTH_TEST);
    if (this.currentProgram !== program.program) {
      gl.useProgram(program.program);
      this.currentProgram = program.program;
    }
    for (const name of Object.keys(params.uniforms)) this.upload(program, name, params.uniforms[name]);
    gl.bindVertexArray(mesh.vao);
    const mode = mesh.data.mode === 'points' ? gl.POINTS : gl.TRIANGLES;
    if (mesh.data.indices) gl.drawElements(mode, mesh.count, gl.UNSIGNED_INT, 0);
    else gl.drawArrays(mode, 0, mesh.count);
    gl.bindVertexArray(null);
    this.drawCount++;
  }

  readPixels(
    target: TargetHandle,
    rect?: readonly [number, number, number, number],
    attachment = 0,
  ): Uint8Array | Float32Array {
    const record = this.targets.get(target.id);
    if (!record) throw new Error(`readPixels: target ${target.id} does not exist (deleted?).`);
    const formats = targetAttachments(target);
    if (!Number.isInteger(attachment) || attachment < 0 || attachment >= formats.length)
      throw new RangeError(
        `readPixels: target ${target.id} has attachments 0 to ${formats.length - 1}, not ${attachment}`,
      );
    const [x, y, w, h] = rect ?? [0, 0, target.width, target.height];
    const float = formats[attachment] === 'rgba32f';
    const out = float ? new Float32Array(w * h * 4) : new Uint8Array(w * h * 4);
    if (this.lost) return out;
    const gl = this.gl;
    if (!record.framebuffer) this.buildTarget(record);
    gl.bindFramebuffer(gl.FRAMEBUFFER, record.framebuffer);
    gl.readBuffer(gl.COLOR_ATTACHMENT0 + attachment);
    gl.readPixels(x, y, w, h, gl.RGBA, float ? gl.FLOAT : gl.UNSIGNED_BYTE, out);
    return out;
  }

  /** Reads the canvas's own drawing buffer (rows bottom-to-top), e.g. to check what the main preview shows. */
  readCanvasPixels(rect?: readonly [number, number, number, number]): Uint8Array {
    const gl = this.gl;
    const [x, y, w, h] = rect ?? [0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight];
    const out = new Uint8Array(w * h * 4);
    if (this.lost) return out;
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.readPixels(x, y, w, h, gl.RGBA, gl.UNSIGNED_BYTE, out);
    return out;
  }

  /**
   * Marks the canvas as something the page shows (a main preview drawing straight into
   * it): others must then not use the default framebuffer as scratch space.
   */
  useCanvasAsDisplay(): void {
    this.display = true;
  }

  /** Whether the default framebuffer may be drawn into and snapshotted as scratch space. */
  get canvasIsScratch(): boolean {
    return !this.display && typeof createImageBitmap === 'function';
  }

  /** Grows (never shrinks) the drawing buffer to at least width x height, so scratch users do not reallocate it back and forth. */
  ensureCanvasSize(width: number, height: number): void {
    this.setCanvasSize(Math.max(this.canvas.width, width), Math.max(this.canvas.height, height));
  }

  /**
   * A GPU-side copy of a rectangle of the drawing buffer (GL coordinates, y up), taken now:
   * drawing on afterwards does not change it. No read-back, so the CPU never waits for the
   * GPU; the promise resolves shortly after. Rejects while the context is lost.
   */
  snapshot(rect: readonly [number, number, number, number]): Promise<ImageBitmap> {
    const [x, y, w, h] = rect;
    if (this.lost) return Promise.reject(new Error('snapshot: the WebGL context is lost'));
    return createImageBitmap(this.canvas, x, this.canvas.height - y - h, w, h);
  }

  /** Marks the end of the work issued so far (and starts it); poll with `fenceDone`. Null while lost. */
  fence(): WebGLSync | null {
    if (this.lost) return null;
    const sync = this.gl.fenceSync(this.gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
    this.gl.flush();
    return sync;
  }

  /** Whether the GPU has finished everything before `sync` (never blocks); frees it once done. */
  fenceDone(sync: WebGLSync): boolean {
    if (this.lost) return true;
    const gl = this.gl;
    if (gl.getSyncParameter(sync, gl.SYNC_STATUS) !== gl.SIGNALED) return false;
    gl.deleteSync(sync);
    return true;
  }

  /** Sets the canvas's drawing-buffer size (a resize clears it, so only when it changes). */
  setCanvasSize(width: number, height: number): void {
    const w = Math.max(1, Math.floor(width));
    const h = Math.max(1, Math.floor(height));
    if (this.canvas.width !== w) this.canvas.width = w;
    if (this.canvas.height !== h) this.canvas.height = h;
  }

  /** Asks the browser to free the context now (WEBGL_lose_context) rather than at garbage collection; call after dispose(). */
  releaseContext(): void {
    this.gl.getExtension('WEBGL_lose_context')?.loseContext();
  }

  dispose(): void {
    if (this.disposed) return;
    for (const record of this.programs.values()) this.releaseProgram(record);
    for (const record of this.pending.values()) this.releaseProgram(record);
    for (const record of this.meshes.values()) this.releaseMesh(record);
    for (const record of this.targets.values()) this.releaseTarget(record);
    this.programs.clear();
    this.pending.clear();
    this.meshes.clear();
    this.targets.clear();
    this.canvas.removeEventListener('webglcontextlost', this.onLost as EventListener);
    this.canvas.removeEventListener('webglcontextrestored', this.onRestored as EventListener);
    this.listeners.clear();
    this.disposed = true;
  }

  private setUpContext(): void {
    const gl = this.gl;
    this.floatOk = gl.getExtension('EXT_color_buffer_float') !== null;
    this.parallel = gl.getExtension('KHR_parallel_shader_compile');
    this.currentProgram = null;
    gl.pixelStorei(gl.PACK_ALIGNMENT, 1);
  }

  private emit(event: ContextEvent): void {
    for (const listener of [...this.listeners]) listener(event);
  }

  private issueBuild(record: ProgramRecord): void {
    const gl = this.gl;
    const vs = gl.createShader(gl.VERTEX_SHADER);
    const fs = gl.createShader(gl.FRAGMENT_SHADER);
    const program = gl.createProgram();
    if (!vs || !fs || !program) return; // context lost mid-call; rebuilt on restore
    gl.shaderSource(vs, record.vertexSource);
    gl.shaderSource(fs, record.fragmentSource);
    gl.compileShader(vs);
    gl.compileShader(fs);
    this.compiles += 2;
    gl.attachShader(program, vs);
    gl.attachShader(program, fs);
    for (const [name, location] of Object.entries(ATTRIBUTE_LOCATIONS)) gl.bindAttribLocation(program, location, name);
    gl.linkProgram(program);
    this.links++;
    record.program = program;
    record.shaders = [vs, fs];
    record.locations.clear();
  }

  private finishProgram(pending: PendingProgram, wait: boolean): ProgramResult | null {
    const done = this.programs.get(pending.id);
    if (done) return { ok: true, program: { id: pending.id } };
    const record = this.pending.get(pending.id);
    if (!record)
      return {
        ok: false,
        error: { stage: 'link', log: `program ${pending.id} was deleted before it finished linking` },
      };
    const gl = this.gl;
    if (this.lost || !record.program) {
      this.pending.delete(pending.id);
      return {
        ok: false,
        error: {
          stage: 'link',
          log: 'the WebGL context is lost; the program will be built again once the browser restores it',
        },
      };
    }
    if (!wait && this.parallel && !gl.getProgramParameter(record.program, COMPLETION_STATUS_KHR)) return null;
    this.pending.delete(pending.id);
    if (gl.getProgramParameter(record.program, gl.LINK_STATUS)) {
      // Shaders are no longer needed once linked; keeping them wastes driver memory.
      for (const shader of record.shaders) {
        gl.detachShader(record.program, shader);
        gl.deleteShader(shader);
      }
      record.shaders = [];
      this.programs.set(pending.id, record);
      return { ok: true, program: { id: pending.id } };
    }
    const error = this.programError(record);
    this.releaseProgram(record);
    return { ok: false, error };
  }

  /** Programs come back lazily after a context restore: the first draw pays for its own compile. */
  private rebuildProgram(record: ProgramRecord): void {
    this.issueBuild(record);
    if (!record.program) return;
    for (const shader of record.shaders) {
      this.gl.detachShader(record.program, shader);
      this.gl.deleteShader(shader);
    }
    record.shaders = [];
  }

  private programError(record: ProgramRecord): ProgramError {
    const gl = this.gl;
    const [vs, fs] = record.shaders;
    if (fs && !gl.getShaderParameter(fs, gl.COMPILE_STATUS))
      return { stage: 'fragment', log: gl.getShaderInfoLog(fs) ?? '' };
    if (vs && !gl.getShaderParameter(vs, gl.COMPILE_STATUS))
      return { stage: 'vertex', log: gl.getShaderInfoLog(vs) ?? '' };
    return {
      stage: 'link',
      log: (record.program && gl.getProgramInfoLog(record.program)) || 'link failed without a log',
    };
  }

  private releaseProgram(record: ProgramRecord): void {
    const gl = this.gl;
    for (const shader of record.shaders) gl.deleteShader(shader);
    if (record.program) {
      if (this.currentProgram === record.program) this.currentProgram = null;
      gl.deleteProgram(record.program);
    }
    record.program = null;
    record.shaders = [];
    record.locations.clear();
  }

  private location(record: ProgramRecord, name: string): WebGLUniformLocation | null {
    let location = record.locations.get(name);
    if (location === undefined) {
      location = record.program ? this.gl.getUniformLocation(record.program, name) : null;
      record.locations.set(name, location);
    }
    return location;
  }

  private upload(record: ProgramRecord, name: string, input: UniformInput): void {
    const location = this.location(record, name);
    // Uniforms the GLSL compiler optimised away have no location: nothing to set.
    if (location === null) return;
    uploadUniform(this.gl, location, input.type, input.value);
  }

  private buildMesh(record: MeshRecord): void {
    const gl = this.gl;
    const vao = gl.createVertexArray();
    if (!vao) return;
    gl.bindVertexArray(vao);
    const attribute = (location: number, data: Float32Array, size: number) => {
      const buffer = gl.createBuffer();
      if (!buffer) return;
      record.buffers.push(buffer);
      gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
      gl.bufferData(gl.ARRAY_BUFFER, data, gl.STATIC_DRAW);
      gl.enableVertexAttribArray(location);
      gl.vertexAttribPointer(location, size, gl.FLOAT, false, 0, 0);
    };
    attribute(ATTRIBUTE_LOCATIONS.a_position, record.data.positions, 3);
    attribute(ATTRIBUTE_LOCATIONS.a_normal, record.data.normals, 3);
    attribute(ATTRIBUTE_LOCATIONS.a_uv, record.data.uvs, 2);
    // Without tangents a_tangent reads the generic attribute, (0, 0, 0, 1) unless set.
    if (record.data.tangents) attribute(ATTRIBUTE_LOCATIONS.a_tangent, record.data.tangents, 4);
    if (record.data.indices) {
      const buffer = gl.createBuffer();
      if (buffer) {
        record.buffers.push(buffer);
        gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, buffer);
        gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, record.data.indices, gl.STATIC_DRAW);
      }
    }
    gl.bindVertexArray(null);
    gl.bindBuffer(gl.ARRAY_BUFFER, null);
    record.vao = vao;
  }

  private releaseMesh(record: MeshRecord): void {
    const gl = this.gl;
    if (record.vao) gl.deleteVertexArray(record.vao);
    for (const buffer of record.buffers) gl.deleteBuffer(buffer);
    record.vao = null;
    record.buffers = [];
  }

  private buildTarget(record: TargetRecord): void {
    const gl = this.gl;
    const { width, height } = record.handle;
    const formats = targetAttachments(record.handle);
    const textures = formats.map(() => gl.createTexture());
    const depth = gl.createRenderbuffer();
    const framebuffer = gl.createFramebuffer();
    if (textures.some((t) => !t) || !depth || !framebuffer) return;
    gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
    formats.forEach((format, i) => {
      gl.bindTexture(gl.TEXTURE_2D, textures[i]);
      // Float32 textures are not filterable without OES_texture_float_linear: sample NEAREST.
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
      gl.texStorage2D(gl.TEXTURE_2D, 1, format === 'rgba32f' ? gl.RGBA32F : gl.RGBA8, width, height);
      gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0 + i, gl.TEXTURE_2D, textures[i], 0);
    });
    // Output location i writes attachment i.
    if (formats.length > 1) gl.drawBuffers(formats.map((_, i) => gl.COLOR_ATTACHMENT0 + i));
    gl.bindRenderbuffer(gl.RENDERBUFFER, depth);
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT24, width, height);
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, depth);
    const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.bindTexture(gl.TEXTURE_2D, null);
    gl.bindRenderbuffer(gl.RENDERBUFFER, null);
    if (status !== gl.FRAMEBUFFER_COMPLETE && !gl.isContextLost()) {
      for (const t of textures) gl.deleteTexture(t);
      gl.deleteRenderbuffer(depth);
      gl.deleteFramebuffer(framebuffer);
      throw new Error(
        `createTarget: a ${width}x${height} ${formats.join(' + ')} framebuffer is incomplete (status 0x${status.toString(16)}); try a smaller size or an rgba8 target.`,
      );
    }
    record.textures = textures as WebGLTexture[];
    record.depth = depth;
    record.framebuffer = framebuffer;
  }

  private releaseTarget(record: TargetRecord): void {
    const gl = this.gl;
    for (const t of record.textures) gl.deleteTexture(t);
    if (record.depth) gl.deleteRenderbuffer(record.depth);
    if (record.framebuffer) gl.deleteFramebuffer(record.framebuffer);
    record.textures = [];
    record.depth = null;
    record.framebuffer = null;
  }

  /** After a loss every GL object is dead: drop the references so nothing uses them. */
  private forgetGlObjects(): void {
    for (const record of this.programs.values()) {
      record.program = null;
      record.shaders = [];
      record.locations.clear();
    }
    for (const record of this.pending.values()) {
      record.program = null;
      record.shaders = [];
    }
    for (const record of this.meshes.values()) {
      record.vao = null;
      record.buffers = [];
    }
    for (const record of this.targets.values()) {
      record.textures = [];
      record.depth = null;
      record.framebuffer = null;
    }
    this.currentProgram = null;
  }

  /** Meshes and targets are cheap and rebuilt now; programs wait for their next draw. */
  private rebuildAfterRestore(): void {
    for (const record of this.meshes.values()) this.buildMesh(record);
    for (const record of this.targets.values()) this.buildTarget(record);
    for (const record of this.pending.values()) this.issueBuild(record);
  }
}
