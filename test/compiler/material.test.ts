/**
 * compileMaterial: every example compiles as a material (every channel, and each channel
 * alone) to GLSL glslangValidator accepts with a main() appended; its uniforms carry the
 * same names and values as the colour program's, so a parameter edit is one uniform in
 * either; channels not asked for cost no code; errors name the node.
 */
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { compile } from '../../src/compiler/compile';
import { compileMaterial, MATERIAL_CHANNELS } from '../../src/compiler/material';
import { parseGraph } from '../../src/compiler/parseGraph';
import { validateGlsl } from '../../src/node/glslang';
import { graph } from '../node/graphs';

const DIR = join(__dirname, '../../public/examples');
const MAIN =
  'void main() {\n    TgMaterial m = tg_material();\n    tg_fragColor = m.baseColor + vec4(m.normal, m.height) * 0.0 + vec4(m.roughness, m.metallic, m.occlusion, m.opacity) * 0.0 + vec4(m.emission, 0.0) * 0.0;\n}\n';

describe('compileMaterial', () => {
  const files = readdirSync(DIR).filter((f) => f.endsWith('.json'));
  it.each(files)("%s: the material validates, and shares the colour program's uniforms", (file) => {
    const parsed = parseGraph(readFileSync(join(DIR, file), 'utf8'));
    if (!parsed.ok) throw new Error(file);
    const material = compileMaterial(parsed.doc);
    expect(material.diagnostics.filter((d) => d.severity === 'error')).toEqual([]);
    const check = validateGlsl(material.source + MAIN);
    expect(check.errors, check.log).toEqual([]);
    const colour = compile(parsed.doc);
    const byName = new Map(material.uniforms.map((u) => [u.name, u]));
    for (const u of colour.uniforms) {
      expect(byName.get(u.name)?.param, `${file} ${u.name}`).toBe(u.param);
      expect(byName.get(u.name)?.value).toEqual(u.value);
    }
  });

  it('compiles each channel alone; a channel not asked for emits no bump and reads no uniform', () => {
    const doc = graph(
      [
        ['pos', 'input/position'],
        ['noise', 'noise/perlin3'],
        ['out', 'output/surface', { roughness: 0.3 }],
      ],
      ['pos.out->noise.p', 'noise.out->out.height', 'noise.out->out.color'],
    );
    for (const channel of MATERIAL_CHANNELS) {
      const result = compileMaterial(doc, { channels: [channel] });
      expect(validateGlsl(result.source + MAIN).errors, channel).toEqual([]);
      // The height at the shaded point is computed with the other channels; tg_height() only serves the bump.
      expect(result.source.includes('tg_height()'), channel).toBe(channel === 'normal');
      expect(result.source.includes('hx1'), channel).toBe(channel === 'normal');
      expect(
        result.uniforms.some((u) => u.param === 'roughness'),
        channel,
      ).toBe(channel === 'roughness');
    }
  });

  it('reports a graph without an Output node, naming the fix', () => {
    const result = compileMaterial(graph([['pos', 'input/position']], []));
    expect(result.source).toBe('');
    expect(result.diagnostics[0]?.code).toBe('missing-output');
  });
});
