/**
 * The function a shaders/ file defines. A node type's files are named after the type
 * (`math/floor` is nodes/math/floor.ts and shaders/math/floor.glsl), but its GLSL function
 * cannot always be: `floor` is a GLSL built-in, so the file defines `round_down`. Every
 * library file defines one function name (overloads and genType allowed); library code and
 * code nodes call it by that name, and this is the one place that maps names and files.
 */
import { shaderSources } from './shaderSources.generated';

// A top-level definition: a return type at the start of a line, a name, "(". The library is
// reviewed code written this way; test/nodes/shaderFunction.test.ts checks it against the parser.
const DEFINITION = /^(?:float|int|uint|bool|void|genType|[iu]?vec[234]|mat[234])\s+([A-Za-z_]\w*)\s*\(/gm;

let names: Map<string, string> | null = null;
let paths: Map<string, string> | null = null;

function index(): void {
  names = new Map();
  paths = new Map();
  for (const path of Object.keys(shaderSources).sort()) {
    const code = shaderSources[path].replace(/\/\*[\s\S]*?\*\//g, ' ').replace(/\/\/[^\n]*/g, ' ');
    const defined = new Set([...code.matchAll(DEFINITION)].map((m) => m[1]));
    if (defined.size !== 1)
      throw new Error(
        `shaders/${path}.glsl must define exactly one function name (overloads allowed); it defines ${defined.size ? [...defined].join(', ') : 'none'}`,
      );
    const [name] = defined;
    const other = paths.get(name);
    if (other !== undefined) throw new Error(`shaders/${path}.glsl and shaders/${other}.glsl both define ${name}()`);
    names.set(path, name);
    paths.set(name, path);
  }
}

/** The GLSL name of the function shaders/`path`.glsl defines. */
export function shaderFunctionName(path: string): string {
  if (!names) index();
  const name = names!.get(path);
  if (name === undefined) throw new Error(`no shader file shaders/${path}.glsl`);
  return name;
}

/** shaders/ path by the function name it defines. */
export function shaderPathsByFunction(): ReadonlyMap<string, string> {
  if (!paths) index();
  return paths!;
}
