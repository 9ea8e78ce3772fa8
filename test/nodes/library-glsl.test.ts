// Library functions evaluated by the GPU (Mesa llvmpipe, highp = 32-bit float) against
// independent JavaScript references.
import { shaderPathsByFunction } from '../../src/nodes/shaderFunction';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { evaluate, type Sample } from './libraryGpuEval';
import { sampleGraph } from '../../src/node/sample';
import { closeSharedDevice } from '../../src/node/sharedDevice';
import { requireMesa } from '../support/requireTools';
import type { GraphDocument, NodeInstance, ParamValue } from '../../src/graph/types';

beforeAll(() => {
  requireMesa();
});
afterAll(() => closeSharedDevice());

/** A document from [id, type, params] nodes and "from.port->to.port" wires. */
function graph(nodes: [string, string, Record<string, ParamValue>?][], wires: string[]): GraphDocument {
  return {
    format: 'texgraph/1',
    nodes: nodes.map(([id, type, params]): NodeInstance => ({ id, type, position: [0, 0], params: params ?? {} })),
    edges: wires.map((w, i) => {
      const [[fn, fp], [tn, tp]] = w.split('->').map((end) => end.split('.'));
      return { id: `e${i}`, from: { node: fn, port: fp }, to: { node: tn, port: tp } };
    }),
    groups: {},
  };
}

/** Expects two lists of numbers to agree within an absolute-plus-relative tolerance. */
function expectClose(actual: readonly number[], expected: readonly number[], tol = 1e-5, what = ''): void {
  expect(actual.length, what).toBe(expected.length);
  actual.forEach((a, i) => {
    const e = expected[i];
    if (a === e) return; // also infinities
    expect(Math.abs(a - e), `${what} [${i}]: ${a} vs ${e}`).toBeLessThanOrEqual(tol * (1 + Math.abs(e)));
  });
}

const rng = (seed: number) => () => {
  // mulberry32: reproducible sample points
  seed = (seed + 0x6d2b79f5) | 0;
  let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
  t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
  return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
};

describe('library GLSL values', () => {
  it('remap: linear map, clamp option, empty source range, float and vec3 overloads', () => {
    const cases = [
      // x, from_min, from_max, to_min, to_max
      [0.5, 0, 1, 10, 20],
      [2, 0, 1, 10, 20],
      [-1, 0, 1, 10, 20],
      [3, 2, 4, 1, -1],
      [0.25, 1, 0, 0, 100],
      [5, 3, 3, 7, 9],
    ];
    const samples: Sample[] = cases.map(([x, a, b, c, d]) => ({ a: [x, a, b], b: [c, d, 0] }));
    const ref = (x: number, a: number, b: number, c: number, d: number, clamped: boolean) => {
      if (a === b) return c;
      let t = (x - a) / (b - a);
      if (clamped) t = Math.min(1, Math.max(0, t));
      return c + t * (d - c);
    };
    const main = `vec3 a = tg_position; vec3 b = tg_normal;
      vec3 v = remap(vec3(a.x, a.x + 1.0, a.x - 1.0), a.y, a.z, b.x, b.y, true);
      tg_fragColor = vec4(remap(a.x, a.y, a.z, b.x, b.y, false), remap(a.x, a.y, a.z, b.x, b.y, true), v.y, v.z);`;
    const out = evaluate(['math/remap'], main, samples);
    cases.forEach(([x, a, b, c, d], i) => {
      expectClose(
        out[i],
        [
          ref(x, a, b, c, d, false),
          ref(x, a, b, c, d, true),
          ref(x + 1, a, b, c, d, true),
          ref(x - 1, a, b, c, d, true),
        ],
        1e-6,
        `case ${i}`,
      );
    });
  });

  describe('colour ramp', () => {
    // Unsorted on purpose: the GLSL must not rely on the order of the stops.
    const stops = [
      { pos: 0.8, color: [0, 0, 1, 1] },
      { pos: 0.2, color: [1, 0, 0, 1] },
      { pos: 0.5, color: [0, 1, 0, 0.5] },
    ];
    const colors = new Array<number>(64).fill(0);
    const positions = new Array<number>(16).fill(0);
    stops.forEach((s, i) => {
      colors.splice(i * 4, 4, ...s.color);
      positions[i] = s.pos;
    });
    // Reference: sort the stops, find the segment holding t, interpolate (Blender's ColorRamp).
    const ref = (t: number, mode: number): number[] => {
      const sorted = [...stops].sort((a, b) => a.pos - b.pos);
      if (t < sorted[0].pos) return sorted[0].color;
      const last = sorted[sorted.length - 1];
      if (t >= last.pos) return last.color;
      const k = sorted.findIndex((s, i) => t >= s.pos && t < sorted[i + 1].pos);
      const [lo, hi] = [sorted[k], sorted[k + 1]];
      if (mode === 1) return lo.color;
      let f = (t - lo.pos) / (hi.pos - lo.pos);
      if (mode === 2) f = f * f * (3 - 2 * f);
      return lo.color.map((c, j) => c + (hi.color[j] - c) * f);
    };
    const ts = [-0.5, 0, 0.1, 0.2, 0.25, 0.35, 0.5, 0.6, 0.7, 0.79, 0.8, 0.95, 1, 2];
    for (const [mode, name] of [
      [0, 'linear'],
      [1, 'constant'],
      [2, 'smooth'],
    ] as const) {
      it(`interpolates ${name}ly between unsorted stops and holds the ends`, () => {
        const out = evaluate(
          ['color/ramp'],
          'tg_fragColor = color_ramp(tg_position.x, u_colors, u_positions, u_count, u_mode);',
          ts.map((t) => ({ a: [t] })),
          {
            declarations:
              'uniform vec4 u_colors[16];\nuniform float u_positions[16];\nuniform int u_count;\nuniform int u_mode;',
            uniforms: {
              u_colors: { type: 'vec4[16]', value: colors },
              u_positions: { type: 'float[16]', value: positions },
              u_count: { type: 'int', value: stops.length },
              u_mode: { type: 'int', value: mode },
            },
          },
        );
        ts.forEach((t, i) => expectClose(out[i], ref(t, mode), 1e-6, `t=${t}`));
      });
    }

    it('gives the single colour for one stop and transparent black for none', () => {
      const run = (count: number) =>
        evaluate(
          ['color/ramp'],
          'tg_fragColor = color_ramp(tg_position.x, u_colors, u_positions, u_count, 0);',
          [{ a: [0] }, { a: [0.9] }],
          {
            declarations: 'uniform vec4 u_colors[16];\nuniform float u_positions[16];\nuniform int u_count;',
            uniforms: {
              u_colors: { type: 'vec4[16]', value: colors },
              u_positions: { type: 'float[16]', value: positions },
              u_count: { type: 'int', value: count },
            },
          },
        );
      expect(run(1)).toEqual([stops[0].color, stops[0].color]);
      expect(run(0)).toEqual([
        [0, 0, 0, 0],
        [0, 0, 0, 0],
      ]);
    });
  });

  it('HSV: matches the textbook conversion and round-trips', () => {
    // Reference: Smith's hexcone model (SIGGRAPH 1978), hue in turns.
    const toHsv = ([r, g, b]: number[]): number[] => {
      const max = Math.max(r, g, b);
      const d = max - Math.min(r, g, b);
      let h = 0;
      if (d > 0) {
        if (max === r) h = ((g - b) / d + 6) % 6;
        else if (max === g) h = (b - r) / d + 2;
        else h = (r - g) / d + 4;
      }
      return [h / 6, max > 0 ? d / max : 0, max];
    };
    const next = rng(7);
    const colours = Array.from({ length: 200 }, () => [next(), next(), next()]);
    colours.push([1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1], [0, 0, 0], [0.5, 0.5, 0.5], [1, 1, 0]);
    const out = evaluate(
      ['color/rgb_to_hsv', 'color/hsv_to_rgb'],
      'vec4 hsv = rgb_to_hsv(vec4(tg_position, 0.25)); vec4 back = hsv_to_rgb(hsv); tg_fragColor = tg_normal.x > 0.5 ? back : hsv;',
      [...colours.map((c) => ({ a: c })), ...colours.map((c) => ({ a: c, b: [1, 0, 0] }))],
    );
    colours.forEach((c, i) => {
      const [h, s, v] = toHsv(c);
      const got = out[i];
      // hue is circular: 0 and 1 are the same red
      const dh = Math.min(Math.abs(got[0] - h), 1 - Math.abs(got[0] - h));
      if (s > 1e-4) expect(dh, `hue of ${c}`).toBeLessThan(1e-5);
      expectClose(got.slice(1), [s, v, 0.25], 1e-5, `hsv of ${c}`);
      expectClose(out[colours.length + i], [...c, 0.25], 1e-5, `round trip of ${c}`);
    });
  });

  it('HSV adjust: a half-turn hue shift of a primary gives its complement; saturation 0 gives grey', () => {
    const main = 'tg_fragColor = hsv_adjust(vec4(tg_position, 1.0), tg_normal.x, tg_normal.y, tg_normal.z);';
    const out = evaluate(['color/hsv_adjust'], main, [
      { a: [1, 0, 0], b: [0.5, 1, 1] },
      { a: [0, 1, 0], b: [1 / 3, 1, 1] },
      { a: [0.8, 0.4, 0.2], b: [0, 0, 1] },
      { a: [0.8, 0.4, 0.2], b: [0, 1, 0.5] },
    ]);
    expectClose(out[0], [0, 1, 1, 1], 1e-5, 'red + 0.5');
    expectClose(out[1], [0, 0, 1, 1], 1e-5, 'green + 1/3');
    expectClose(out[2], [0.8, 0.8, 0.8, 1], 1e-5, 'desaturated');
    expectClose(out[3], [0.4, 0.2, 0.1, 1], 1e-5, 'half value');
  });

  it('bricks: mask and per-brick id match a JS reference of the layout and the hash', () => {
    const [w, h, mortar, offset] = [0.5, 0.25, 0.04, 0.5];
    const lowbias32 = (col: number, row: number): number => {
      let k = (Math.imul(col | 0, 0x9e3779b9) ^ Math.imul(row | 0, 0x85ebca6b)) >>> 0;
      k = (k ^ (k >>> 16)) >>> 0;
      k = Math.imul(k, 0x7feb352d) >>> 0;
      k = (k ^ (k >>> 15)) >>> 0;
      k = Math.imul(k, 0x846ca68b) >>> 0;
      k = (k ^ (k >>> 16)) >>> 0;
      return (k >>> 8) / 16777216;
    };
    const ref = (x: number, y: number): [number, number] => {
      const row = Math.floor(y / h);
      const sx = x - row * offset * w;
      const col = Math.floor(sx / w);
      const lx = sx - col * w;
      const ly = y - row * h;
      const m = mortar / 2;
      const inside = lx >= m && lx <= w - m && ly >= m && ly <= h - m ? 1 : 0;
      return [inside, lowbias32(col, row)];
    };
    const next = rng(11);
    const points: number[][] = [];
    while (points.length < 400) {
      const x = (next() - 0.5) * 8;
      const y = (next() - 0.5) * 8;
      // keep clear of joint edges, where float32 and float64 may round to different sides
      const row = Math.floor(y / h);
      const lx = (((x - row * offset * w) % w) + w) % w;
      const ly = ((y % h) + h) % h;
      const near = (v: number, size: number) =>
        [mortar / 2, size - mortar / 2, 0, size].some((e) => Math.abs(v - e) < 1e-4);
      if (!near(lx, w) && !near(ly, h)) points.push([x, y]);
    }
    const out = evaluate(
      ['pattern/bricks'],
      'float id; float m = bricks(tg_position, 0.5, 0.25, 0.04, 0.5, id); tg_fragColor = vec4(m, id, 0.0, 1.0);',
      points.map((p) => ({ a: [p[0], p[1], 0] })),
    );
    let onMortar = 0;
    points.forEach(([x, y], i) => {
      const [mask, id] = ref(x, y);
      onMortar += 1 - mask;
      expect(out[i][0], `mask at ${x}, ${y}`).toBe(mask);
      expect(out[i][1], `id at ${x}, ${y}`).toBe(id);
    });
    // Joints are 0.04 of 0.5 x 0.25 bricks: about 23% of the wall.
    expect(onMortar / points.length).toBeGreaterThan(0.15);
    expect(onMortar / points.length).toBeLessThan(0.32);
  });

  it('power, divide, modulo, logarithm and roots are safe where GLSL is undefined', () => {
    const cases: [string, number, number, number][] = [
      ['power', -2, 3, -8],
      ['power', -2, 2, 4],
      ['power', -2, 0.5, 0],
      ['power', 0, 0, 1],
      ['power', 0, -1, 0],
      ['power', 0, 2, 0],
      ['power', 2, 0.5, Math.SQRT2],
      ['power', -0.5, -3, -8],
      ['power', 10, 50.5, Infinity], // overflows float32: inf, not NaN
      ['power', -10, 51, -Infinity],
      ['divide', 1, 0, 0],
      ['divide', -3, 4, -0.75],
      ['modulo', -1, 3, 2],
      ['modulo', 7, -3, -2],
      ['modulo', 5, 0, 0],
      ['logarithm', -1, 0, 0],
      ['logarithm', 0, 0, 0],
      ['logarithm', Math.E, 0, 1],
      ['square_root', -4, 0, 0],
      ['square_root', 9, 0, 3],
      ['inverse_square_root', 0, 0, 0],
      ['inverse_square_root', -4, 0, 0],
      ['logarithm', -1e30, 0, 0],
      ['inverse_square_root', 4, 0, 0.5],
      ['arctangent2', 0, 0, 0],
      ['arctangent2', 1, -1, (3 * Math.PI) / 4],
      ['arcsine', 2, 0, Math.PI / 2],
    ];
    const fns = [...new Set(cases.map((c) => c[0]))];
    const unary = new Set(['logarithm', 'square_root', 'inverse_square_root', 'arcsine']);
    const main = fns
      .map(
        (f, k) =>
          `${k ? 'else ' : ''}if (int(tg_normal.x) == ${k}) r = ${f}(tg_position.x${unary.has(f) ? '' : ', tg_position.y'});`,
      )
      .join('\n');
    const out = evaluate(
      fns.map((f) => shaderPathsByFunction().get(f) ?? `math/${f}`),
      `float r = -999.0;\n${main}\n// the vec3 overload must agree component-wise
      vec3 v = vec3(0.0);
      ${fns.map((f, k) => `if (int(tg_normal.x) == ${k}) v = ${f}(vec3(tg_position.x)${unary.has(f) ? '' : ', vec3(tg_position.y)'});`).join('\n')}
      tg_fragColor = vec4(r, v);`,
      cases.map(([f, x, y]) => ({ a: [x, y, 0], b: [fns.indexOf(f), 0, 0] })),
    );
    cases.forEach(([f, x, y, want], i) => expectClose(out[i], [want, want, want, want], 1e-6, `${f}(${x}, ${y})`));
  });

  it('compare and smooth_step', () => {
    const samples: Sample[] = [{ a: [1, 2, 0] }, { a: [2, 1, 0] }, { a: [1, 1.0005, 0] }, { a: [1, 1.1, 0] }];
    const out = evaluate(
      ['math/compare'],
      'vec2 a = tg_position.xy; tg_fragColor = vec4(compare(a.x, a.y, 0, 0.001), compare(a.x, a.y, 1, 0.001), compare(a.x, a.y, 2, 0.001), compare(a.x, a.y, 3, 0.001));',
      samples,
    );
    expect(out).toEqual([
      [1, 0, 0, 1],
      [0, 1, 0, 1],
      [1, 0, 1, 0],
      [1, 0, 0, 1],
    ]);
    const hermite = (e0: number, e1: number, x: number) => {
      if (e0 === e1) return x >= e0 ? 1 : 0;
      const t = Math.min(1, Math.max(0, (x - e0) / (e1 - e0)));
      return t * t * (3 - 2 * t);
    };
    const cases = [
      [0, 1, 0.25],
      [0, 1, -1],
      [1, 0, 0.25],
      [1, 0, 2],
      [0.5, 0.5, 0.4],
      [0.5, 0.5, 0.5],
    ];
    const s = evaluate(
      ['math/smoothstep'],
      'tg_fragColor = vec4(smooth_step(tg_position.x, tg_position.y, tg_position.z));',
      cases.map((c) => ({ a: c })),
    );
    cases.forEach(([e0, e1, x], i) =>
      expectClose([s[i][0]], [hermite(e0, e1, x)], 1e-6, `smooth_step(${e0}, ${e1}, ${x})`),
    );
  });

  it('rotations match Rodrigues and Euler-matrix references; twist rotates with height', () => {
    const rodrigues = (p: number[], axis: number[], deg: number): number[] => {
      const len = Math.hypot(...axis);
      const k = axis.map((x) => x / len);
      const a = (deg * Math.PI) / 180;
      const [c, s] = [Math.cos(a), Math.sin(a)];
      const kxp = [k[1] * p[2] - k[2] * p[1], k[2] * p[0] - k[0] * p[2], k[0] * p[1] - k[1] * p[0]];
      const kdp = k[0] * p[0] + k[1] * p[1] + k[2] * p[2];
      return p.map((x, i) => x * c + kxp[i] * s + k[i] * kdp * (1 - c));
    };
    const matMul = (m: number[][], v: number[]) => m.map((row) => row[0] * v[0] + row[1] * v[1] + row[2] * v[2]);
    const euler = (p: number[], d: number[]): number[] => {
      const [x, y, z] = d.map((v) => (v * Math.PI) / 180);
      const rx = [
        [1, 0, 0],
        [0, Math.cos(x), -Math.sin(x)],
        [0, Math.sin(x), Math.cos(x)],
      ];
      const ry = [
        [Math.cos(y), 0, Math.sin(y)],
        [0, 1, 0],
        [-Math.sin(y), 0, Math.cos(y)],
      ];
      const rz = [
        [Math.cos(z), -Math.sin(z), 0],
        [Math.sin(z), Math.cos(z), 0],
        [0, 0, 1],
      ];
      return matMul(rz, matMul(ry, matMul(rx, p)));
    };
    fc.assert(
      fc.property(
        fc.array(fc.double({ min: -2, max: 2, noNaN: true }), { minLength: 3, maxLength: 3 }),
        fc
          .array(fc.double({ min: -1, max: 1, noNaN: true }), { minLength: 3, maxLength: 3 })
          .filter((a) => Math.hypot(...a) > 0.1),
        fc.array(fc.double({ min: -180, max: 180, noNaN: true }), { minLength: 3, maxLength: 3 }),
        (p, axis, angles) => {
          // about the line through center = (0.5, -1, 2): center + R (p - center)
          const center = [0.5, -1, 2];
          const out = evaluate(
            ['coord/rotate'],
            'tg_fragColor = vec4(rotate_axis_angle(tg_position, tg_normal, tg_uv.x, vec3(0.5, -1.0, 2.0)), 0.0);',
            [{ a: p, b: axis, c: angles.slice(0, 1) }],
          );
          const moved = rodrigues(
            p.map((x, i) => x - center[i]),
            axis,
            angles[0],
          ).map((x, i) => x + center[i]);
          expectClose(out[0].slice(0, 3), moved, 2e-5, 'axis-angle');
          const e = evaluate(
            ['coord/rotate_euler'],
            'tg_fragColor = vec4(rotate_euler(tg_position, vec3(tg_uv, u_z), vec3(0.0)), 0.0);',
            [{ a: p, c: angles.slice(0, 2) }],
            { declarations: 'uniform float u_z;', uniforms: { u_z: { type: 'float', value: angles[2] } } },
          );
          expectClose(e[0].slice(0, 3), euler(p, angles), 2e-5, 'euler');
          const t = evaluate(
            ['coord/twist'],
            'tg_fragColor = vec4(twist(tg_position, vec3(0.0, 0.0, 2.0), tg_uv.x, vec3(0.0)), 0.0);',
            [{ a: p, c: [angles[0]] }],
          );
          expectClose(t[0].slice(0, 3), rodrigues(p, [0, 0, 1], angles[0] * p[2]), 2e-5, 'twist');
        },
      ),
      { numRuns: 12 },
    );
  });

  it('mix colours: every blend mode against its formula', () => {
    const blend = [
      (a: number, b: number) => b,
      (a: number, b: number) => a * b,
      (a: number, b: number) => 1 - (1 - a) * (1 - b),
      (a: number, b: number) => (a < 0.5 ? 2 * a * b : 1 - 2 * (1 - a) * (1 - b)),
      (a: number, b: number) => a + b,
      (a: number, b: number) => a - b,
      (a: number, b: number) => Math.abs(a - b),
      (a: number, b: number) => Math.min(a, b),
      (a: number, b: number) => Math.max(a, b),
    ];
    const a = [0.2, 0.7, 0.5];
    const b = [0.6, 0.3, 0.9];
    const factor = 0.75;
    const out = evaluate(
      ['color/mix'],
      'tg_fragColor = mix_colors(vec4(tg_position, 1.0), vec4(tg_normal, 0.2), 0.75, int(tg_uv.x));',
      blend.map((_, mode) => ({ a, b, c: [mode] })),
    );
    blend.forEach((f, mode) => {
      const want = [...a.map((x, i) => x + (f(x, b[i]) - x) * factor), 1 + (0.2 - 1) * factor];
      expectClose(out[mode], want, 1e-6, `mode ${mode}`);
    });
  });

  it('patterns: checker, stripes, rings, grid and dots against their formulas', () => {
    const next = rng(3);
    const pts = Array.from({ length: 120 }, () => [next() * 4 - 2, next() * 4 - 2, next() * 4 - 2]);
    const out = evaluate(
      ['pattern/checker', 'pattern/stripes', 'pattern/rings', 'pattern/dots'],
      'float ring; float r = rings(tg_position, vec3(0.0, 0.0, 3.0), 2.0, 0.1, ring); tg_fragColor = vec4(checker(tg_position, 3.0), stripes(tg_position, vec3(0.0, 2.0, 0.0), 1.5, 0.25), r, ring);',
      pts.map((p) => ({ a: p })),
    );
    pts.forEach((p, i) => {
      const cell = p.map((x) => Math.floor(x * 3));
      const checker = (((cell[0] + cell[1] + cell[2]) % 2) + 2) % 2;
      const stripes = 0.5 + 0.5 * Math.sin(2 * Math.PI * 1.5 * (p[1] + 0.25));
      const phase = 2 * (Math.hypot(p[0], p[1]) + 0.1);
      const rings = 0.5 - 0.5 * Math.cos(2 * Math.PI * phase);
      expect(out[i][0], `checker at ${p}`).toBe(checker);
      expectClose(out[i].slice(1), [stripes, rings, Math.floor(phase)], 2e-5, `at ${p}`);
    });
    const grid = evaluate(
      ['pattern/grid', 'pattern/dots'],
      'tg_fragColor = vec4(grid(tg_position, 2.0, 0.2), dots(tg_position, 2.0, 0.3, 0.0), 0.0, 0.0);',
      [
        { a: [0.02, 0.3, 0] }, // near the x = 0 line: 0.04 cells < 0.1
        { a: [0.25, 0.25, 0] }, // cell centre
        { a: [0.3, 1.04, 0] }, // near y = 1 (cell line 2): 0.08 cells
        { a: [0.3, 1.06, 0] }, // 0.12 cells from a line
      ],
    );
    expect(grid.map((g) => g[0])).toEqual([1, 0, 1, 0]);
    // dots: cell centres at (0.25, 0.25) + k/2; radius 0.3 cells = 0.15 units
    expect(grid.map((g) => g[1])).toEqual([0, 1, 0, 0]);
  });
});

// The same nodes as graphs: definitions, defaults, parameter uniforms (bool, int enum,
// ramp) and conversions as the compiler emits them, sampled through sampleGraph.
describe('library nodes in graphs (sampleGraph)', () => {
  const next = rng(5);
  const points = Array.from({ length: 64 }, () => [next() * 4 - 2, next() * 4 - 2, next() * 2 - 1]);

  it('remap of position.x from [-2, 2] to [10, 0], clamped and not', async () => {
    for (const clamped of [false, true]) {
      const doc = graph(
        [
          ['pos', 'input/position'],
          ['r', 'math/remap', { from_min: -1, from_max: 1, to_min: 10, to_max: 0, clamped }],
          ['out', 'output/surface'],
        ],
        ['pos.x->r.x', 'r.out->out.color'],
      );
      const values = (await sampleGraph(doc, points, { target: { kind: 'node', node: 'r' } })) as number[];
      points.forEach(([x], i) => {
        const t = (Math.fround(x) + 1) / 2;
        const want = 10 - 10 * (clamped ? Math.min(1, Math.max(0, t)) : t);
        expect(Math.abs(values[i] - want), `x=${x} clamped=${clamped}`).toBeLessThan(1e-5);
      });
    }
  });

  it('colour ramp node: a ramp parameter with unsorted stops, each interpolation', async () => {
    const stops = [
      { pos: 0.75, color: [0, 0, 1, 1] as const },
      { pos: 0.25, color: [1, 0.5, 0, 1] as const },
    ];
    const ts = [0, 0.25, 0.4, 0.5, 0.6, 0.75, 1];
    for (const interpolation of ['linear', 'constant', 'smooth'] as const) {
      const doc = graph(
        [
          ['pos', 'input/position'],
          ['ramp', 'color/ramp', { ramp: { interpolation, stops } }],
          ['out', 'output/surface'],
        ],
        ['pos.x->ramp.t', 'ramp.out->out.color'],
      );
      const values = (await sampleGraph(
        doc,
        ts.map((t) => [t, 0, 0]),
      )) as number[][];
      ts.forEach((t, i) => {
        let f = Math.min(1, Math.max(0, (t - 0.25) / 0.5));
        if (interpolation === 'constant') f = t >= 0.75 ? 1 : 0;
        if (interpolation === 'smooth') f = f * f * (3 - 2 * f);
        const want = stops[1].color.map((c, k) => c + (stops[0].color[k] - c) * f);
        expectClose(values[i], want, 1e-6, `${interpolation} t=${t}`);
      });
    }
  });

  it('RGB -> HSV -> RGB of position-derived colours is the identity', async () => {
    const doc = graph(
      [
        ['pos', 'input/position'],
        ['fr', 'math/fract'],
        ['hsv', 'color/rgb_to_hsv'],
        ['rgb', 'color/hsv_to_rgb'],
        ['out', 'output/surface'],
      ],
      ['pos.out->fr.x', 'fr.out->hsv.color', 'hsv.out->rgb.hsv', 'rgb.out->out.color'],
    );
    const values = (await sampleGraph(doc, points)) as number[][];
    points.forEach((p, i) => {
      const rgb = p.map((c) => Math.fround(c) - Math.floor(Math.fround(c)));
      expectClose(values[i], [...rgb, 1], 2e-5, `at ${p}`);
    });
  });

  it('bricks node: mask and brick id ports at brick centres and on joints', async () => {
    const doc = graph(
      [
        ['pos', 'input/position'],
        ['b', 'pattern/bricks', { brick_width: 1, brick_height: 0.5, mortar: 0.1, row_offset: 0.5 }],
        ['out', 'output/surface'],
      ],
      ['pos.out->b.p', 'b.out->out.color'],
    );
    // Brick centres: row r spans y in [r/2, r/2 + 0.5); its bricks start at x = r * 0.5 + k.
    const centres = [
      [0.5, 0.25, 0],
      [1.5, 0.25, 0],
      [1.0, 0.75, 0],
      [0, -0.25, 0], // row -1 starts at x = -0.5
    ];
    const joints = [
      [1.0, 0.25, 0], // vertical joint of row 0
      [0.3, 0.5, 0], // bed joint between rows 0 and 1
      [1.5, 0.75, 0], // vertical joint of row 1, shifted by half a brick
    ];
    const mask = await sampleGraph(doc, [...centres, ...joints], { target: { kind: 'node', node: 'b' } });
    expect(mask).toEqual([1, 1, 1, 1, 0, 0, 0]);
    const ids = (await sampleGraph(doc, centres, {
      target: { kind: 'node', node: 'b', port: 'brick_id' },
    })) as number[];
    ids.forEach((id) => expect(id >= 0 && id < 1).toBe(true));
    expect(new Set(ids).size).toBe(ids.length);
    // Two points of one brick share its id.
    const same = (await sampleGraph(
      doc,
      [
        [0.2, 0.1, 0],
        [0.8, 0.4, 0],
      ],
      { target: { kind: 'node', node: 'b', port: 'brick_id' } },
    )) as number[];
    expect(same[0]).toBe(same[1]);
    expect(same[0]).toBe(ids[0]);
  });
});
