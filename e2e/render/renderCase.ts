/**
 * Page side of the Chromium golden images: renders a golden case exactly as the Mesa
 * batch renderer does (src/node/compileView.ts + renderStrips.ts: same shaders, fixed
 * slice depth, solids lit by src/render/litSolid or PBR-shaded through render/viewProgram, same clear), through WebGL2Device, and returns the raw pixels.
 */
import type { CompileTarget } from '../../src/compiler/types';
import type { GraphDocument } from '../../src/graph/types';
import type { OrbitCamera } from '../../src/render/OrbitCamera';
import { shapeMesh, type Shape } from '../../src/render/shapes/shapeMesh';
import { viewUniforms, type SurfaceView } from '../../src/render/surfaceView';
import { viewProgram } from '../../src/render/viewProgram';
import { uniformInputs } from '../../src/render/uniformInputs';
import type { WebGL2Device } from '../../src/render/webgl2/WebGL2Device';

/** The RenderOptions fields a golden case uses. */
export interface CaseOptions {
  readonly width: number;
  readonly height: number;
  readonly shape?: Shape;
  readonly time?: number;
  readonly target?: CompileTarget;
  readonly camera?: OrbitCamera;
  readonly sliceRect?: readonly [number, number, number, number];
  readonly background?: readonly [number, number, number, number];
}

/** RGBA8 rows top to bottom as base64 (compact across page.evaluate), or why it did not render. */
export type CaseImage =
  | { readonly ok: true; readonly width: number; readonly height: number; readonly base64: string }
  | { readonly ok: false; readonly message: string };

export function renderCase(device: WebGL2Device, doc: GraphDocument, options: CaseOptions): CaseImage {
  const target = options.target ?? { kind: 'output' as const };
  const shape = options.shape ?? 'slice';
  const view: SurfaceView = {
    shape,
    time: options.time ?? 0,
    ...(options.camera ? { camera: options.camera } : {}),
    ...(options.sliceRect ? { sliceRect: options.sliceRect } : {}),
  };
  const program = viewProgram(doc, view, target, { fixedDepth: true });
  if ('failed' in program) return { ok: false, message: program.failed.diagnostics.map((d) => d.message).join('; ') };
  const { fragment, vertex, shading } = program;
  const sources = program;
  const linked = device.createProgram(sources.vertexSource, sources.fragmentSource);
  if (!linked.ok) return { ok: false, message: `${linked.error.stage}: ${linked.error.log}` };
  const { width, height } = options;
  const mesh = device.createMesh(shapeMesh(shape));
  const rt = device.createTarget(width, height, 'rgba8');
  const solid = shape !== 'slice';
  device.draw({
    program: linked.program,
    mesh,
    target: rt,
    uniforms: {
      ...uniformInputs(vertex?.uniforms ?? []),
      ...uniformInputs(fragment.uniforms),
      ...shading,
      ...viewUniforms(view, width, height),
    },
    clear: solid ? (options.background ?? [0, 0, 0, 0]) : [0, 0, 0, 0],
    depthTest: solid,
  });
  const pixels = device.readPixels(rt) as Uint8Array;
  device.deleteTarget(rt);
  device.deleteMesh(mesh);
  device.deleteProgram(linked.program);
  const stride = width * 4;
  let binary = '';
  for (let y = height - 1; y >= 0; y--) {
    const row = pixels.subarray(y * stride, (y + 1) * stride);
    for (let i = 0; i < row.length; i += 0x8000) binary += String.fromCharCode(...row.subarray(i, i + 0x8000));
  }
  return { ok: true, width, height, base64: btoa(binary) };
}
