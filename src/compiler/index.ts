/** The compiler's public API: graph -> GLSL ES 3.00, uniform values, and info logs mapped back to nodes. */
export { compile, toVec4 } from './compile';
export { uniformValues } from './uniformValues';
export { uniformValue, rampUniforms, RAMP_MODES, RAMP_STOPS } from './uniformValue';
export { mapGlslLog, parseGlslLog, rangeAt } from './mapGlslLog';
export { parseGraph } from './parseGraph';
export { resolvePorts, portResolver } from './resolvePorts';
export type * from './types';
export { compileMaterial, usesMaterialInputs, MATERIAL_CHANNELS, MATERIAL_PORTS, type MaterialChannel, type MaterialOptions } from './material';
export { librarySource } from './librarySource';
