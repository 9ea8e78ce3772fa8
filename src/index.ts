/**
 * The public browser API of texgraph (`import { ... } from 'texgraph'`): read and compile
 * graphs, render them into your own WebGL2 context (canvas, texture or GLSL function),
 * and embed the editor. ESM only, no globals; everything here also runs in a worker
 * except what needs a canvas or the DOM.
 */
export * from './core';

export {
  createRenderer,
  Renderer,
  type DrawOptions,
  type LoadResult,
  type RendererOptions,
  type RendererSurface,
  type SliceOptions,
  type TextureOptions,
} from './embed/Renderer';
export {
  glslFunction,
  TexgraphFunction,
  type TexgraphFunctionResult,
  type UniformSlot,
} from './embed/TexgraphFunction';
export type { GlslFunctionOptions } from './embed/glslFunction';
export type { ParameterScope, SetParameterResult } from './embed/GraphParameters';
export type { UniformData } from './embed/uploadUniform';
export {
  createEditor,
  TexgraphEditor,
  type AddNodeOptions,
  type EditorEventName,
  type EditorEvents,
  type EditorOptions,
  type EditorPanels,
  type EditorTheme,
  type EditResult,
  type ExportPngOptions,
} from './embed/TexgraphEditor';
export type { ChangeOrigin } from './session/EditorStore';
export type { MainShape } from './render/preview/MainPreview';
