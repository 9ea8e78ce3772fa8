/**
 * Texture-set export in the browser: the export module's set (src/export/textureSet.ts, the
 * same presets, packing and files as `texgraph export`) with each map rendered as floats on
 * the page's WebGL2 device, PNGs deflated by fflate, and the files in one .zip (stored: the
 * PNGs are compressed already).
 */
import { zipSync, zlibSync, type Zippable } from 'fflate';
import { compileMaterial } from '../compiler/material';
import { encodeMapPng, mapChannels, mapMain, renderFloats, textureSet, type SetFile } from '../export/index';
import type { TextureSetOptions } from '../export/textureSet';
import type { GraphDocument } from '../graph/types';
import type { SurfaceView } from '../render/surfaceView';
import { uniformInputs } from '../render/uniformInputs';
import { sliceVertexShader } from '../render/vertexShaders';
import type { WebGL2Device } from '../render/webgl2/WebGL2Device';

const VIEW: SurfaceView = { shape: 'slice', time: 0 };

/** The set's files, or an error message saying why not. */
export async function exportTextureSet(
  device: WebGL2Device,
  doc: GraphDocument,
  options: TextureSetOptions,
): Promise<SetFile[] | string> {
  if (!device.floatTargets) return 'this browser cannot render float images (EXT_color_buffer_float), which maps need';
  if (options.size > device.info.maxRenderbufferSize)
    return `${options.size}x${options.size} is larger than this GPU allows (${device.info.maxRenderbufferSize}); choose a smaller size`;
  try {
    return await textureSet(doc, options, {
      async renderMap(spec, size, tileable) {
        const material = compileMaterial(doc, { channels: mapChannels(spec), planar: true });
        const error = material.diagnostics.find((d) => d.severity === 'error');
        if (!material.source || error)
          throw new Error(
            `the graph does not compile: ${error?.message ?? 'no output'}; fix the errors shown on the nodes first`,
          );
        const made = device.createProgram(sliceVertexShader(), material.source + mapMain(spec));
        if (!made.ok) throw new Error(`the GPU refused the ${spec.id} map's shader: ${made.error.log.split('\n')[0]}`);
        try {
          const program = { program: made.program, uniforms: uniformInputs(material.uniforms) };
          return renderFloats(device, program, VIEW, size, size, { tileable });
        } finally {
          device.deleteProgram(made.program);
          // let the page paint between maps
          await new Promise((r) => setTimeout(r, 0));
        }
      },
      encodePng: (image) => encodeMapPng(image, (raw) => zlibSync(raw, { level: 6 })),
    });
  } catch (e) {
    return (e as Error).message;
  }
}

/** The files in one .zip. */
export function zipFiles(files: readonly SetFile[]): Uint8Array {
  const entries: Zippable = {};
  for (const f of files)
    entries[f.file] = [f.bytes, { level: f.file.endsWith('.png') || f.file.endsWith('.glb') ? 0 : 6 }];
  return zipSync(entries);
}
