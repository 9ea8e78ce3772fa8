// Re-measures the filter tables (shaders/fractal/basis_*_filter.glsl) on Mesa and writes
// them: `npx tsx scripts/measure-basis-filter.ts [basis,...]` (all bases by default).
// Each table holds, at footprints 0, 0.25, ... 4 cells, the share of the noise and of
// its absolute value that a box over the pixel keeps (test/nodes/basisFilterMeasure.ts),
// made non-increasing and non-negative (the finest entries are within sampling error of 0).
import { writeFileSync } from 'node:fs';
import { basisSetting } from '../src/nodes/fractal/basisSetting';
import { measureFilterShare } from '../test/nodes/basisFilterMeasure';

const STEPS = 16;
const wanted = process.argv[2]?.split(',');

for (const option of basisSetting.options) {
  if (wanted && !wanted.includes(option.value)) continue;
  const noise = option.bind.basis_noise;
  const rows: [number, number][] = [[1, 1]];
  for (let i = 1; i <= STEPS; i++) {
    const [s, a] = measureFilterShare(option.value, i / 4);
    const [ps, pa] = rows[i - 1];
    rows.push([Math.min(ps, Math.max(s, 0)), Math.min(pa, Math.max(a, 0))]);
  }
  // Where one sample keeps only 3/4 (tg_fractal_octave_plan's onset), between entries.
  const onset = (c: 0 | 1) => {
    const i = rows.findIndex((r) => r[c] < 0.75);
    if (i < 0) return 4;
    return (i - 1 + (rows[i - 1][c] - 0.75) / (rows[i - 1][c] - rows[i][c])) / 4;
  };
  const entries = rows.map(([s, a]) => `vec2(${s.toFixed(3)}, ${a.toFixed(3)})`);
  const lines = [];
  for (let i = 0; i < entries.length; i += 6)
    lines.push(`        ${entries.slice(i, i + 6).join(', ')}${i + 6 < entries.length ? ',' : ''}`);
  const text = `// ${noise}_filter: the share of ${noise}'s deviation from its mean (x) and of |noise|'s
// from its mean (y) that a box filter over a pixel keeps, where the pixel's footprint
// spans \`footprint\` lattice cells (tg_footprint): the regression of the box average on
// the value at the box's centre. Measured on Mesa llvmpipe at 2,048 random boxes per
// footprint, every quarter cell up to 4 (scripts/measure-basis-filter.ts; the
// test/nodes fractal filter test re-measures some), then interpolated; it reaches 0 at 4.
// z and w: the footprints at which x and y fall to 3/4, where one sample stops being
// enough (tg_fractal_octave_plan). Range: [0, 1] for x and y, 1 at footprint 0; z, w > 0.
vec4 ${noise}_filter(float footprint) {
    const vec2 table[17] = vec2[17](
${lines.join('\n')}
    );
    return vec4(tg_fractal_filter_table(table, footprint), ${onset(0).toFixed(3)}, ${onset(1).toFixed(3)});
}
`;
  writeFileSync(new URL(`../shaders/fractal/${noise}_filter.glsl`, import.meta.url), text);
  process.stdout.write(`${noise}_filter.glsl\n`);
}
