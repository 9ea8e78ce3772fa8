/**
 * The material program and its PBR shading on Mesa: the base-colour channel equals the
 * colour render, solids with material inputs are shaded with GGX (a smooth metal's
 * highlight is sharper and brighter than a rough one's), colour-only graphs keep the old look.
 */
import { afterAll, describe, expect, it } from 'vitest';
import { render } from '../../src/node/render';
import { materialProgram, renderFloats } from '../../src/node/renderMaterial';
import { closeSharedDevice } from '../../src/node/sharedDevice';
import { materialShadingMain, materialViewUniforms } from '../../src/render/materialShading';
import { graph } from './graphs';

afterAll(() => closeSharedDevice());

/** A marbled colour (perlin through a ramp) with the given Output parameters. */
const material = (params: Record<string, number>) =>
  graph(
    [
      ['pos', 'input/position'],
      ['scale', 'coord/scale', { uniform_factor: 6 }],
      ['noise', 'noise/perlin3'],
      ['ramp', 'color/ramp'],
      ['out', 'output/surface', params],
    ],
    ['pos.out->scale.p', 'scale.out->noise.p', 'noise.out->ramp.t', 'ramp.out->out.color'],
  );

const luminance = (d: Uint8Array, i: number) => 0.2126 * d[i] + 0.7152 * d[i + 1] + 0.0722 * d[i + 2];

describe('material shading', () => {
  it('shows in its base-colour view the same pixels as the colour render of the plane', async () => {
    const doc = material({ roughness: 0.4 });
    const colour = await render(doc, { width: 64, height: 64 });
    const view = { shape: 'slice' as const, time: 0 };
    const program = materialProgram(doc, view, ['baseColor', 'opacity'], materialShadingMain());
    const floats = renderFloats(
      { program: program.program, uniforms: { ...program.uniforms, ...materialViewUniforms('baseColor', false) } },
      view,
      64,
      64,
    );
    let worst = 0;
    for (let i = 0; i < floats.length; i++)
      worst = Math.max(worst, Math.abs(Math.round(Math.min(1, Math.max(0, floats[i])) * 255) - colour.data[i]));
    expect(worst).toBeLessThanOrEqual(1);
  });

  it('shades a solid with PBR once the graph sets a material input (colour-only graphs keep their goldens)', async () => {
    const plain = await render(material({}), { width: 64, height: 64, shape: 'sphere' });
    const shaded = await render(material({ roughness: 0.2 }), { width: 64, height: 64, shape: 'sphere' });
    let differ = 0;
    for (let i = 0; i < plain.data.length; i += 4) if (Math.abs(plain.data[i] - shaded.data[i]) > 8) differ++;
    expect(differ).toBeGreaterThan(500);
  });

  it('gives a smooth metal a brighter, smaller highlight than a rough one', async () => {
    const stats = async (roughness: number) => {
      const img = await render(material({ roughness, metallic: 1 }), { width: 96, height: 96, shape: 'sphere' });
      const lum: number[] = [];
      for (let i = 0; i < img.data.length; i += 4) if (img.data[i + 3] !== 0) lum.push(luminance(img.data, i));
      const peak = Math.max(...lum);
      // The highlight: pixels within 85% of the peak above the median.
      const median = [...lum].sort((a, b) => a - b)[lum.length >> 1];
      const area = lum.filter((l) => l - median > 0.85 * (peak - median)).length;
      return { peak, area };
    };
    const smooth = await stats(0.15);
    const rough = await stats(0.9);
    expect(smooth.peak).toBeGreaterThan(rough.peak + 30);
    expect(smooth.area).toBeLessThan(rough.area);
  });
});
