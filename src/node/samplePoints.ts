/**
 * Reads a program's output at given positions: one GL point per position, on its own
 * pixel of an RGBA32F target, so each value is one fragment evaluated at exactly that
 * tg_position and read back as a 32-bit float.
 */
import type { PortType } from '../graph/types';
import type { ProgramHandle, UniformInput } from '../render/Device';
import { pointsMesh } from '../render/shapes/pointsMesh';
import type { EglDevice } from './EglDevice';

/** A sampled value: a number for float/int/bool outputs, an array for vectors. */
export type SampleValue = number | number[];

const COMPONENTS: Readonly<Record<PortType, number>> = { float: 1, int: 1, bool: 1, vec2: 2, vec3: 3, vec4: 4 };

/** Width of the sampling target; points beyond one target are drawn in further batches. */
const WIDTH = 1024;

/** Samples `program` (vertex stage: sampleVertexShader) at `points`; values typed by `outputType` (vec4 when absent). */
export function samplePoints(
  device: EglDevice,
  program: ProgramHandle,
  uniforms: Readonly<Record<string, UniformInput>>,
  points: readonly (readonly number[])[],
  outputType: PortType = 'vec4',
): SampleValue[] {
  const n = COMPONENTS[outputType];
  const out: SampleValue[] = [];
  const maxRows = Math.min(device.info.maxRenderbufferSize, 1024);
  const batch = WIDTH * maxRows;
  for (let start = 0; start < points.length; start += batch) {
    const part = points.slice(start, start + batch);
    const width = Math.min(WIDTH, part.length);
    const height = Math.ceil(part.length / width);
    const mesh = device.createMesh(pointsMesh(part));
    const target = device.createTarget(width, height, 'rgba32f', false);
    try {
      device.draw({
        program,
        mesh,
        target,
        uniforms: { ...uniforms, tg_sampleSize: { type: 'vec2', value: [width, height] } },
        clear: [0, 0, 0, 0],
      });
      const px = device.readPixels(target) as Float32Array;
      for (let i = 0; i < part.length; i++) out.push(n === 1 ? px[i * 4] : Array.from(px.subarray(i * 4, i * 4 + n)));
    } finally {
      device.deleteTarget(target);
      device.deleteMesh(mesh);
    }
  }
  return out;
}
