/**
 * Material programs through the Mesa device: the compiler's material source (compileMaterial,
 * no main) plus a main() given by the caller (a channel view, an export packing), drawn on
 * the plane or a solid into float tiles, so 16-bit maps and exact normals read back unrounded.
 */
import { compileMaterial, type MaterialChannel } from '../compiler/material';
import { mapGlslLog } from '../compiler/mapGlslLog';
import type { Diagnostic } from '../graph/diagnostic';
import type { GraphDocument } from '../graph/types';
import type { ProgramHandle, UniformInput } from '../render/Device';
import { shapeMesh } from '../render/shapes/shapeMesh';
import { viewUniforms, type SurfaceView } from '../render/surfaceView';
import { uniformInputs } from '../render/uniformInputs';
import { planeVertexShader, shapeVertexShader } from '../render/vertexShaders';
import { sharedDevice, sharedProgram } from './sharedDevice';
import { describeDiagnostics, TexgraphError } from './TexgraphError';

/** A linked material program and its parameter uniforms. */
export interface MaterialProgram {
  readonly program: ProgramHandle;
  readonly uniforms: Record<string, UniformInput>;
}

/** Compiles the graph's material for `channels` and links it with `main` (GLSL defining void main()) for `view`. */
export function materialProgram(
  doc: GraphDocument,
  view: SurfaceView,
  channels: readonly MaterialChannel[],
  main: string,
): MaterialProgram {
  const material = compileMaterial(doc, { channels });
  if (!material.source)
    throw new TexgraphError(
      describeDiagnostics(material.diagnostics) || 'the graph did not compile',
      material.diagnostics,
    );
  const vertex = view.shape === 'plane' ? planeVertexShader(view.sliceDepth ?? 0) : shapeVertexShader();
  const linked = sharedProgram(vertex, `${material.source}${main}`);
  if (!linked.ok) {
    // Driver errors in the graph's lines name their node (main is appended after them).
    const { stage, log } = linked.error;
    const diagnostics: Diagnostic[] =
      stage === 'fragment'
        ? mapGlslLog(log, { nodeLines: material.nodeLines }).map((d) => ({
            ...d,
            message: d.node ? `node ${d.node}: ${d.message}` : d.message,
          }))
        : [];
    if (!diagnostics.some((d) => d.severity === 'error'))
      diagnostics.push({
        severity: 'error',
        code: 'glsl',
        message: `the material program failed to ${stage === 'link' ? 'link' : 'compile'}: ${log.trim() || 'no log'}`,
      });
    throw new TexgraphError(describeDiagnostics(diagnostics), diagnostics);
  }
  return { program: linked.program, uniforms: uniformInputs(material.uniforms) };
}

/** Largest tile edge of a float render. */
const TILE = 1024;

/**
 * Draws `program` over a width x height image of `view` and returns its RGBA floats, rows
 * top to bottom. `tileable` (plane only) cross-fades the slice with copies shifted by one
 * slice size over the last half of each axis, as renderStrips does for colour renders.
 */
export function renderFloats(
  material: MaterialProgram,
  view: SurfaceView,
  width: number,
  height: number,
  options: { readonly tileable?: boolean; readonly background?: readonly [number, number, number, number] } = {},
): Float32Array {
  const device = sharedDevice();
  if (options.tileable && view.shape !== 'plane')
    throw new TexgraphError(`tileable needs the plane (got ${view.shape}): only the 2D slice can repeat`);
  const solid = view.shape !== 'plane';
  const tileW = Math.min(width, TILE, device.info.maxRenderbufferSize);
  const tileH = Math.min(height, TILE, device.info.maxRenderbufferSize);
  const mesh = device.createMesh(shapeMesh(view.shape));
  const target = device.createTarget(tileW, tileH, 'rgba32f', solid);
  const image = new Float32Array(width * height * 4);
  const tile = new Float32Array(tileW * tileH * 4);
  const [rx, ry, rw, rh] = view.sliceRect ?? [0, 0, 1, 1];
  const shifts = options.tileable
    ? [
        [0, 0],
        [1, 0],
        [0, 1],
        [1, 1],
      ]
    : [[0, 0]];
  try {
    for (let glY = 0; glY < height; glY += tileH) {
      for (let x = 0; x < width; x += tileW) {
        const cols = Math.min(tileW, width - x);
        const rows = Math.min(tileH, height - glY);
        for (const [i, j] of shifts) {
          const shifted: SurfaceView = options.tileable
            ? { ...view, sliceRect: [rx - i * rw, ry - j * rh, rw, rh] }
            : view;
          device.draw({
            program: material.program,
            mesh,
            target,
            uniforms: { ...material.uniforms, ...viewUniforms(shifted, width, height, [x, glY, cols, rows]) },
            viewport: [0, 0, cols, rows],
            clear: solid ? (options.background ?? [0, 0, 0, 0]) : undefined,
            depthTest: solid,
          });
          device.readPixelsInto(target, [0, 0, cols, rows], tile, cols);
          for (let r = 0; r < rows; r++) {
            const gy = glY + r;
            const wy = options.tileable ? fade((gy + 0.5) / height) : 0;
            const out = (height - 1 - gy) * width; // rows top to bottom
            for (let c = 0; c < cols; c++) {
              const wx = options.tileable ? fade((x + c + 0.5) / width) : 0;
              const w = (i ? wx : 1 - wx) * (j ? wy : 1 - wy);
              const s = (r * cols + c) * 4;
              const d = (out + x + c) * 4;
              for (let ch = 0; ch < 4; ch++) image[d + ch] += w * tile[s + ch];
            }
          }
        }
      }
    }
  } finally {
    device.deleteTarget(target);
    device.deleteMesh(mesh);
  }
  return image;
}

/** smoothstep over the last half of the axis: the weight of the copy shifted by one slice. */
function fade(t: number): number {
  const s = Math.min(1, Math.max(0, (t - 0.5) / 0.5));
  return s * s * (3 - 2 * s);
}
