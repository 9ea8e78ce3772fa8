/**
 * MikkTSpace in any JavaScript engine from the `mikktspace` package's WebAssembly. The
 * package's ES module imports the .wasm as a module (the ESM integration proposal), which
 * neither browsers nor Vite load without a plugin; its CommonJS entry reads the file with
 * Node's fs. So this is its wasm-bindgen glue for the one function, over a module the
 * caller instantiates: in Vite, `import init from 'mikktspace/dist/module/mikktspace_module_bg.wasm?init'`,
 * then `mikkTSpace((imports) => init(imports))`.
 */
import type { TangentGenerator } from './bakeMesh';

interface MikkExports {
  readonly memory: WebAssembly.Memory;
  generateTangents(ret: number, p: number, pn: number, n: number, nn: number, t: number, tn: number): void;
  __wbindgen_add_to_stack_pointer(delta: number): number;
  __wbindgen_malloc(bytes: number): number;
  __wbindgen_free(pointer: number, bytes: number): void;
}

/** The tangent generator over the instance `instantiate` makes from the imports it is given. */
export async function mikkTSpace(
  instantiate: (imports: WebAssembly.Imports) => Promise<WebAssembly.Instance>,
): Promise<TangentGenerator> {
  let wasm: MikkExports | null = null;
  const text = (pointer: number, length: number) =>
    new TextDecoder().decode(new Uint8Array(wasm!.memory.buffer, pointer, length));
  // wasm-bindgen's heap of JS values the module refers to by index: here only error messages.
  const values: unknown[] = [];
  const glue = {
    __wbindgen_string_new: (pointer: number, length: number) => values.push(text(pointer, length)) - 1,
    __wbindgen_rethrow: (index: number) => {
      throw new Error(`MikkTSpace: ${String(values[index])}`);
    },
  };
  // The bundler build names the import module after its glue file, the Node build a placeholder.
  const instance = await instantiate({ './mikktspace_module_bg.js': glue, __wbindgen_placeholder__: glue });
  wasm = instance.exports as unknown as MikkExports;
  const exports = wasm;
  const pass = (values: Float32Array) => {
    const pointer = exports.__wbindgen_malloc(values.length * 4);
    new Float32Array(exports.memory.buffer, pointer, values.length).set(values);
    return pointer;
  };
  return (positions, normals, uvs) => {
    const ret = exports.__wbindgen_add_to_stack_pointer(-16);
    try {
      const p = pass(positions);
      const n = pass(normals);
      const t = pass(uvs);
      exports.generateTangents(ret, p, positions.length, n, normals.length, t, uvs.length);
      const [pointer, length] = new Int32Array(exports.memory.buffer, ret, 2);
      const tangents = new Float32Array(exports.memory.buffer, pointer, length).slice();
      exports.__wbindgen_free(pointer, length * 4);
      return tangents;
    } finally {
      exports.__wbindgen_add_to_stack_pointer(16);
    }
  };
}
