/**
 * The files of a fresh project that uses the packed texgraph: a Node script, a
 * TypeScript file for the published types, and a Vite page for the browser API. The
 * project installs three (texgraph's optional peer) to use `texgraph/three`.
 */

/** Files by path, for a project whose node_modules will hold the installed tarball. */
export function consumerFiles(options: {
  readonly marble: string;
  readonly typeRoots: string;
}): Record<string, string> {
  return {
    'package.json': `${JSON.stringify({ name: 'texgraph-consumer', private: true, type: 'module' }, null, 2)}\n`,
    'marble.json': options.marble,
    'node-check.mjs': `import { readFileSync } from 'node:fs';
import { parseGraph, compile, render, sample, closeSharedDevice } from 'texgraph/node';
// The browser API imports in Node too (server-side rendering, build scripts): glslFunction
// runs the GLSL parser, whose package Node must resolve without a deprecation warning.
import { glslFunction, parseGraph as parseInBrowserApi } from 'texgraph';
// The three.js helper: a material from textures, with each map's colour space.
import { Texture } from 'three';
import { textureSetFiles, textureSetMaterial } from 'texgraph/three';

const parsed = parseGraph(readFileSync('marble.json', 'utf8'));
if (!parsed.ok) throw new Error(parsed.diagnostics.map((d) => d.message).join('; '));
const compiled = compile(parsed.doc);
const image = await render(parsed.doc, { width: 32, height: 32 });
const values = await sample(parsed.doc, [[0, 0, 0], [0.5, 0.25, 0.1], [-3, 2, 7]]);
const glsl = glslFunction(parseInBrowserApi(readFileSync('marble.json', 'utf8')).doc, { name: 'marble' });
closeSharedDevice();
const unreal = textureSetFiles('unreal', 'rusted-metal');
const material = textureSetMaterial(
  { baseColor: new Texture(), orm: new Texture(), normal: new Texture() },
  { directX: unreal.directX },
);
process.stdout.write(JSON.stringify({
  three: {
    files: unreal.files,
    type: material.type,
    map: material.map.colorSpace,
    normal: material.normalMap.colorSpace,
    roughness: material.roughnessMap.colorSpace,
    sameOrm: material.roughnessMap === material.metalnessMap && material.aoMap === material.metalnessMap,
    normalScale: material.normalScale.toArray(),
  },
  glslFunction: glsl.ok && glsl.fn.source.includes('vec4 texgraph_marble(vec3 p)'),
  ok: compiled.source.startsWith('#version 300 es'),
  errors: compiled.diagnostics.filter((d) => d.severity === 'error').length,
  uniforms: compiled.uniforms.length,
  width: image.width,
  height: image.height,
  data: Buffer.from(image.data).toString('base64'),
  values,
}));
`,
    'tsconfig.json': `${JSON.stringify(
      {
        compilerOptions: {
          target: 'ES2022',
          module: 'NodeNext',
          moduleResolution: 'NodeNext',
          lib: ['ES2022', 'DOM'],
          types: ['node'],
          typeRoots: [options.typeRoots],
          strict: true,
          noEmit: true,
          skipLibCheck: false,
        },
        include: ['src'],
      },
      null,
      2,
    )}\n`,
    'src/uses.ts': `import { compile, createRenderer, glslFunction, parseGraph, type GraphDocument, type Renderer } from 'texgraph';
import { render, sample, type Image } from 'texgraph/node';
import { loadTextureSet, textureSetFiles, textureSetMaterial, type TextureSetTextures } from 'texgraph/three';
import type { MeshStandardMaterial } from 'three';

export async function three(textures: TextureSetTextures): Promise<MeshStandardMaterial[]> {
  const file: string | undefined = textureSetFiles('gltf', 'marble').files.baseColor;
  const loaded = await loadTextureSet('/sets/', file ? 'marble' : 'none', { preset: 'godot4', tileable: true });
  return [textureSetMaterial(textures, { directX: true }), loaded];
}

export function browser(canvas: HTMLCanvasElement, json: string): Renderer | null {
  const parsed = parseGraph(json);
  if (!parsed.ok) return null;
  const doc: GraphDocument = parsed.doc;
  const renderer = createRenderer(canvas, { graph: doc });
  renderer.setTime(1);
  const texture: WebGLTexture | null = renderer.renderToTexture({ width: 64, height: 64 });
  const fn = glslFunction(doc, { name: 'marble' });
  if (fn.ok) fn.fn.setParameter('noise', 'scale', 2);
  return texture ? renderer : null;
}

export async function node(doc: GraphDocument): Promise<number> {
  const image: Image = await render(doc, { width: 8, height: 8 });
  const values = await sample(doc, [[0, 0, 0]]);
  return image.data.length + values.length + compile(doc).uniforms.length;
}
`,
    'index.html': `<!doctype html>
<html>
  <head><meta charset="utf-8" /><link rel="icon" href="data:," /><title>texgraph from node_modules</title></head>
  <body>
    <canvas id="texture" width="32" height="32"></canvas>
    <div id="editor" style="width: 640px; height: 400px"></div>
    <script type="module" src="./main.js"></script>
  </body>
</html>
`,
    'main.js': `import { createEditor, createRenderer, parseGraph } from 'texgraph';
import marble from './marble.json';

const parsed = parseGraph(marble);
const canvas = document.getElementById('texture');
const renderer = createRenderer(canvas, { graph: parsed.doc });
renderer.render();
const gl = renderer.gl;
const pixels = new Uint8Array(32 * 32 * 4);
gl.readPixels(0, 0, 32, 32, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
window.result = { ok: parsed.ok && renderer.diagnostics.every((d) => d.severity !== 'error'), pixels: Array.from(pixels) };

// The whole editor in a div: it opens the graph and compiles it.
const editor = createEditor(document.getElementById('editor'), { graph: parsed.doc });
window.editor = editor;
editor.on('compile', (result) => {
  window.compiled = result.source.startsWith('#version 300 es');
  window.done = true;
});
`,
  };
}
