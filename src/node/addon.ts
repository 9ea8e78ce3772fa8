/** Loads the native renderer (native/texgraph.cc, built by node-gyp into build/Release). */
import { createRequire } from 'node:module';
import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { dirname, join } from 'node:path';

/** What the addon reports about the GL implementation. */
export interface NativeInfo {
  readonly vendor: string;
  readonly renderer: string;
  readonly version: string;
  readonly glslVersion: string;
  readonly extensions: string;
  readonly eglVersion: string;
  readonly maxTextureSize: number;
  readonly maxRenderbufferSize: number;
  readonly maxViewportWidth: number;
  readonly maxViewportHeight: number;
  readonly colorBufferFloat: boolean;
}

/** One EGL context and its GL objects; ids are GL names. Every method throws on bad arguments. */
export interface NativeContext {
  info(): NativeInfo;
  /** The program id, or the failing stage and the driver's info log. */
  createProgram(
    vertexSource: string,
    fragmentSource: string,
  ): number | { stage: 'vertex' | 'fragment' | 'link'; log: string };
  deleteProgram(program: number): void;
  uniformLocation(program: number, name: string): number;
  useProgram(program: number): void;
  /** kind: 0..3 vec1..vec4 (float), 4 int, 5 mat3, 6 mat4; `count` array elements. */
  uniform(location: number, kind: number, values: Float32Array | Int32Array, count: number): void;
  /** `tangents`: xyzw per vertex for a_tangent, or null. */
  createMesh(
    positions: Float32Array,
    normals: Float32Array,
    uvs: Float32Array,
    indices: Uint32Array | null,
    tangents?: Float32Array | null,
  ): number;
  deleteMesh(mesh: number): void;
  /** mode 0 triangles, 1 points. */
  drawMesh(mesh: number, mode: number, count: number, indexed: boolean): void;
  /** format 0 RGBA8, 1 RGBA32F; an array of them gives one colour attachment each. */
  createTarget(width: number, height: number, format: number | readonly number[], depth: boolean): number;
  deleteTarget(target: number): void;
  bindTarget(target: number): void;
  viewport(x: number, y: number, width: number, height: number): void;
  clear(r: number, g: number, b: number, a: number): void;
  depthTest(enabled: boolean): void;
  finish(): void;
  readPixels(
    target: number,
    x: number,
    y: number,
    width: number,
    height: number,
    dest: Uint8Array | Float32Array,
    rowLength: number,
    attachment?: number,
  ): void;
  dispose(): void;
}

interface NativeModule {
  readonly Context: new () => NativeContext;
}

let cached: NativeModule | null = null;

/** Finds build/Release/texgraph.node from this file's folder upwards (works from src/ and from the bundle in dist/). */
function addonPath(): string | null {
  let dir = dirname(fileURLToPath(import.meta.url));
  for (let i = 0; i < 6; i++) {
    const candidate = join(dir, 'build', 'Release', 'texgraph.node');
    if (existsSync(candidate)) return candidate;
    const parent = dirname(dir);
    if (parent === dir) break;
    dir = parent;
  }
  return null;
}

/** The native module; throws an actionable error when it is not built or cannot load. */
export function loadAddon(): NativeModule {
  if (cached) return cached;
  const path = addonPath();
  if (!path) {
    throw new Error(
      'texgraph: the native renderer is not built (build/Release/texgraph.node is missing); run `npm install` (or `npx node-gyp rebuild`) in the texgraph folder.',
    );
  }
  try {
    cached = createRequire(import.meta.url)(path) as NativeModule;
  } catch (e) {
    const why = e instanceof Error ? e.message : String(e);
    throw new Error(
      `texgraph: cannot load the native renderer ${path}: ${why}. Rebuild it with \`npx node-gyp rebuild\`; it needs libEGL and libGLESv2 (Debian: libegl-dev libgles-dev libegl-mesa0).`,
    );
  }
  return cached;
}
