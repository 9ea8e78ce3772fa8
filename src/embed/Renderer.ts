/**
 * createRenderer(): renders a texgraph graph (or one node of it) into a WebGL2 context the
 * caller owns: onto its canvas, into a WebGLTexture for its own materials, or as a GLSL
 * function for its own shaders. Parameters and time change per frame through uniforms
 * (GraphParameters), never by compiling; loading a graph whose shader source is unchanged
 * keeps the program too.
 *
 * The context may be shared with another renderer (three.js and the like): every draw
 * saves and restores the state it touches and texgraph caches no GL state between calls
 * (src/render/webgl2/GuestContext, which holds all the WebGL code). It draws the 2D slice
 * of the texture (image x/y are texture x/y over `sliceRect` at z = `sliceDepth`) or,
 * with the `shape` option, a solid under the orbit camera, displaced and lit: exactly as
 * the Node render() does.
 */
import { compile } from '../compiler/compile';
import { mapGlslLog } from '../compiler/mapGlslLog';
import { parseGraph } from '../compiler/parseGraph';
import type { CompileResult, CompileTarget } from '../compiler/types';
import type { Diagnostic } from '../graph/diagnostic';
import type { GraphDocument, ParamValue } from '../graph/types';
import { shapeProblem, type Shape } from '../render/shapes/shapeMesh';
import { viewSources, viewUniforms, type SurfaceView } from '../render/surfaceView';
import { uniformInputs } from '../render/uniformInputs';
import { GuestContext, type GuestProgram } from '../render/webgl2/GuestContext';
import { GraphParameters, type ParameterScope, type SetParameterResult } from './GraphParameters';
import { TexgraphFunction, type GlslFunctionOptions, type TexgraphFunctionResult } from './TexgraphFunction';

/** What createRenderer draws into: a WebGL2 context, or a canvas to get one from. */
export type RendererSurface = WebGL2RenderingContext | HTMLCanvasElement | OffscreenCanvas;

/** Options of createRenderer. */
export interface RendererOptions {
  /** A graph to load at once (see Renderer.setGraph). */
  readonly graph?: GraphDocument | string;
  /** Which output to show: the graph output (default) or one node's port. */
  readonly target?: CompileTarget;
  /** Attributes for the context when a canvas is given (ignored when it already has one). */
  readonly contextAttributes?: WebGLContextAttributes;
  /** 'slice' (the 2D slice, default) or a solid ('sphere', 'cube', 'cylinder'): see Renderer.setShape. */
  readonly shape?: 'slice' | 'sphere' | 'cube' | 'cylinder';
}

/** What part of the texture a draw shows. */
export interface SliceOptions {
  /** Plane: the texture-space rectangle [x, y, width, height] the image spans; [0, 0, 1, 1] when absent. */
  readonly sliceRect?: readonly [number, number, number, number];
  /** Plane: z of the slice; 0 when absent. */
  readonly sliceDepth?: number;
  /** Solids: the orbit camera (the Node API's OrbitCamera: radians, object units); a three-quarter view that frames the shape whole when absent. */
  readonly camera?: { readonly yaw: number; readonly pitch: number; readonly distance: number; readonly fovY: number };
  /** Solids: the colour the viewport is cleared to behind the shape; transparent when absent. */
  readonly background?: readonly [number, number, number, number];
}

/** Options of Renderer.render. */
export interface DrawOptions extends SliceOptions {
  /** Where to draw: null or absent for the canvas, or one of your framebuffers. */
  readonly framebuffer?: WebGLFramebuffer | null;
  /** [x, y, width, height] in framebuffer pixels: the canvas's drawing buffer, or your current viewport for a framebuffer, when absent. */
  readonly viewport?: readonly [number, number, number, number];
}

/** Options of Renderer.renderToTexture. */
export interface TextureOptions extends SliceOptions {
  readonly width: number;
  readonly height: number;
  /** Build mipmaps after drawing (default true: the texture is for minified sampling on a mesh). */
  readonly mipmaps?: boolean;
  /** Draw into this RGBA8 texture of yours (level 0) instead of the renderer's own. */
  readonly texture?: WebGLTexture;
}

/** Whether a graph loaded, with everything the compiler and the driver said about it. */
export interface LoadResult {
  readonly ok: boolean;
  readonly diagnostics: readonly Diagnostic[];
}

interface Loaded {
  readonly compiled: CompileResult;
  readonly target: CompileTarget;
  readonly params: GraphParameters;
  /** Solids showing the graph output: the displacement stage and its parameters. */
  readonly vertex: { readonly compiled: CompileResult; readonly params: GraphParameters } | null;
  readonly shape: Shape;
  readonly vertexSource: string;
  readonly fragmentSource: string;
  program: GuestProgram | null;
}

/** Renders texgraph graphs into a WebGL2 context you own; see createRenderer. */
export class Renderer {
  /** The context it draws into. */
  readonly gl: WebGL2RenderingContext;
  private loaded: Loaded | null = null;
  private problems: readonly Diagnostic[] = [];
  private time = 0;
  private shape: Shape;
  private readonly guest: GuestContext;
  private readonly functions = new Set<TexgraphFunction>();
  private disposed = false;
  private readonly ownsContext: boolean;
  private readonly onLost = (event: Event) => {
    // The context is ours to keep only when we created it; a host decides for its own.
    if (this.ownsContext) event.preventDefault();
    this.forget();
  };

  constructor(surface: RendererSurface, options: RendererOptions = {}) {
    if (isContext(surface)) {
      this.gl = surface;
      this.ownsContext = false;
    } else {
      this.gl = GuestContext.open(surface, options.contextAttributes);
      this.ownsContext = true;
    }
    this.guest = new GuestContext(this.gl);
    const problem = options.shape === undefined ? null : shapeProblem(options.shape);
    if (problem) throw new TypeError(problem);
    this.shape = options.shape ?? 'slice';
    this.gl.canvas.addEventListener('webglcontextlost', this.onLost as EventListener);
    if (options.graph !== undefined) this.setGraph(options.graph, options.target ? { target: options.target } : {});
  }

  /** The loaded graph with every parameter set since, or null before a graph loaded. */
  get graph(): GraphDocument | null {
    return this.loaded?.params.doc ?? null;
  }

  /** What the compiler and the driver said about the last setGraph. */
  get diagnostics(): readonly Diagnostic[] {
    return this.problems;
  }

  /**
   * Loads a graph (a document or its JSON text). On errors the previous graph stays
   * loaded and the diagnostics say what is wrong and where. A graph whose shader source
   * equals the current one (only parameter values differ) keeps the compiled program.
   */
  setGraph(graph: GraphDocument | string, options: { readonly target?: CompileTarget } = {}): LoadResult {
    this.live();
    const parsed = parseGraph(graph);
    if (!parsed.ok) return this.report({ ok: false, diagnostics: parsed.diagnostics });
    return this.report(this.load(parsed.doc, options.target ?? { kind: 'output' }, this.shape, parsed.diagnostics));
  }

  /**
   * Shows the graph on `shape` from now on: 'slice' (the 2D slice) or a solid under the
   * orbit camera, displaced by the graph's displacement and lit like the editor's main
   * preview. Compiles the solid's program once; on errors the previous shape stays.
   */
  setShape(shape: 'slice' | 'sphere' | 'cube' | 'cylinder'): LoadResult {
    this.live();
    const problem = shapeProblem(shape);
    if (problem)
      return this.report({ ok: false, diagnostics: [{ severity: 'error', code: 'shape', message: problem }] });
    if (!this.loaded) {
      this.shape = shape;
      return this.report({ ok: true, diagnostics: [] });
    }
    return this.report(this.load(this.loaded.params.doc, this.loaded.target, shape, []));
  }

  private load(
    doc: GraphDocument,
    target: CompileTarget,
    shape: Shape,
    parseDiagnostics: readonly Diagnostic[],
  ): LoadResult {
    const compiled = compile(doc, { target });
    const diagnostics = [...parseDiagnostics, ...compiled.diagnostics];
    const failed = (r: CompileResult) => !r.source || r.diagnostics.some((d) => d.severity === 'error');
    if (failed(compiled)) return { ok: false, diagnostics };
    // Solids are displaced by the graph output's displacement (the compiler's vertex stage).
    const vertexCompiled =
      shape !== 'slice' && target.kind === 'output'
        ? compile(doc, { target, stage: 'vertex', vertexMain: false })
        : null;
    if (vertexCompiled && failed(vertexCompiled))
      return { ok: false, diagnostics: [...diagnostics, ...vertexCompiled.diagnostics] };
    const { vertexSource, fragmentSource } = viewSources({ shape }, compiled.source, vertexCompiled?.source);
    const vertex = vertexCompiled
      ? { compiled: vertexCompiled, params: new GraphParameters(doc, vertexCompiled.uniforms) }
      : null;
    const params = new GraphParameters(doc, compiled.uniforms);
    const previous = this.loaded;
    if (
      previous &&
      previous.program &&
      previous.vertexSource === vertexSource &&
      previous.fragmentSource === fragmentSource
    ) {
      this.loaded = { ...previous, compiled, target, params, vertex, shape };
      this.shape = shape;
      return { ok: true, diagnostics };
    }
    const built = this.buildProgram(vertexSource, fragmentSource, compiled, vertexCompiled);
    if (!built.ok) return { ok: false, diagnostics: [...diagnostics, ...built.diagnostics] };
    if (previous?.program) this.guest.deleteProgram(previous.program);
    this.loaded = { compiled, target, params, vertex, shape, vertexSource, fragmentSource, program: built.program };
    this.shape = shape;
    return { ok: true, diagnostics };
  }

  /**
   * Sets a node's parameter (an unconnected input or a widget parameter) for the next
   * draw, and in every function made by glslFunction(). No compile: cheap every frame.
   */
  setParameter(node: string, param: string, value: ParamValue, scope?: ParameterScope): SetParameterResult {
    if (!this.loaded) return { ok: false, message: 'no graph is loaded: call setGraph(graph) first' };
    const result = this.loaded.params.set(node, param, value, scope);
    if (result.ok) {
      this.loaded.vertex?.params.set(node, param, value, scope);
      for (const fn of this.functions) fn.setParameter(node, param, value, scope);
    }
    return result;
  }

  /** Sets the time in seconds (animated nodes read it) for the next draw and in every function made by glslFunction(). */
  setTime(seconds: number): void {
    this.time = Number.isFinite(seconds) ? seconds : 0;
    for (const fn of this.functions) fn.setTime(this.time);
  }

  /** Draws the texture onto the canvas (or your framebuffer). Returns false when nothing is loaded or the context is lost. */
  render(options: DrawOptions = {}): boolean {
    this.live();
    if (!this.loaded || this.guest.lost) return false;
    const framebuffer = options.framebuffer ?? null;
    // The view's uniforms depend on the viewport's aspect, so it is settled first.
    const viewport = options.viewport ?? this.guest.defaultViewport(framebuffer);
    const program = this.programOf(this.loaded);
    if (!program) return true;
    this.guest.draw(
      { ...this.drawParams(this.loaded, program, viewport[2], viewport[3], options), viewport },
      framebuffer,
    );
    return true;
  }

  /**
   * Draws the texture into a width x height RGBA8 texture and returns it: the renderer's
   * own (kept and redrawn by later calls of the same size; linear filtering, mipmaps,
   * repeat wrapping) or `options.texture`. Null when nothing is loaded or the context is
   * lost. The texture's row 0 is the slice's bottom (y = sliceRect's y), as GL samples it.
   */
  renderToTexture(options: TextureOptions): WebGLTexture | null {
    this.live();
    if (!this.loaded || this.guest.lost) return null;
    const width = Math.floor(options.width);
    const height = Math.floor(options.height);
    const limit = this.guest.maxTextureSize;
    if (!(width >= 1 && height >= 1 && width <= limit && height <= limit)) {
      throw new RangeError(
        `renderToTexture: width and height must be whole numbers from 1 to ${limit} (this GPU's MAX_TEXTURE_SIZE), got ${options.width} x ${options.height}`,
      );
    }
    const program = this.programOf(this.loaded);
    if (!program) return null;
    return this.guest.drawToTexture(this.drawParams(this.loaded, program, width, height, options), width, height, {
      mipmaps: options.mipmaps ?? true,
      ...(options.texture ? { texture: options.texture } : {}),
    });
  }

  /**
   * The loaded graph (or `options.target` of it) as `vec4 texgraph_NAME(vec3 p)` for your
   * own shader. It follows this renderer's setParameter and setTime from now on.
   */
  glslFunction(name: string, options: Omit<GlslFunctionOptions, 'name'> = {}): TexgraphFunctionResult {
    this.live();
    if (!this.loaded)
      return {
        ok: false,
        diagnostics: [
          { severity: 'error', code: 'no-graph', message: 'no graph is loaded: call setGraph(graph) first' },
        ],
      };
    const result = TexgraphFunction.create(this.loaded.params.doc, {
      name,
      target: options.target ?? this.loaded.target,
      ...(options.stage ? { stage: options.stage } : {}),
    });
    if (result.ok) {
      result.fn.setTime(this.time);
      this.functions.add(result.fn);
    }
    return result;
  }

  /** Stops a function made by glslFunction() from following this renderer. */
  release(fn: TexgraphFunction): void {
    this.functions.delete(fn);
  }

  /** Deletes every GL object the renderer made (its texture included) and its listeners. The context stays yours. */
  dispose(): void {
    if (this.disposed) return;
    if (this.loaded?.program) this.guest.deleteProgram(this.loaded.program);
    this.guest.dispose();
    this.gl.canvas.removeEventListener('webglcontextlost', this.onLost as EventListener);
    this.forget();
    this.loaded = null;
    this.functions.clear();
    this.disposed = true;
  }

  /** The loaded program, rebuilt after a context loss (the sources compiled before, so they compile again); null if that fails. */
  private programOf(loaded: Loaded): GuestProgram | null {
    if (!loaded.program) {
      const built = this.buildProgram(
        loaded.vertexSource,
        loaded.fragmentSource,
        loaded.compiled,
        loaded.vertex?.compiled ?? null,
      );
      loaded.program = built.ok ? built.program : null;
    }
    return loaded.program;
  }

  /** What a width x height image of the loaded graph draws: the view's and the parameters' uniforms. */
  private drawParams(loaded: Loaded, program: GuestProgram, width: number, height: number, options: SliceOptions) {
    const view: SurfaceView =
      loaded.shape === 'slice'
        ? {
            shape: 'slice',
            time: this.time,
            ...(options.sliceRect ? { sliceRect: options.sliceRect } : {}),
            ...(options.sliceDepth !== undefined ? { sliceDepth: options.sliceDepth } : {}),
          }
        : { shape: loaded.shape, time: this.time, ...(options.camera ? { camera: options.camera } : {}) };
    const uniforms = {
      ...uniformInputs(loaded.vertex?.params.uniforms ?? []),
      ...uniformInputs(loaded.params.uniforms),
      ...viewUniforms(view, width, height),
    };
    return {
      program,
      shape: loaded.shape,
      uniforms,
      ...(loaded.shape === 'slice' ? {} : { clear: options.background ?? ([0, 0, 0, 0] as const) }),
    };
  }

  private buildProgram(
    vertexSource: string,
    fragmentSource: string,
    fragment: CompileResult,
    vertex: CompileResult | null,
  ): { ok: true; program: GuestProgram } | { ok: false; diagnostics: Diagnostic[] } {
    const built = this.guest.createProgram(vertexSource, fragmentSource);
    if (built.ok) return built;
    if (built.stage === 'lost')
      return {
        ok: false,
        diagnostics: [
          {
            severity: 'error',
            code: 'context-lost',
            message: 'the WebGL context is lost; load the graph again once the browser restores it',
          },
        ],
      };
    const lines =
      built.stage === 'fragment' ? fragment.nodeLines : built.stage === 'vertex' ? vertex?.nodeLines : undefined;
    const diagnostics = lines ? mapGlslLog(built.log, { nodeLines: lines }) : [];
    if (!diagnostics.some((d) => d.severity === 'error'))
      diagnostics.push({
        severity: 'error',
        code: 'glsl',
        message: `the shader failed to compile or link (${built.stage}): ${built.log.trim() || 'no log'}`,
      });
    return { ok: false, diagnostics };
  }

  /** After a context loss every GL object is gone: drop them, rebuild on the next draw. */
  private forget(): void {
    if (this.loaded) this.loaded.program = null;
    this.guest.forget();
  }

  private report(result: LoadResult): LoadResult {
    this.problems = result.diagnostics;
    return result;
  }

  private live(): void {
    if (this.disposed) throw new Error('this texgraph renderer was disposed; create a new one with createRenderer()');
  }
}

function isContext(surface: RendererSurface): surface is WebGL2RenderingContext {
  return typeof (surface as WebGL2RenderingContext).drawArrays === 'function';
}

/**
 * A renderer for `surface`: a WebGL2 context you already use (its state is saved and
 * restored around every draw), or a canvas to create one on.
 */
export function createRenderer(surface: RendererSurface, options?: RendererOptions): Renderer {
  return new Renderer(surface, options);
}
