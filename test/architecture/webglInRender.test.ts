// docs/architecture.md: only src/render touches WebGL. Files elsewhere may name the context's type
// (a caller hands texgraph its context) but make no WebGL call on it; src/node's calls go
// to the native EGL addon, which is its own business.
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';

const SRC = fileURLToPath(new URL('../../src', import.meta.url));
/** A WebGL call: gl.something( on a context, or asking a canvas for one. */
const WEBGL_CALL = /\bgl\.(?!canvas\b)[A-Za-z]+\s*\(|getContext\(\s*['"]webgl/;

function files(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const full = join(dir, name);
    return statSync(full).isDirectory() ? files(full) : name.endsWith('.ts') ? [full] : [];
  });
}

describe('WebGL stays in src/render', () => {
  it('no file outside src/render (and src/node, which drives EGL) makes WebGL calls', () => {
    const offenders = files(SRC)
      .map((f) => relative(SRC, f).split('\\').join('/'))
      .filter((f) => !f.startsWith('render/') && !f.startsWith('node/'))
      .filter((f) =>
        readFileSync(join(SRC, f), 'utf8')
          .split('\n')
          .some((line) => WEBGL_CALL.test(line) && !line.trim().startsWith('//') && !line.trim().startsWith('*')),
      );
    expect(offenders).toEqual([]);
  });

  it('the check finds a WebGL call', () => {
    expect(WEBGL_CALL.test('    gl.useProgram(program);')).toBe(true);
    expect(WEBGL_CALL.test("canvas.getContext('webgl2')")).toBe(true);
    expect(WEBGL_CALL.test("this.gl.canvas.addEventListener('webglcontextlost', f)")).toBe(false);
  });
});
