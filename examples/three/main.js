// texgraph textures on three.js meshes, two ways, sharing three's WebGL2 context.
import * as THREE from 'three';
import { createRenderer, glslFunction, parseGraph } from 'texgraph';
import fireJson from '../../public/examples/fire.json';
import marbleJson from '../../public/examples/marble.json';

function graph(json, name) {
  const parsed = parseGraph(json);
  if (!parsed.ok) throw new Error(`${name}: ${parsed.diagnostics.map((d) => d.message).join('; ')}`);
  return parsed.doc;
}

const canvas = document.getElementById('scene');
const three = new THREE.WebGLRenderer({ canvas, antialias: true });
three.setPixelRatio(Math.min(devicePixelRatio, 2));
const scene = new THREE.Scene();
scene.background = new THREE.Color(0x15171c);
const camera = new THREE.PerspectiveCamera(40, 1, 0.1, 100);
camera.position.set(0, 0.6, 5.2);
camera.lookAt(0, 0, 0);
scene.add(new THREE.HemisphereLight(0xffffff, 0x303040, 1.2));
const sun = new THREE.DirectionalLight(0xffffff, 2.2);
sun.position.set(3, 4, 5);
scene.add(sun);

// ?size=N sets the texture's size (the default suits a GPU; software renderers want less).
const query = new URLSearchParams(location.search);
const size = Number(query.get('size')) || 512;
// ?time=T holds the scene at time T (paused), so a screenshot or a test sees the same frame every run.
const fixedTime = query.has('time') ? Number(query.get('time')) : null;

// 1. A texture: texgraph draws the Fire graph into a WebGLTexture in three's own context
//    (saving and restoring the GL state three relies on), and three samples it as a map.
const texgraph = createRenderer(three.getContext(), { graph: graph(fireJson, 'fire.json') });
const fireTexture = new THREE.ExternalTexture(texgraph.renderToTexture({ width: size, height: size }));
fireTexture.colorSpace = THREE.SRGBColorSpace;
const fireMesh = new THREE.Mesh(
  new THREE.TorusKnotGeometry(0.62, 0.22, 256, 32),
  new THREE.MeshStandardMaterial({ map: fireTexture, roughness: 0.55 }),
);
fireMesh.position.x = -1.25;
scene.add(fireMesh);

// 2. A GLSL function: the Marble graph as vec4 texgraph_marble(p, n, uv), linked into a
//    ShaderMaterial; its uniforms object is live, so setParameter and setTime need no recompile.
const made = glslFunction(graph(marbleJson, 'marble.json'), { name: 'marble' });
if (!made.ok) throw new Error(made.diagnostics.map((d) => d.message).join('; '));
const marble = made.fn;
const marbleMaterial = new THREE.ShaderMaterial({
  uniforms: marble.uniforms,
  vertexShader: /* glsl */ `
    varying vec3 vPosition;
    varying vec3 vNormal;
    varying vec2 vUv;
    void main() {
      vPosition = position;
      vNormal = normal;
      vUv = uv;
      gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
    }`,
  fragmentShader: /* glsl */ `
    varying vec3 vPosition;
    varying vec3 vNormal;
    varying vec2 vUv;
    ${marble.source}
    void main() {
      vec4 color = texgraph_marble(vPosition * 0.8, normalize(vNormal), vUv);
      // A little light from the camera side, so the solid reads as a solid.
      float light = 0.55 + 0.45 * max(dot(normalize(vNormal), normalize(vec3(0.4, 0.6, 1.0))), 0.0);
      gl_FragColor = vec4(color.rgb * light, 1.0);
    }`,
});
const marbleMesh = new THREE.Mesh(new THREE.SphereGeometry(0.9, 96, 64), marbleMaterial);
marbleMesh.position.x = 1.25;
scene.add(marbleMesh);

document.getElementById('strength').addEventListener('input', (e) => {
  const result = marble.setParameter('strength', 'b', Number(e.target.value));
  if (!result.ok) console.error(result.message);
});
const play = document.getElementById('play');
if (fixedTime !== null) play.checked = false;

function resize() {
  const { clientWidth: w, clientHeight: h } = canvas;
  if (
    canvas.width !== Math.floor(w * three.getPixelRatio()) ||
    canvas.height !== Math.floor(h * three.getPixelRatio())
  ) {
    three.setSize(w, h, false);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  }
}

let time = fixedTime ?? 0;
let last = performance.now();
three.setAnimationLoop((now) => {
  const dt = (now - last) / 1000;
  last = now;
  if (play.checked) time += dt;
  resize();
  // Redraw the fire into the same texture for this frame's time.
  texgraph.setTime(time);
  texgraph.renderToTexture({ width: size, height: size });
  marble.setTime(time);
  // Turned by time, not by frame, so a paused scene is the same picture at any frame rate.
  fireMesh.rotation.y = time * 0.3;
  marbleMesh.rotation.y = -time * 0.2;
  three.render(scene, camera);
  // What the last drawn frame showed: a test waits for the frame it asked for.
  const drawn = window.texgraphDrawn;
  window.texgraphDrawn = {
    frames: (drawn?.frames ?? 0) + 1,
    time,
    strength: Number(document.getElementById('strength').value),
  };
});
