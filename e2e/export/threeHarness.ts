/**
 * A page that renders a texture set two ways: three.js (GLTFLoader on an exported GLB, an
 * orthographic camera fitted to the plane) and texgraph's own 2D view of the graph on the
 * WebGL2 device (the material program with its channel-view main). Both return RGBA8 rows
 * top to bottom, and both are drawn into the page's canvases so a screenshot shows them.
 */
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { compileMaterial } from '../../src/compiler/material';
import type { GraphDocument } from '../../src/graph/types';
import { materialShadingMain, materialViewUniforms } from '../../src/render/materialShading';
import { sliceMesh } from '../../src/render/shapes/sliceMesh';
import { viewUniforms } from '../../src/render/surfaceView';
import { uniformInputs } from '../../src/render/uniformInputs';
import { sliceVertexShader } from '../../src/render/vertexShaders';
import { WebGL2Device } from '../../src/render/webgl2/WebGL2Device';

/** How three.js shows the loaded plane. */
export interface ThreeView {
  /** 'unlit': MeshBasicMaterial with the loaded base-colour map; 'lit': the loaded material under one light. */
  readonly mode: 'unlit' | 'lit';
  /** Direction towards the light (lit only). */
  readonly light?: readonly [number, number, number];
  /** A normal map PNG (base64) to use instead of the GLB's (e.g. a DirectX one), and its normalScale.y. */
  readonly normalMap?: string;
  readonly normalScaleY?: number;
}

const bytes = (base64: string) => Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));

function show(id: string, pixels: Uint8Array, size: number): void {
  const canvas = document.getElementById(id) as HTMLCanvasElement;
  canvas.width = canvas.height = size;
  canvas.getContext('2d')!.putImageData(new ImageData(new Uint8ClampedArray(pixels), size, size), 0, 0);
}

function topDown(pixels: Uint8Array, size: number): Uint8Array {
  const out = new Uint8Array(pixels.length);
  const row = size * 4;
  for (let y = 0; y < size; y++) out.set(pixels.subarray((size - 1 - y) * row, (size - y) * row), y * row);
  return out;
}

const harness = {
  /** Loads `glb` (base64) with GLTFLoader and renders it at size x size; also what three.js made of the maps. */
  async three(glb: string, size: number, view: ThreeView) {
    const gltf = await new GLTFLoader().parseAsync(bytes(glb).buffer, '');
    const mesh = gltf.scene.getObjectByProperty('type', 'Mesh') as THREE.Mesh;
    const loaded = mesh.material as THREE.MeshStandardMaterial;
    const info = {
      baseColorSpace: loaded.map?.colorSpace,
      normalColorSpace: loaded.normalMap?.colorSpace,
      ormColorSpace: loaded.roughnessMap?.colorSpace,
      tangents: mesh.geometry.attributes.tangent !== undefined,
      normalScale: loaded.normalScale.toArray(),
    };
    if (view.mode === 'unlit') {
      mesh.material = new THREE.MeshBasicMaterial({ map: loaded.map });
    } else if (view.normalMap) {
      const blob = new Blob([bytes(view.normalMap)], { type: 'image/png' });
      const image = await createImageBitmap(blob, { colorSpaceConversion: 'none', premultiplyAlpha: 'none' });
      const texture = new THREE.Texture(image);
      texture.flipY = false; // glTF's convention, as GLTFLoader sets it: v = 0 is the image's top row
      texture.colorSpace = THREE.NoColorSpace;
      texture.needsUpdate = true;
      loaded.normalMap = texture;
    }
    if (view.normalScaleY !== undefined) loaded.normalScale.y = view.normalScaleY;
    const scene = new THREE.Scene();
    scene.add(gltf.scene);
    if (view.mode === 'lit') {
      const light = new THREE.DirectionalLight(0xffffff, 3);
      light.position.set(...(view.light ?? [0, 0, 1]));
      scene.add(light);
    }
    const canvas = document.getElementById('three') as HTMLCanvasElement;
    const renderer = new THREE.WebGLRenderer({ canvas, preserveDrawingBuffer: true, antialias: false });
    renderer.setPixelRatio(1);
    renderer.setSize(size, size, false);
    renderer.setClearColor(0x000000, 1);
    const camera = new THREE.OrthographicCamera(-0.5, 0.5, 0.5, -0.5, 0.1, 10);
    camera.position.set(0, 0, 2);
    renderer.render(scene, camera);
    const gl = renderer.getContext();
    const pixels = new Uint8Array(size * size * 4);
    gl.readPixels(0, 0, size, size, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
    renderer.dispose();
    return { pixels: Array.from(topDown(pixels, size)), info };
  },

  /** texgraph's 2D view of `doc` at size x size: one material channel, or the shading lit from `light`. */
  texgraph(doc: GraphDocument, size: number, channel: 'baseColor' | 'shaded', light?: readonly number[]) {
    const device = new WebGL2Device(new OffscreenCanvas(1, 1));
    try {
      const material = compileMaterial(doc);
      if (!material.source) throw new Error(material.diagnostics.map((d) => d.message).join('; '));
      const made = device.createProgram(sliceVertexShader(), material.source + materialShadingMain());
      if (!made.ok) throw new Error(made.error.log);
      const target = device.createTarget(size, size, 'rgba8');
      const shading = materialViewUniforms(channel, false);
      if (light) {
        const l = Math.hypot(...light);
        shading.tg_lightDirection = { type: 'vec3', value: light.map((c) => c / l) };
      }
      device.draw({
        program: made.program,
        mesh: device.createMesh(sliceMesh()),
        target,
        uniforms: {
          ...uniformInputs(material.uniforms),
          ...viewUniforms({ shape: 'slice', time: 0 }, size, size),
          ...shading,
        },
        clear: [0, 0, 0, 1],
      });
      const pixels = topDown(device.readPixels(target) as Uint8Array, size);
      show('texgraph', pixels, size);
      return Array.from(pixels);
    } finally {
      device.dispose();
    }
  },
};

declare global {
  interface Window {
    threeHarness: typeof harness;
  }
}
window.threeHarness = harness;
