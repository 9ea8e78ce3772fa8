// Builds stand-alone GLSL ES 3.00 fragment shaders around library functions and checks
// them with glslangValidator, independently of the compiler: a function, every library
// function it calls (found by name, as the compiler resolves them), genType expanded to
// all four types, settings bound (a function that others call gets its node's default
// options, as in the compiler).
import { shaderFunctionName } from '../../src/nodes/shaderFunction';
import { shaderSources } from '../../src/nodes/shaderSources.generated';
import { spawnSync } from 'node:child_process';
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative, sep } from 'node:path';
import { fileURLToPath } from 'node:url';
import { libraryNodes } from '../../src/nodes/library';

/** The shaders/ folder of this checkout. */
export const SHADER_DIR = fileURLToPath(new URL('../../shaders', import.meta.url));

/** Every shaders/ file: path without extension -> text. */
export function readShaderTree(dir = SHADER_DIR): Map<string, string> {
  const out = new Map<string, string>();
  const walk = (d: string): void => {
    for (const name of readdirSync(d).sort()) {
      const full = join(d, name);
      if (statSync(full).isDirectory()) walk(full);
      else if (name.endsWith('.glsl'))
        out.set(
          relative(dir, full)
            .split(sep)
            .join('/')
            .replace(/\.glsl$/, ''),
          readFileSync(full, 'utf8'),
        );
    }
  };
  walk(dir);
  return out;
}

/** Compiles a fragment shader with glslangValidator; the log on failure. */
export function validateFragment(source: string): { ok: boolean; log: string } {
  const r = spawnSync('glslangValidator', ['--stdin', '-S', 'frag'], { input: source, encoding: 'utf8' });
  return { ok: r.status === 0, log: `${r.stdout}${r.stderr}` };
}

// The shader interface every emitted program has (src/compiler/types.ts). tg_footprint is
// the compiler prelude's; a stand-in with the same meaning lets functions that call it compile.
const PRELUDE = `#version 300 es
precision highp float;
precision highp int;
in vec3 tg_position;
in vec3 tg_normal;
in vec2 tg_uv;
uniform float tg_time;
out vec4 tg_fragColor;
float tg_footprint(vec3 p) { return length(fwidth(p)); }
float tg_footprint(vec2 p) { return length(fwidth(p)); }
float tg_footprint(float p) { return fwidth(p); }
vec3 tg_pixel_dx(vec3 p) { return dFdx(p); }
vec3 tg_pixel_dy(vec3 p) { return dFdy(p); }
`;

const GEN_TYPES = ['float', 'vec2', 'vec3', 'vec4'];

function stripComments(text: string): string {
  return text.replace(/\/\*[\s\S]*?\*\//g, ' ').replace(/\/\/[^\n]*/g, ' ');
}

function substitute(text: string, bind: Readonly<Record<string, string>>): string {
  const words = Object.keys(bind);
  return words.length ? text.replace(new RegExp(`\\b(?:${words.join('|')})\\b`, 'g'), (w) => bind[w]) : text;
}

/** The identifiers a shader's node binds by default (its settings' default options), by shader path. */
const DEFAULT_BINDS: ReadonlyMap<string, Readonly<Record<string, string>>> = (() => {
  const out = new Map<string, Record<string, string>>();
  for (const def of libraryNodes) {
    if (!def.settings?.length || out.has(def.shader)) continue;
    out.set(
      def.shader,
      Object.assign({}, ...def.settings.map((s) => s.options.find((o) => o.value === s.default)?.bind ?? {})),
    );
  }
  return out;
})();

/** What surrounds the library functions in a unit: extra declarations and main's body. */
export interface UnitFrame {
  readonly declarations?: string;
  readonly main?: string;
}

/**
 * A complete fragment shader holding shaders/`paths` with `bind` applied, preceded by
 * the library functions they call (transitively, callees first). Generic functions
 * appear once per genType, as overloads.
 */
export function libraryUnit(
  tree: ReadonlyMap<string, string>,
  paths: string | readonly string[],
  bind: Readonly<Record<string, string>> = {},
  frame: UnitFrame = {},
): string {
  const byName = new Map<string, string>();
  // The library's files by the function each defines; a test's own files are named after theirs.
  const fnOf = (p: string) => (p in shaderSources ? shaderFunctionName(p) : p.slice(p.lastIndexOf('/') + 1));
  for (const p of tree.keys()) byName.set(fnOf(p), p);
  const emitted = new Set<string>();
  const parts: string[] = [];
  const visit = (p: string, binding: Readonly<Record<string, string>>, stack: readonly string[]): void => {
    if (emitted.has(p) || stack.includes(p)) return;
    const text = substitute(tree.get(p) ?? '', binding);
    const own = fnOf(p);
    for (const word of new Set(stripComments(text).match(/\b[A-Za-z_]\w*\b/g) ?? [])) {
      const dep = byName.get(word);
      if (dep !== undefined && word !== own) visit(dep, DEFAULT_BINDS.get(dep) ?? {}, [...stack, p]);
    }
    emitted.add(p);
    parts.push(/\bgenType\b/.test(text) ? GEN_TYPES.map((t) => text.replace(/\bgenType\b/g, t)).join('\n') : text);
  };
  for (const p of typeof paths === 'string' ? [paths] : paths) visit(p, { ...DEFAULT_BINDS.get(p), ...bind }, []);
  const main = frame.main ?? 'tg_fragColor = vec4(0.0);';
  return `${PRELUDE}${frame.declarations ?? ''}\n${parts.join('\n')}\nvoid main() {\n${main}\n}\n`;
}

/** The source lines a glslangValidator log points at, for failure messages. */
export function excerpt(text: string, log: string): string {
  const lines = text.split('\n');
  const hits = [...log.matchAll(/ERROR: 0:(\d+):/g)].map((m) => Number(m[1]));
  return hits
    .slice(0, 3)
    .map((n) => `${n}: ${lines[n - 1] ?? ''}`)
    .join('\n');
}
