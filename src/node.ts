/**
 * The public Node API of texgraph (`import { ... } from 'texgraph/node'`): read and compile
 * graphs, render them to images and sample their values headless through Mesa EGL, and
 * run golden-image checks. The texgraph command is a thin layer over these functions.
 */

// Documents and the compiler (the same functions as the browser API).
export * from './core';

// Rendering and sampling through the Mesa addon.
export { render, renderToPng, SHAPES, type Image, type RenderOptions, type Shape } from './node/render';
export { sampleGraph, sampleGraph as sample, type SampleOptions, type SampleValue } from './node/sample';
export { DEFAULT_CAMERA, type OrbitCamera } from './render/OrbitCamera';
export { readMeshFile } from './node/readMeshFile';
export { MIN_DISPLACEMENT_DENSITY, meshDensity } from './render/meshDisplacement';
export { bake, bakeMap, type BakeOptions, type BakeResult, type BakeTarget, type ExportedFile } from './node/bake';
export { MAPS, PRESET_NAMES, type MapId, type PresetName } from './export/index';
export type { DeviceInfo } from './render/Device';
export { closeSharedDevice } from './node/sharedDevice';
export { TexgraphError } from './node/TexgraphError';

// Images, GLSL validation and golden checks (what `texgraph golden` runs).
export { PngWriter, encodePng, DEFAULT_PNG_LEVEL, type PngWriterOptions, type RowFilter } from './node/PngWriter';
export { comparePixels, type CompareOptions, type Comparison } from './node/comparePixels';
export { runGolden, rendererId, type GoldenOptions, type GoldenResult, type GoldenStatus } from './node/golden';
export { graphCases, libraryCases, type GoldenCase } from './node/goldenCases';
export { validateGlsl, type GlslError, type GlslStage, type GlslValidation } from './node/glslang';
