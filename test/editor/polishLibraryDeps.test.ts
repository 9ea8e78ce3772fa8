/**
 * The compiler finds what a library function calls by scanning for `name(` (start-up speed);
 * this checks the scan against the GLSL parser's function calls for every shaders/ file,
 * every setting option and genType overload, so a library file the scan would misread fails here.
 */
import { parser } from '@shaderfrog/glsl-parser/index.js';
import { describe, expect, it } from 'vitest';
import { functionCalls } from '../support/parsedFunctionCalls';
import {
  calledNames,
  defaultChoice,
  isGeneric,
  libraryFunction,
  libraryFunctionPaths,
  settingsChoice,
  type LibraryFunction,
} from '../../src/compiler/libraryFunctions';
import { libraryNodes } from '../../src/nodes/library';
import { shaderSources } from '../../src/nodes/shaderSources.generated';

function parsedDeps(fn: LibraryFunction, path: string): string[] {
  const paths = libraryFunctionPaths();
  const deps = new Set<string>();
  for (const call of functionCalls(parser.parse(fn.text, { quiet: true }))) {
    const dep = paths.get(call.name);
    if (dep !== undefined && dep !== path && call.name !== fn.name) deps.add(dep);
  }
  return [...deps].sort();
}

describe('library dependencies', () => {
  it('the call scan equals the parser for every file, option and overload', () => {
    let checked = 0;
    for (const path of Object.keys(shaderSources)) {
      const choices = [defaultChoice(path)];
      for (const def of libraryNodes.filter((d) => d.shader === path)) {
        for (const spec of def.settings ?? []) {
          for (const o of spec.options) {
            const c = settingsChoice(def, {
              id: 'n',
              type: def.type,
              position: [0, 0],
              params: {},
              settings: { [spec.name]: o.value },
            });
            if (!Array.isArray(c)) choices.push(c);
          }
        }
      }
      for (const choice of choices) {
        for (const genType of isGeneric(path) ? ['float', 'vec3'] : [null]) {
          const fn = libraryFunction(path, choice, genType);
          expect(fn.deps, `${path} ${choice.suffix} ${genType}`).toEqual(parsedDeps(fn, path));
          if (fn.globals) expect(fn.globals.deps, `${path} globals`).toEqual(parsedDeps(fn.globals, path));
          checked++;
        }
      }
    }
    expect(checked).toBeGreaterThan(120);
  });

  it('ignores comments, method calls and names not followed by a call', () => {
    const names = calledNames(
      '// perlin3(p) in a comment\n/* fbm(x) */ float f(vec3 turbulence) { return v.length() + perlin2 + simplex3 (turbulence); }',
    );
    expect([...names].sort()).toEqual(['f', 'simplex3']);
  });
});
