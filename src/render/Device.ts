/**
 * The GPU device interface shared by the WebGL2 renderer (browser) and the Mesa EGL
 * addon (Node). Everything above it (preview scheduler, shapes, CLI) is written once
 * against this interface. Calls are synchronous, like the GL they wrap.
 */

/** What the device is; goes into golden-image manifests. */
export interface DeviceInfo {
  /** 'webgl2' or 'mesa-egl'. */
  readonly kind: string;
  /** GL_RENDERER, e.g. 'llvmpipe (LLVM 15.0.6, 256 bits)'. */
  readonly renderer: string;
  /** GL_VERSION. */
  readonly version: string;
  readonly maxTextureSize: number;
  readonly maxRenderbufferSize: number;
}

/** Counts the tests and the debug overlay read: a parameter edit must not add compiles or links. */
export interface DeviceStats {
  readonly shaderCompiles: number;
  readonly programLinks: number;
  readonly draws: number;
}

/** Opaque handles; each device defines what is inside. */
export interface ProgramHandle {
  readonly id: number;
}
export interface MeshHandle {
  readonly id: number;
}
export interface TargetHandle {
  readonly id: number;
  readonly width: number;
  readonly height: number;
  /** The format of colour attachment 0. */
  readonly format: TargetFormat;
  /** Every colour attachment's format, when the target has more than one (multiple render targets). */
  readonly attachments?: readonly TargetFormat[];
}

/** RGBA8 for images, RGBA32F for sampling values. */
export type TargetFormat = 'rgba8' | 'rgba32f';

/** Colour attachments a target may have: GL_MAX_DRAW_BUFFERS is at least 4 in OpenGL ES 3.0 and WebGL2. */
export const MAX_ATTACHMENTS = 4;

/** The formats of each colour attachment of `target`. */
export function targetAttachments(target: TargetHandle): readonly TargetFormat[] {
  return target.attachments ?? [target.format];
}

/** The formats of a createTarget call as a list, checked: 1 to MAX_ATTACHMENTS of them. */
export function attachmentFormats(format: TargetFormat | readonly TargetFormat[]): readonly TargetFormat[] {
  const formats = typeof format === 'string' ? [format] : format;
  if (formats.length < 1 || formats.length > MAX_ATTACHMENTS)
    throw new RangeError(
      `createTarget: a target has 1 to ${MAX_ATTACHMENTS} colour attachments, got ${formats.length}`,
    );
  for (const f of formats)
    if (f !== 'rgba8' && f !== 'rgba32f')
      throw new RangeError(`createTarget: unknown format "${String(f)}"; use 'rgba8' or 'rgba32f'`);
  return formats;
}

/** A shader stage's failure, with the driver's info log (lines refer to that stage's source). */
export interface ProgramError {
  readonly stage: 'vertex' | 'fragment' | 'link';
  readonly log: string;
}

export type ProgramResult =
  { readonly ok: true; readonly program: ProgramHandle } | { readonly ok: false; readonly error: ProgramError };

/**
 * Triangle (or point) geometry. Attributes: a_position (vec3), a_normal (vec3), a_uv (vec2)
 * and, when `tangents` is given, a_tangent (vec4: xyz and the bitangent's sign).
 */
export interface MeshData {
  readonly positions: Float32Array;
  readonly normals: Float32Array;
  readonly uvs: Float32Array;
  /** xyzw per vertex, bound to a_tangent; absent: a shader reading a_tangent gets (0, 0, 0, 1). */
  readonly tangents?: Float32Array;
  /** Triangle indices; absent for non-indexed draws. */
  readonly indices?: Uint32Array;
  readonly mode?: 'triangles' | 'points';
}

/** A uniform value: numbers for float/int/bool, flat arrays for vectors, matrices and arrays. */
export type UniformValue = number | boolean | readonly number[] | Float32Array;

/** Uniform type information the device needs to upload a value. */
export type UniformKind =
  'float' | 'vec2' | 'vec3' | 'vec4' | 'int' | 'bool' | 'mat3' | 'mat4' | 'float[16]' | 'vec4[16]';

export interface UniformInput {
  readonly type: UniformKind;
  readonly value: UniformValue;
}

export interface DrawParams {
  readonly program: ProgramHandle;
  readonly mesh: MeshHandle;
  /** Where to draw; null for the default framebuffer (a WebGL canvas). */
  readonly target: TargetHandle | null;
  readonly uniforms: Readonly<Record<string, UniformInput>>;
  /** [x, y, width, height] in target pixels; the whole target when absent. */
  readonly viewport?: readonly [number, number, number, number];
  /** Clear colour (and depth) before drawing; no clear when absent. */
  readonly clear?: readonly [number, number, number, number];
  readonly depthTest?: boolean;
}

/** A GPU device: compiles programs, holds meshes and render targets, draws, reads back. */
export interface Device {
  readonly info: DeviceInfo;
  readonly stats: DeviceStats;
  createProgram(vertexSource: string, fragmentSource: string): ProgramResult;
  deleteProgram(program: ProgramHandle): void;
  createMesh(mesh: MeshData): MeshHandle;
  deleteMesh(mesh: MeshHandle): void;
  /**
   * A render target; several formats give one colour attachment each (multiple render
   * targets: fragment output location i writes attachment i, so one draw fills them all).
   * At most 4 attachments, the minimum GL_MAX_DRAW_BUFFERS of OpenGL ES 3.0 and WebGL2.
   */
  createTarget(width: number, height: number, format: TargetFormat | readonly TargetFormat[]): TargetHandle;
  deleteTarget(target: TargetHandle): void;
  draw(params: DrawParams): void;
  /** Reads a rectangle (whole target when absent) of colour attachment `attachment` (0 when absent), rows bottom-to-top as GL returns them. */
  readPixels(
    target: TargetHandle,
    rect?: readonly [number, number, number, number],
    attachment?: number,
  ): Uint8Array | Float32Array;
  /** Frees everything; the device is unusable afterwards. */
  dispose(): void;
}
