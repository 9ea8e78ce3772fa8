/**
 * Texture-set export in the browser: the export module's set (src/export/textureSet.ts, the
 * same presets, packing and files as `texgraph export`) with all maps rendered in one draw per
 * tile on the page's WebGL2 device (src/export/renderSet.ts), PNGs deflated by fflate, and the files in one .zip (stored: the
 * PNGs are compressed already).
 */
import { zipSync, zlibSync, type Zippable } from 'fflate';
import { compileMaterial, heightReadsUv } from '../compiler/material';
import { encodeMapPng, renderSetMaps, sliceGeometry, textureSet, type SetFile } from '../export/index';
import type { TextureSetOptions } from '../export/textureSet';
import type { GraphDocument } from '../graph/types';
import type { ProgramHandle } from '../render/Device';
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
      async renderMaps(maps, size, tileable) {
        const made: ProgramHandle[] = [];
        try {
          return await renderSetMaps(
            device,
            (channels, main, bumpByCaller) => {
              const material = compileMaterial(doc, { channels, planar: true, bumpByCaller });
              const error = material.diagnostics.find((d) => d.severity === 'error');
              if (!material.source || error)
                throw new Error(
                  `the graph does not compile: ${error?.message ?? 'no output'}; fix the errors shown on the nodes first`,
                );
              const linked = device.createProgram(sliceVertexShader(), material.source + main);
              if (!linked.ok)
                throw new Error(`the GPU refused the texture set's shader: ${linked.error.log.split('\n')[0]}`);
              made.push(linked.program);
              return { program: linked.program, uniforms: uniformInputs(material.uniforms) };
            },
            sliceGeometry(VIEW, size, size, tileable, !heightReadsUv(doc)),
            maps,
            size,
          );
        } finally {
          for (const p of made) device.deleteProgram(p);
          // let the page paint before the PNGs are encoded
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
