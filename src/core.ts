/** What both public entry points (src/index.ts for browsers, src/node.ts for Node) export: documents, the compiler and the node library, which run anywhere. */
export { parseGraph, type ParseGraphOptions } from './compiler/parseGraph';
export { compile } from './compiler/compile';
export { uniformValues } from './compiler/uniformValues';
export type {
  CompileOptions,
  CompileResult,
  CompileStage,
  CompileTarget,
  NodeLineRange,
  UniformBinding,
  UniformType,
} from './compiler/types';
export type { ParseResult, Placeholder } from './graph/parseDocument';
export type { Diagnostic, DiagnosticSeverity } from './graph/diagnostic';
export { FORMAT } from './graph/types';
export type {
  Edge,
  GraphDocument,
  GroupDefinition,
  GroupOrigin,
  InterfacePort,
  NodeInstance,
  ParamValue,
  PortRef,
  PortType,
  RampInterpolation,
  RampStop,
  RampValue,
  Scope,
  DocumentMesh,
  TextureTransform,
  ViewState,
} from './graph/types';
export {
  DEFAULT_TEXTURE_TRANSFORM,
  MAX_MESH_TRIANGLES,
  MESH_EXTENSIONS,
  MeshError,
  hashMeshFiles,
  meshFrame,
  readMesh,
  textureSpaceMatrix,
} from './mesh';
export type { MeshBounds, MeshFile, ReadMeshResult, SurfaceMesh } from './mesh';
export { libraryNodes } from './nodes/library';
export type { InputSpec, NodeCategory, NodeDefinition, SettingSpec, Widget } from './nodes/types';
