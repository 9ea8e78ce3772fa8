/** sampleGraph(): a graph's value at given 3D positions, read back as 32-bit floats. */
import type { CompileTarget } from '../compiler/types';
import type { GraphDocument } from '../graph/types';
import { compileView } from './compileView';
import { samplePoints, type SampleValue } from './samplePoints';
import { sharedDevice } from './sharedDevice';
import { TexgraphError } from './TexgraphError';

export type { SampleValue } from './samplePoints';

/** Options of sampleGraph. */
export interface SampleOptions {
  /** Which output to read: the graph output (default) or one node's port. */
  readonly target?: CompileTarget;
  /** tg_time in seconds; 0 when absent. */
  readonly time?: number;
}

/**
 * Evaluates the compiled graph once per point (tg_position = the point, tg_normal =
 * +z, tg_uv = its xy) on the GPU and returns a number per point for float outputs, an
 * array for vectors (CompileResult.outputType says which). Rejects with a
 * TexgraphError carrying node diagnostics when the graph or its GLSL has errors.
 */
export async function sampleGraph(
  doc: GraphDocument,
  points: readonly (readonly number[])[],
  options: SampleOptions = {},
): Promise<SampleValue[]> {
  points.forEach((p, i) => {
    if (!Array.isArray(p) || p.length !== 3 || !p.every((c) => typeof c === 'number' && Number.isFinite(c))) {
      throw new TexgraphError(`point ${i} must be [x, y, z] with three finite numbers, got ${JSON.stringify(p)}`);
    }
  });
  const compiled = compileView(doc, 'sample', options.target);
  const uniforms = { ...compiled.uniforms, tg_time: { type: 'float' as const, value: options.time ?? 0 } };
  return samplePoints(sharedDevice(), compiled.program, uniforms, points, compiled.fragment.outputType ?? 'vec4');
}
