/**
 * The Device interface over the native Mesa EGL addon: the same calls the WebGL2
 * renderer answers, headless. Counts compiles, links and draws like WebGL2Device so
 * the same tests hold on both.
 */
import type {
  Device,
  DeviceInfo,
  DeviceStats,
  DrawParams,
  MeshData,
  MeshHandle,
  ProgramHandle,
  ProgramResult,
  TargetFormat,
  TargetHandle,
  UniformInput,
  UniformKind,
} from '../render/Device';
import { attachmentFormats, targetAttachments } from '../render/Device';
import { loadAddon, type NativeContext, type NativeInfo } from './addon';

interface ProgramRecord {
  readonly locations: Map<string, number>;
}

interface MeshRecord {
  readonly count: number;
  readonly indexed: boolean;
  readonly points: boolean;
}

/** Native uniform kinds and the floats per element of each Device uniform kind. */
const KINDS: Readonly<Record<UniformKind, readonly [kind: number, width: number]>> = {
  float: [0, 1],
  vec2: [1, 2],
  vec3: [2, 3],
  vec4: [3, 4],
  int: [4, 1],
  bool: [4, 1],
  mat3: [5, 9],
  mat4: [6, 16],
  'float[16]': [0, 1],
  'vec4[16]': [3, 4],
};

/** A Device on a surfaceless Mesa EGL context (OpenGL ES 3, llvmpipe on machines without a GPU). */
export class EglDevice implements Device {
  readonly info: DeviceInfo;
  /** Everything the driver reports, for manifests and capability checks. */
  readonly native: NativeInfo;
  private readonly gl: NativeContext;
  private compiles = 0;
  private links = 0;
  private drawCount = 0;
  private disposed = false;
  private readonly programs = new Map<number, ProgramRecord>();
  private readonly meshes = new Map<number, MeshRecord>();
  private readonly targets = new Map<number, TargetHandle>();

  /** Opens the display and context; throws an actionable Error when EGL or Mesa is missing. */
  constructor() {
    const { Context } = loadAddon();
    this.gl = new Context();
    this.native = this.gl.info();
    this.info = {
      kind: 'mesa-egl',
      renderer: this.native.renderer,
      version: this.native.version,
      maxTextureSize: this.native.maxTextureSize,
      maxRenderbufferSize: this.native.maxRenderbufferSize,
    };
  }

  get stats(): DeviceStats {
    return { shaderCompiles: this.compiles, programLinks: this.links, draws: this.drawCount };
  }

  /** Whether RGBA32F targets can be rendered to (GL_EXT_color_buffer_float). */
  get floatTargets(): boolean {
    return this.native.colorBufferFloat;
  }

  createProgram(vertexSource: string, fragmentSource: string): ProgramResult {
    this.alive();
    const result = this.gl.createProgram(vertexSource, fragmentSource);
    // A stage that failed stops the chain: count only the compiles and links issued.
    if (typeof result === 'number') {
      this.compiles += 2;
      this.links += 1;
      this.programs.set(result, { locations: new Map() });
      return { ok: true, program: { id: result } };
    }
    this.compiles += result.stage === 'vertex' ? 1 : 2;
    if (result.stage === 'link') this.links += 1;
    return { ok: false, error: { stage: result.stage, log: result.log } };
  }

  deleteProgram(program: ProgramHandle): void {
    if (this.disposed || !this.programs.delete(program.id)) return;
    this.gl.deleteProgram(program.id);
  }

  createMesh(mesh: MeshData): MeshHandle {
    this.alive();
    const id = this.gl.createMesh(mesh.positions, mesh.normals, mesh.uvs, mesh.indices ?? null, mesh.tangents ?? null);
    const indexed = mesh.indices !== undefined;
    const count = indexed ? mesh.indices!.length : mesh.positions.length / 3;
    this.meshes.set(id, { count, indexed, points: mesh.mode === 'points' });
    return { id };
  }

  deleteMesh(mesh: MeshHandle): void {
    if (this.disposed || !this.meshes.delete(mesh.id)) return;
    this.gl.deleteMesh(mesh.id);
  }

  /** `depth` (an EGL-only extra): attach a depth buffer; default true, as 3D shapes need one. */
  createTarget(
    width: number,
    height: number,
    format: TargetFormat | readonly TargetFormat[],
    depth = true,
  ): TargetHandle {
    this.alive();
    const formats = attachmentFormats(format);
    const max = this.info.maxRenderbufferSize;
    if (
      !Number.isInteger(width) ||
      !Number.isInteger(height) ||
      width < 1 ||
      height < 1 ||
      width > max ||
      height > max
    ) {
      throw new RangeError(
        `texgraph: a ${width}x${height} target is not possible: sizes must be whole numbers from 1 to GL_MAX_RENDERBUFFER_SIZE (${max}); render larger images in tiles.`,
      );
    }
    const codes = formats.map((f) => (f === 'rgba32f' ? 1 : 0));
    const id = this.gl.createTarget(width, height, codes.length === 1 ? codes[0] : codes, depth);
    const handle: TargetHandle = {
      id,
      width,
      height,
      format: formats[0],
      ...(formats.length > 1 ? { attachments: formats } : {}),
    };
    this.targets.set(id, handle);
    return handle;
  }

  deleteTarget(target: TargetHandle): void {
    if (this.disposed || !this.targets.delete(target.id)) return;
    this.gl.deleteTarget(target.id);
  }

  draw(params: DrawParams): void {
    this.alive();
    const program = this.programs.get(params.program.id);
    const mesh = this.meshes.get(params.mesh.id);
    if (!program) throw new Error(`draw: program ${params.program.id} does not exist (deleted?).`);
    if (!mesh) throw new Error(`draw: mesh ${params.mesh.id} does not exist (deleted?).`);
    if (!params.target)
      throw new Error('draw: the EGL device has no default framebuffer; pass a target from createTarget().');
    const target = this.targets.get(params.target.id);
    if (!target) throw new Error(`draw: target ${params.target.id} does not exist (deleted?).`);
    const gl = this.gl;
    gl.bindTarget(target.id);
    const [x, y, w, h] = params.viewport ?? [0, 0, target.width, target.height];
    gl.viewport(x, y, w, h);
    if (params.clear) gl.clear(params.clear[0], params.clear[1], params.clear[2], params.clear[3]);
    gl.depthTest(params.depthTest === true);
    gl.useProgram(params.program.id);
    for (const name of Object.keys(params.uniforms))
      this.upload(params.program.id, program, name, params.uniforms[name]);
    gl.drawMesh(params.mesh.id, mesh.points ? 1 : 0, mesh.count, mesh.indexed);
    this.drawCount++;
  }

  readPixels(
    target: TargetHandle,
    rect?: readonly [number, number, number, number],
    attachment = 0,
  ): Uint8Array | Float32Array {
    const [x, y, w, h] = rect ?? [0, 0, target.width, target.height];
    const format = targetAttachments(target)[attachment];
    const out = format === 'rgba32f' ? new Float32Array(w * h * 4) : new Uint8Array(w * h * 4);
    this.readPixelsInto(target, [x, y, w, h], out, w, attachment);
    return out;
  }

  /**
   * Reads a rectangle into `dest` with `rowLength` pixels per destination row, so tiles
   * land side by side in one strip without a copy. Rows bottom-to-top; `attachment` picks
   * the colour attachment (0 when absent): a Uint8Array for RGBA8, a Float32Array for RGBA32F.
   */
  readPixelsInto(
    target: TargetHandle,
    rect: readonly [number, number, number, number],
    dest: Uint8Array | Float32Array,
    rowLength: number,
    attachment = 0,
  ): void {
    this.alive();
    if (!this.targets.has(target.id)) throw new Error(`readPixels: target ${target.id} does not exist (deleted?).`);
    const count = targetAttachments(target).length;
    if (!Number.isInteger(attachment) || attachment < 0 || attachment >= count)
      throw new RangeError(`readPixels: target ${target.id} has attachments 0 to ${count - 1}, not ${attachment}`);
    const [x, y, w, h] = rect;
    this.gl.readPixels(target.id, x, y, w, h, dest, rowLength, attachment);
  }

  /** Waits for queued GL work (benchmarks time complete frames). */
  finish(): void {
    this.alive();
    this.gl.finish();
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.gl.dispose();
    this.programs.clear();
    this.meshes.clear();
    this.targets.clear();
  }

  private alive(): void {
    if (this.disposed) throw new Error('texgraph: the EGL device was disposed; create a new EglDevice.');
  }

  private upload(id: number, program: ProgramRecord, name: string, input: UniformInput): void {
    let location = program.locations.get(name);
    if (location === undefined) {
      location = this.gl.uniformLocation(id, name);
      program.locations.set(name, location);
    }
    // Uniforms the GLSL compiler optimised away have no location: nothing to set.
    if (location < 0) return;
    const [kind, width] = KINDS[input.type];
    const v = input.value;
    if (kind === 4) {
      const n = typeof v === 'boolean' ? (v ? 1 : 0) : typeof v === 'number' ? v : Number(v[0] ?? 0);
      this.gl.uniform(location, 4, Int32Array.of(input.type === 'bool' ? (n !== 0 ? 1 : 0) : Math.trunc(n)), 1);
      return;
    }
    const values =
      v instanceof Float32Array
        ? v
        : typeof v === 'number' || typeof v === 'boolean'
          ? Float32Array.of(Number(v))
          : Float32Array.from(v);
    const count = Math.floor(values.length / width);
    if (count < 1)
      throw new Error(`draw: uniform ${name} (${input.type}) needs at least ${width} numbers, got ${values.length}.`);
    this.gl.uniform(location, kind, values, count);
  }
}
