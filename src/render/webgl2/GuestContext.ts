/**
 * texgraph's GL objects in a WebGL2 context that belongs to someone else (three.js, the
 * page's own renderer): programs, one vertex array per shape, a framebuffer and the
 * renderer's own texture. Every draw saves and restores the state it touches (hostState)
 * and no GL state is assumed between calls, so the host's state cache stays true. After
 * a context loss, forget() drops the dead objects; they are made again on the next use.
 */
import type { MeshData, UniformInput } from '../Device';
import { shapeMesh, type Shape } from '../shapes/shapeMesh';
import { ATTRIBUTE_LOCATIONS } from './WebGL2Device';
import { clearViewport } from './clearViewport';
import { asGuest } from './hostState';
import { uploadUniform } from './uploadUniform';

/** A linked program and the locations of its uniforms, looked up once. */
export interface GuestProgram {
  readonly program: WebGLProgram;
  readonly locations: Map<string, WebGLUniformLocation | null>;
}

/** A program, or the stage that failed with the driver's log ('lost' when the context is gone). */
export type GuestProgramResult =
  | { readonly ok: true; readonly program: GuestProgram }
  | { readonly ok: false; readonly stage: 'vertex' | 'fragment' | 'link' | 'lost'; readonly log: string };

/** One draw: a program over a shape, into the canvas, a framebuffer of the host's, or a texture. */
export interface GuestDraw {
  readonly program: GuestProgram;
  readonly shape: Shape;
  readonly uniforms: Readonly<Record<string, UniformInput>>;
  /** [x, y, width, height] in the framebuffer's pixels (see defaultViewport). */
  readonly viewport: readonly [number, number, number, number];
  /** Solids: clear the viewport to this colour (and depth) first and test depth. */
  readonly clear?: readonly [number, number, number, number];
}

interface ShapeArrays {
  readonly vao: WebGLVertexArrayObject;
  readonly buffers: readonly WebGLBuffer[];
  readonly count: number;
  readonly indexed: boolean;
}

interface OwnTexture {
  readonly texture: WebGLTexture;
  readonly width: number;
  readonly height: number;
  readonly mipmaps: boolean;
}

/** Draws texgraph programs in a context it shares with its host; see the file comment. */
export class GuestContext {
  private readonly shapes = new Map<Shape, ShapeArrays>();
  private framebuffer: WebGLFramebuffer | null = null;
  private depth: { readonly buffer: WebGLRenderbuffer; readonly width: number; readonly height: number } | null = null;
  private own: OwnTexture | null = null;

  constructor(readonly gl: WebGL2RenderingContext) {}

  /** A WebGL2 context of a canvas for a renderer of its own (unpremultiplied, preserved); throws with what to do when there is none. */
  static open(
    canvas: HTMLCanvasElement | OffscreenCanvas,
    attributes?: WebGLContextAttributes,
  ): WebGL2RenderingContext {
    const gl = canvas.getContext('webgl2', {
      premultipliedAlpha: false,
      preserveDrawingBuffer: true,
      ...attributes,
    }) as WebGL2RenderingContext | null;
    if (!gl)
      throw new Error(
        'createRenderer: this canvas has no WebGL2 context (getContext("webgl2") returned null: WebGL2 is unavailable, or the canvas already has a 2D or WebGL1 context); use a fresh canvas in a browser with WebGL2',
      );
    return gl;
  }

  /** Where a draw goes by default: the whole drawing buffer, or the host's current viewport on its framebuffer. */
  defaultViewport(framebuffer: WebGLFramebuffer | null): readonly [number, number, number, number] {
    const gl = this.gl;
    if (!framebuffer) return [0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight];
    const v = gl.getParameter(gl.VIEWPORT) as Int32Array;
    return [v[0], v[1], v[2], v[3]];
  }

  /** Whether the context is lost (nothing can be drawn until the browser restores it). */
  get lost(): boolean {
    return this.gl.isContextLost();
  }

  /** The largest texture side the GPU takes. */
  get maxTextureSize(): number {
    return this.gl.getParameter(this.gl.MAX_TEXTURE_SIZE) as number;
  }

  /** Compiles and links; the failing stage and its log otherwise. */
  createProgram(vertexSource: string, fragmentSource: string): GuestProgramResult {
    const gl = this.gl;
    const vs = gl.createShader(gl.VERTEX_SHADER);
    const fs = gl.createShader(gl.FRAGMENT_SHADER);
    const program = gl.createProgram();
    if (!vs || !fs || !program) return { ok: false, stage: 'lost', log: '' };
    gl.shaderSource(vs, vertexSource);
    gl.shaderSource(fs, fragmentSource);
    gl.compileShader(vs);
    gl.compileShader(fs);
    gl.attachShader(program, vs);
    gl.attachShader(program, fs);
    for (const [name, location] of Object.entries(ATTRIBUTE_LOCATIONS)) gl.bindAttribLocation(program, location, name);
    gl.linkProgram(program);
    const linked = gl.getProgramParameter(program, gl.LINK_STATUS) as boolean;
    let failure: GuestProgramResult | null = null;
    if (!linked) {
      if (!gl.getShaderParameter(fs, gl.COMPILE_STATUS))
        failure = { ok: false, stage: 'fragment', log: gl.getShaderInfoLog(fs) ?? '' };
      else if (!gl.getShaderParameter(vs, gl.COMPILE_STATUS))
        failure = { ok: false, stage: 'vertex', log: gl.getShaderInfoLog(vs) ?? '' };
      else failure = { ok: false, stage: 'link', log: gl.getProgramInfoLog(program) ?? '' };
    }
    gl.detachShader(program, vs);
    gl.detachShader(program, fs);
    gl.deleteShader(vs);
    gl.deleteShader(fs);
    if (failure) {
      gl.deleteProgram(program);
      return failure;
    }
    return { ok: true, program: { program, locations: new Map() } };
  }

  /** Frees a program made here. */
  deleteProgram(program: GuestProgram): void {
    if (!this.lost) this.gl.deleteProgram(program.program);
  }

  /** Draws onto the canvas (framebuffer null) or one of the host's framebuffers. */
  draw(params: GuestDraw, framebuffer: WebGLFramebuffer | null): void {
    const gl = this.gl;
    asGuest(gl, () => {
      gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
      this.drawIn(params, params.viewport);
    });
  }

  /**
   * Draws into a width x height RGBA8 texture: `texture`, or the context's own one (kept
   * while the size stays; linear filtering, mipmaps, repeat wrapping). Solids get a depth
   * buffer of that size. Mipmaps are rebuilt afterwards when asked.
   */
  drawToTexture(
    params: Omit<GuestDraw, 'viewport'>,
    width: number,
    height: number,
    options: { readonly mipmaps: boolean; readonly texture?: WebGLTexture },
  ): WebGLTexture {
    const gl = this.gl;
    return asGuest(gl, () => {
      const texture = options.texture ?? this.ownTexture(width, height, options.mipmaps);
      this.framebuffer ??= gl.createFramebuffer();
      gl.bindFramebuffer(gl.FRAMEBUFFER, this.framebuffer);
      gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, texture, 0);
      gl.framebufferRenderbuffer(
        gl.FRAMEBUFFER,
        gl.DEPTH_ATTACHMENT,
        gl.RENDERBUFFER,
        params.clear ? this.depthBuffer(width, height) : null,
      );
      const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
      if (status !== gl.FRAMEBUFFER_COMPLETE) {
        this.detach();
        throw new Error(
          `renderToTexture: the texture cannot be drawn into (framebuffer status 0x${status.toString(16)}); pass an RGBA8 texture of at least ${width} x ${height}, or none to use the renderer's own`,
        );
      }
      this.drawIn(params, [0, 0, width, height]);
      // Detached so the host may sample the texture without a feedback loop on our framebuffer.
      this.detach();
      if (options.mipmaps) {
        gl.bindTexture(gl.TEXTURE_2D, texture);
        gl.generateMipmap(gl.TEXTURE_2D);
      }
      return texture;
    });
  }

  /** After a context loss every GL object is gone: drop them, make them again on the next draw. */
  forget(): void {
    this.shapes.clear();
    this.framebuffer = null;
    this.depth = null;
    this.own = null;
  }

  /** Deletes every GL object made here (programs are the caller's to delete). */
  dispose(): void {
    const gl = this.gl;
    if (!this.lost) {
      for (const s of this.shapes.values()) {
        gl.deleteVertexArray(s.vao);
        for (const b of s.buffers) gl.deleteBuffer(b);
      }
      if (this.framebuffer) gl.deleteFramebuffer(this.framebuffer);
      if (this.depth) gl.deleteRenderbuffer(this.depth.buffer);
      if (this.own) gl.deleteTexture(this.own.texture);
    }
    this.forget();
  }

  private drawIn(params: Omit<GuestDraw, 'viewport'>, viewport: readonly [number, number, number, number]): void {
    const gl = this.gl;
    const [x, y, width, height] = viewport;
    gl.viewport(x, y, width, height);
    if (params.clear) {
      // Only the viewport: the rest of the host's image stays.
      clearViewport(gl, viewport, params.clear);
      gl.enable(gl.DEPTH_TEST);
    }
    gl.useProgram(params.program.program);
    setUniforms(gl, params.program.program, params.program.locations, params.uniforms);
    const arrays = this.arrays(params.shape);
    gl.bindVertexArray(arrays.vao);
    if (arrays.indexed) gl.drawElements(gl.TRIANGLES, arrays.count, gl.UNSIGNED_INT, 0);
    else gl.drawArrays(gl.TRIANGLES, 0, arrays.count);
  }

  private arrays(shape: Shape): ShapeArrays {
    let arrays = this.shapes.get(shape);
    if (!arrays) this.shapes.set(shape, (arrays = this.upload(shapeMesh(shape))));
    return arrays;
  }

  /** A vertex array of the mesh's attributes at the device's fixed locations. */
  private upload(mesh: MeshData): ShapeArrays {
    const gl = this.gl;
    const vao = gl.createVertexArray() as WebGLVertexArrayObject;
    gl.bindVertexArray(vao);
    const buffers: WebGLBuffer[] = [];
    const attribute = (data: Float32Array, location: number, size: number) => {
      const buffer = gl.createBuffer() as WebGLBuffer;
      buffers.push(buffer);
      gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
      gl.bufferData(gl.ARRAY_BUFFER, data, gl.STATIC_DRAW);
      gl.enableVertexAttribArray(location);
      gl.vertexAttribPointer(location, size, gl.FLOAT, false, 0, 0);
    };
    attribute(mesh.positions, ATTRIBUTE_LOCATIONS.a_position, 3);
    attribute(mesh.normals, ATTRIBUTE_LOCATIONS.a_normal, 3);
    attribute(mesh.uvs, ATTRIBUTE_LOCATIONS.a_uv, 2);
    if (mesh.indices) {
      const buffer = gl.createBuffer() as WebGLBuffer;
      buffers.push(buffer);
      // The element binding belongs to the vertex array, which the host's restore unbinds.
      gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, buffer);
      gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, mesh.indices, gl.STATIC_DRAW);
    }
    gl.bindVertexArray(null);
    return {
      vao,
      buffers,
      count: mesh.indices ? mesh.indices.length : mesh.positions.length / 3,
      indexed: mesh.indices !== undefined,
    };
  }

  private depthBuffer(width: number, height: number): WebGLRenderbuffer {
    const gl = this.gl;
    if (this.depth && this.depth.width === width && this.depth.height === height) return this.depth.buffer;
    if (this.depth) gl.deleteRenderbuffer(this.depth.buffer);
    const buffer = gl.createRenderbuffer() as WebGLRenderbuffer;
    gl.bindRenderbuffer(gl.RENDERBUFFER, buffer);
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT24, width, height);
    this.depth = { buffer, width, height };
    return buffer;
  }

  private detach(): void {
    const gl = this.gl;
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, null, 0);
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, null);
  }

  private ownTexture(width: number, height: number, mipmaps: boolean): WebGLTexture {
    const gl = this.gl;
    const own = this.own;
    if (own && own.width === width && own.height === height && own.mipmaps === mipmaps) return own.texture;
    if (own) gl.deleteTexture(own.texture);
    const texture = gl.createTexture() as WebGLTexture;
    const levels = mipmaps ? Math.floor(Math.log2(Math.max(width, height))) + 1 : 1;
    gl.bindTexture(gl.TEXTURE_2D, texture);
    gl.texStorage2D(gl.TEXTURE_2D, levels, gl.RGBA8, width, height);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, mipmaps ? gl.LINEAR_MIPMAP_LINEAR : gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.REPEAT);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.REPEAT);
    this.own = { texture, width, height, mipmaps };
    return texture;
  }
}

/** Sets `uniforms` on `program`, the program in use; locations are looked up once into `locations`. */
function setUniforms(
  gl: WebGL2RenderingContext,
  program: WebGLProgram,
  locations: Map<string, WebGLUniformLocation | null>,
  uniforms: Readonly<Record<string, UniformInput>>,
): void {
  for (const [name, input] of Object.entries(uniforms)) {
    let location = locations.get(name);
    if (location === undefined) {
      location = gl.getUniformLocation(program, name);
      locations.set(name, location);
    }
    if (location !== null) uploadUniform(gl, location, input.type, input.value);
  }
}

/** Sets `uniforms` on a program of the host's (glslFunction's uniforms in its shader), leaving its current program bound. */
export function uploadToHostProgram(
  gl: WebGL2RenderingContext,
  program: WebGLProgram,
  locations: Map<string, WebGLUniformLocation | null>,
  uniforms: Readonly<Record<string, UniformInput>>,
): void {
  const previous = gl.getParameter(gl.CURRENT_PROGRAM) as WebGLProgram | null;
  if (previous !== program) gl.useProgram(program);
  setUniforms(gl, program, locations, uniforms);
  if (previous !== program) gl.useProgram(previous);
}
