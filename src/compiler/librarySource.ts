/**
 * Library functions as plain GLSL for renderers that append their own code to a compiled
 * shader (the PBR shading of shaders/shading/): each function once, dependencies first.
 */
import { Compilation } from './compilation';
import { defaultChoice } from './libraryFunctions';

/** The GLSL of the shaders/ functions at `paths` and everything they call. */
export function librarySource(paths: readonly string[]): string {
  const c = new Compilation({ format: 'texgraph/1', nodes: [], edges: [], groups: {} }, 'fragment');
  for (const path of paths) c.library(path, defaultChoice(path), null, { path: [], node: '' });
  return c.blocks.map((b) => b.lines.join('\n')).join('\n') + '\n';
}
