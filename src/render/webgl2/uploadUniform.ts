/** Setting one uniform of the current program on a caller's WebGL2 context. */
import type { UniformType } from '../../compiler/types';

/** A uniform value as texgraph computes it: a number or boolean, or a flat array of numbers. */
export type UniformData = number | boolean | readonly number[];

/** Kinds beyond the compiler's parameter types that the renderer's own vertex stage uses. */
export type UploadKind = UniformType | 'mat3' | 'mat4';

/** Uploads `value` to `location` of the program currently in use. */
export function uploadUniform(
  gl: WebGL2RenderingContext,
  location: WebGLUniformLocation,
  type: UploadKind,
  value: UniformData | Float32Array,
): void {
  switch (type) {
    case 'float':
      gl.uniform1f(location, Number(value));
      return;
    case 'int':
      gl.uniform1i(location, Math.trunc(Number(value)));
      return;
    case 'bool':
      gl.uniform1i(location, value === true || (typeof value === 'number' && value !== 0) ? 1 : 0);
      return;
    case 'vec2':
      gl.uniform2fv(location, floats(value));
      return;
    case 'vec3':
      gl.uniform3fv(location, floats(value));
      return;
    case 'vec4':
    case 'vec4[16]':
      gl.uniform4fv(location, floats(value));
      return;
    case 'float[16]':
      gl.uniform1fv(location, floats(value));
      return;
    case 'mat3':
      gl.uniformMatrix3fv(location, false, floats(value));
      return;
    case 'mat4':
      gl.uniformMatrix4fv(location, false, floats(value));
      return;
  }
}

function floats(value: UniformData | Float32Array): Float32Array {
  if (value instanceof Float32Array) return value;
  if (typeof value === 'number') return new Float32Array([value]);
  if (typeof value === 'boolean') return new Float32Array([value ? 1 : 0]);
  return new Float32Array(value);
}
