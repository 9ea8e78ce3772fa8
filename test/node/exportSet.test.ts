/**
 * Texture-set export on Mesa: every preset's file names, channel packing, bit depth and
 * colour space, read back from the PNG bytes; normal conventions from a known bump.
 */
import { PNG } from 'pngjs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { PRESET_NAMES } from '../../src/export/index';
import { exportSet, type ExportedFile } from '../../src/node/exportSet';
import { closeSharedDevice } from '../../src/node/sharedDevice';
import { TexgraphError } from '../../src/node/TexgraphError';
import { graph } from './graphs';

afterAll(() => closeSharedDevice());

/** Constant channels: every packed value is known. */
const flat = graph(
  [
    ['c', 'input/color', { color: [0.2, 0.4, 0.6, 1] }],
    [
      'out',
      'output/surface',
      { roughness: 0.25, metallic: 0.75, occlusion: 0.5, opacity: 0.5, emission: [0.1, 0.2, 0.3] },
    ],
  ],
  ['c.out->out.color'],
);

/** Height rising with y (0.5 per unit) at strength 1: the normal leans to -y, n ~ (0, -0.5, 1). */
const slope = graph(
  [
    ['pos', 'input/position'],
    ['split', 'vector/split3'],
    ['h', 'math/multiply', { b: 0.5 }],
    ['out', 'output/surface', { bump_strength: 1 }],
  ],
  ['pos.out->split.v', 'split.y->h.a', 'h.out->out.height'],
);

/** PNG header facts: bit depth, colour type (0 grey, 2 RGB, 6 RGBA), chunk names. */
function pngInfo(bytes: Buffer) {
  const chunks: string[] = [];
  for (let at = 8; at < bytes.length;) {
    const len = bytes.readUInt32BE(at);
    chunks.push(bytes.toString('latin1', at + 4, at + 8));
    at += 12 + len;
  }
  return { bitDepth: bytes[24], colorType: bytes[25], chunks, width: bytes.readUInt32BE(16) };
}

/** The first pixel's samples, 0-1, of a decoded PNG. */
function firstPixel(bytes: Buffer): number[] {
  const png = PNG.sync.read(bytes, { skipRescale: true } as never);
  const info = pngInfo(bytes);
  const channels = { 0: 1, 2: 3, 6: 4 }[info.colorType as 0 | 2 | 6];
  const max = info.bitDepth === 16 ? 65535 : 255;
  // pngjs expands to RGBA; read the channels the file holds.
  const data = png.data as unknown as ArrayLike<number>;
  return [0, 1, 2, 3].slice(0, channels).map((k) => data[k] / max);
}

const byName = (files: readonly ExportedFile[], suffix: string) => {
  const f = files.find((x) => x.file.endsWith(suffix));
  if (!f) throw new Error(`no file ending ${suffix} in ${files.map((x) => x.file).join(', ')}`);
  return f;
};

describe('texture-set export', () => {
  let sets: Record<string, ExportedFile[]> = {};
  beforeAll(async () => {
    sets = Object.fromEntries(
      await Promise.all(
        PRESET_NAMES.map(async (p) => [p, await exportSet(flat, { preset: p, size: 16, name: 'rust' })]),
      ),
    );
  });

  it("names each preset's files as its engine expects", () => {
    const names = (p: string) => sets[p].map((f: ExportedFile) => f.file).sort();
    expect(names('gltf')).toEqual(
      [
        'rust_baseColor.png',
        'rust_emissive.png',
        'rust_normal.png',
        'rust_occlusionRoughnessMetallic.png',
        'rust.mtlx',
      ].sort(),
    );
    expect(names('godot4')).toEqual(
      [
        'rust_albedo.png',
        'rust_emission.png',
        'rust_height.png',
        'rust_normal.png',
        'rust_orm.png',
        'rust.mtlx',
      ].sort(),
    );
    expect(names('unity-urp')).toEqual(
      [
        'rust_BaseMap.png',
        'rust_BumpMap.png',
        'rust_EmissionMap.png',
        'rust_MetallicGlossMap.png',
        'rust_OcclusionMap.png',
        'rust_ParallaxMap.png',
        'rust.mtlx',
      ].sort(),
    );
    expect(names('unreal')).toEqual(
      ['T_Rust_BC.png', 'T_Rust_E.png', 'T_Rust_H.png', 'T_Rust_N.png', 'T_Rust_ORM.png', 'rust.mtlx'].sort(),
    );
    expect(names('blender')).toEqual(
      [
        'rust_base_color.png',
        'rust_emission.png',
        'rust_height.png',
        'rust_material.py',
        'rust_metallic.png',
        'rust_normal.png',
        'rust_roughness.png',
        'rust.mtlx',
      ].sort(),
    );
    expect(names('maps')).toEqual(
      [
        'rust_base_color.png',
        'rust_emission.png',
        'rust_height.png',
        'rust_metallic.png',
        'rust_normal.png',
        'rust_occlusion.png',
        'rust_opacity.png',
        'rust_roughness.png',
        'rust.mtlx',
      ].sort(),
    );
  });

  it('tags colour maps sRGB and leaves data maps untagged, at their bit depth and channel count', () => {
    for (const p of PRESET_NAMES) {
      for (const f of sets[p] as ExportedFile[]) {
        if (!f.file.endsWith('.png')) continue;
        const info = pngInfo(f.bytes);
        expect(info.width, f.file).toBe(16);
        const colour = f.map === 'baseColor' || f.map === 'baseColorRgb' || f.map === 'emission';
        expect(info.chunks.includes('sRGB'), `${p} ${f.file}`).toBe(colour);
        expect(info.chunks.includes('gAMA'), `${p} ${f.file}`).toBe(false);
        expect(info.bitDepth, `${p} ${f.file}`).toBe(f.map === 'height' ? 16 : 8);
        const type =
          f.map === 'baseColor' || f.map === 'metallicSmoothness'
            ? 6
            : ['orm', 'normalOpenGL', 'normalDirectX', 'emission', 'baseColorRgb'].includes(f.map as string)
              ? 2
              : 0;
        expect(info.colorType, `${p} ${f.file}`).toBe(type);
      }
    }
  });

  it('packs the channels: base colour with opacity in alpha, ORM, Unity smoothness in alpha, emission', () => {
    const close = (got: number[], want: number[]) =>
      want.forEach((w, i) =>
        expect(Math.abs(got[i] - w), `channel ${i}: ${got} vs ${want}`).toBeLessThanOrEqual(0.6 / 255),
      );
    close(firstPixel(byName(sets.gltf, '_baseColor.png').bytes), [0.2, 0.4, 0.6, 0.5]);
    close(firstPixel(byName(sets.gltf, '_occlusionRoughnessMetallic.png').bytes), [0.5, 0.25, 0.75]);
    close(firstPixel(byName(sets.gltf, '_emissive.png').bytes), [0.1, 0.2, 0.3]);
    close(firstPixel(byName(sets['unity-urp'], '_MetallicGlossMap.png').bytes), [0.75, 0.75, 0.75, 0.75]);
    close(firstPixel(byName(sets['unity-urp'], '_OcclusionMap.png').bytes), [0.5]);
    close(firstPixel(byName(sets.maps, '_roughness.png').bytes), [0.25]);
    close(firstPixel(byName(sets.maps, '_opacity.png').bytes), [0.5]);
    close(firstPixel(byName(sets.maps, '_normal.png').bytes), [0.5, 0.5, 1]);
  });

  it('writes the normal with +Y up for OpenGL presets and -Y for Unreal (DirectX)', async () => {
    const n = [0, -0.5, 1].map((v) => v / Math.hypot(0, 0.5, 1));
    const gl = firstPixel(byName(await exportSet(slope, { preset: 'gltf', size: 16, name: 's' }), '_normal.png').bytes);
    const dx = firstPixel(byName(await exportSet(slope, { preset: 'unreal', size: 16, name: 's' }), '_N.png').bytes);
    const tol = 1.5 / 255;
    expect(Math.abs(gl[0] - 0.5)).toBeLessThan(tol);
    expect(Math.abs(gl[1] - (n[1] * 0.5 + 0.5))).toBeLessThan(tol);
    expect(Math.abs(gl[2] - (n[2] * 0.5 + 0.5))).toBeLessThan(tol);
    expect(Math.abs(dx[1] - (-n[1] * 0.5 + 0.5))).toBeLessThan(tol);
  });

  it('stores height in 16 bits: a ramp keeps steps finer than 8 bits can', async () => {
    const ramp = graph(
      [
        ['pos', 'input/position'],
        ['split', 'vector/split3'],
        ['out', 'output/surface'],
      ],
      ['pos.out->split.v', 'split.x->out.height'],
    );
    const file = byName(await exportSet(ramp, { preset: 'maps', size: 512, name: 'r' }), '_height.png');
    const png = PNG.sync.read(file.bytes, { skipRescale: true } as never);
    const data = png.data as unknown as ArrayLike<number>;
    const row = Array.from({ length: 512 }, (_, x) => data[x * 4]);
    expect(new Set(row).size).toBe(512); // 512 distinct levels in one row: more than 8 bits hold
    for (let x = 0; x < 512; x++) expect(Math.abs(row[x] - ((x + 0.5) / 512) * 65535)).toBeLessThanOrEqual(2);
  });

  it('writes a Blender script that loads every map beside it with its colour space', () => {
    const script = byName(sets.blender, '_material.py').bytes.toString();
    for (const f of sets.blender as ExportedFile[])
      if (f.file.endsWith('.png')) expect(script).toContain(JSON.stringify(f.file));
    expect(script).toContain("'Non-Color'");
    expect(script).toContain('ShaderNodeNormalMap');
  });
});

describe('texture-set export errors', () => {
  it('names the code node whose GLSL the driver rejects in the height', async () => {
    const code = 'float f(vec3 p) {\n  return undefined_function(p);\n}';
    const doc = graph(
      [
        ['pos', 'input/position'],
        ['h', 'code', {}, { code }],
        ['out', 'output/surface'],
      ],
      ['pos.out->h.p', 'h.out->out.height'],
    );
    const error = (await exportSet(doc, { preset: 'maps', size: 4, name: 'x' }).catch(
      (e: unknown) => e,
    )) as TexgraphError;
    expect(error).toBeInstanceOf(TexgraphError);
    const d = error.diagnostics.find((x) => x.severity === 'error');
    expect(d?.node).toBe('h');
    expect(d?.message).toMatch(/undefined_function/);
  });
});
