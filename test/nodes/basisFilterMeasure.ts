// Measures how much of a basis noise a box filter keeps (shaders/fractal/basis_*_filter):
// at random points of [-500, 500]^4, the noise n at the centre of a square box of
// footprint x lattice cells in the xy-plane (x = tg_footprint of the slice, sqrt(2)
// times the box's width) and its average over the box on a grid of at least 12x12
// points. The share kept is the regression of the box average on n, cov(avg, n) /
// var(n): mean + share * (n - mean) is the best estimate of the average that n alone
// gives (least squares), for the signed noise and for |n|.
import { basisSetting } from '../../src/nodes/fractal/basisSetting';
import { evaluate } from './libraryGpuEval';

function lcg(seed: number): () => number {
  let s = seed >>> 0;
  return () => (s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 2 ** 32;
}

/** The shares of n and of |n| kept by a box of footprint x, from `count` boxes. */
export function measureFilterShare(
  basis: string,
  x: number,
  count = 2048,
  seed = 5,
): [signed: number, absolute: number] {
  const option = basisSetting.options.find((o) => o.value === basis);
  if (!option) throw new Error(`no basis ${basis}`);
  const noise = option.bind.basis_noise;
  const width = x / Math.SQRT2;
  const grid = Math.max(12, Math.ceil(8 * width));
  const rnd = lcg(seed);
  const samples = Array.from({ length: count }, () => ({
    a: [rnd() * 1000 - 500, rnd() * 1000 - 500, rnd() * 1000 - 500],
    b: [rnd() * 1000 - 500, 0, 0],
  }));
  const main = `vec4 c = vec4(tg_position, tg_normal.x);
    float n = ${noise}(c, vec3(256.0));
    float s = 0.0, sa = 0.0;
    for (int i = 0; i < ${grid}; i++) for (int j = 0; j < ${grid}; j++) {
      vec2 d = (vec2(float(i), float(j)) + 0.5) / ${grid}.0 - 0.5;
      float m = ${noise}(c + vec4(d * ${width.toFixed(7)}, 0.0, 0.0), vec3(256.0));
      s += m; sa += abs(m);
    }
    tg_fragColor = vec4(n, s / ${grid * grid}.0, abs(n), sa / ${grid * grid}.0);`;
  const values = evaluate([`fractal/${noise}`], main, samples);
  const share = (ci: number, cj: number) => {
    const mi = values.reduce((s, v) => s + v[ci], 0) / count;
    const mj = values.reduce((s, v) => s + v[cj], 0) / count;
    let cov = 0;
    let vi = 0;
    for (const v of values) {
      cov += (v[ci] - mi) * (v[cj] - mj);
      vi += (v[ci] - mi) ** 2;
    }
    return cov / vi;
  };
  return [share(0, 1), share(2, 3)];
}
