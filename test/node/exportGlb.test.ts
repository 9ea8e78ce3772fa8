/**
 * The exported GLB passes the Khronos glTF validator with no errors and no warnings, for
 * opaque, translucent, emissive and tileable materials, and embeds the set's maps.
 */
import { afterAll, describe, expect, it } from 'vitest';
// @ts-expect-error gltf-validator ships no type declarations
import { validateBytes } from 'gltf-validator';
import { exportSet } from '../../src/node/exportSet';
import { closeSharedDevice } from '../../src/node/sharedDevice';
import { graph } from './graphs';

afterAll(() => closeSharedDevice());

interface Report {
  readonly issues: {
    readonly numErrors: number;
    readonly numWarnings: number;
    readonly messages: readonly { readonly code: string; readonly message: string; readonly severity: number }[];
  };
  readonly info: {
    readonly materialCount: number;
    readonly hasTextures: boolean;
    readonly resources: readonly {
      readonly pointer: string;
      readonly mimeType?: string;
      readonly image?: { readonly width: number };
    }[];
  };
}

const bumpy = (params: Record<string, number | number[]>) =>
  graph(
    [
      ['pos', 'input/position'],
      ['scale', 'coord/scale', { uniform_factor: 4 }],
      ['noise', 'noise/perlin3'],
      ['ramp', 'color/ramp'],
      ['out', 'output/surface', params],
    ],
    [
      'pos.out->scale.p',
      'scale.out->noise.p',
      'noise.out->ramp.t',
      'ramp.out->out.color',
      'noise.out->out.height',
      'noise.out->out.roughness',
    ],
  );

async function glbOf(doc: ReturnType<typeof bumpy>, tileable = false) {
  const files = await exportSet(doc, { preset: 'gltf', size: 32, name: 'm', glb: true, tileable });
  const glb = files.find((f) => f.file === 'm.glb');
  if (!glb) throw new Error('no GLB written');
  return (await validateBytes(new Uint8Array(glb.bytes), { writeTimestamp: false })) as Report;
}

describe('GLB export', () => {
  it.each([
    ['an opaque material', {}, false],
    ['a translucent, emissive metal', { opacity: 0.5, metallic: 1, emission: [0.5, 0.2, 0] }, false],
    ['a tileable material', { metallic: 0.5 }, true],
  ] as const)('%s validates with 0 errors and 0 warnings', async (_name, params, tileable) => {
    const report = await glbOf(bumpy(params as Record<string, number | number[]>), tileable);
    expect(report.issues.messages.filter((m) => m.severity <= 1)).toEqual([]);
    expect(report.issues.numErrors).toBe(0);
    expect(report.issues.numWarnings).toBe(0);
    expect(report.info.materialCount).toBe(1);
    const images = report.info.resources.filter((r) => r.mimeType === 'image/png');
    expect(images.length).toBe('emission' in params ? 4 : 3);
    for (const image of images) expect(image.image?.width).toBe(32);
  });
});
