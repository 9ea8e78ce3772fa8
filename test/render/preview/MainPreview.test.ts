/**
 * MainPreview on a recording Device (no GPU): what it compiles, links and draws after each
 * change: structure compiles, parameters only update uniforms, a failed compile keeps the
 * last good picture, shapes and material channels switch with the least GL work.
 */
import { describe, expect, it } from 'vitest';
import type { Edge, GraphDocument } from '../../../src/graph/types';
import { MATERIAL_VIEWS } from '../../../src/render/materialShading';
import { MainPreview } from '../../../src/render/preview/MainPreview';
import { FakeCompiler } from './FakeCompiler';
import { FakeDevice } from './FakeDevice';
import { node } from './graphParts';

const edge = (from: string, to: string, port: string): Edge => ({
  id: `${from}-${to}-${port}`,
  from: { node: from, port: 'out' },
  to: { node: to, port },
});

// noise -> out.color
const colourDoc: GraphDocument = {
  format: 'texgraph/1',
  nodes: [node('noise', 'noise/perlin3', { scale: 2 }), node('out', 'output/surface')],
  edges: [edge('noise', 'out', 'color')],
  groups: {},
};
// noise -> out.color and out.roughness: a material
const materialDoc: GraphDocument = { ...colourDoc, edges: [...colourDoc.edges, edge('noise', 'out', 'roughness')] };

const withParam = (doc: GraphDocument, id: string, param: string, value: number): GraphDocument => ({
  ...doc,
  nodes: doc.nodes.map((n) => (n.id === id ? { ...n, params: { ...n.params, [param]: value } } : n)),
});

function setUp() {
  const device = new FakeDevice();
  const frames: (() => void)[] = [];
  const canvas = { width: 32, height: 32, clientWidth: 0, clientHeight: 0, getContext: () => null };
  const main = new MainPreview(canvas as unknown as HTMLCanvasElement, device, {
    compiler: new FakeCompiler(),
    schedule: (cb) => frames.push(cb),
  });
  /** Runs queued frames until none is queued. */
  const run = () => {
    for (let i = 0; i < 50 && frames.length > 0; i++) frames.shift()!();
  };
  const lastDraw = () => device.drawsLog[device.drawsLog.length - 1];
  const fragmentOfLastDraw = () => device.live.get(lastDraw().program.id)?.fs ?? '';
  return { device, main, run, lastDraw, fragmentOfLastDraw };
}

describe('MainPreview', () => {
  it('links one program for a new structure and draws the graph with it', () => {
    const { device, main, run, lastDraw, fragmentOfLastDraw } = setUp();
    main.setDocument(colourDoc);
    run();
    expect(device.links).toBe(1);
    expect(main.framesDrawn).toBeGreaterThan(0);
    expect(fragmentOfLastDraw()).toContain('// noise noise/perlin3');
    expect(lastDraw().uniforms.u_noise_scale.value).toBe(2);
    // A new node upstream is a new structure: one more link.
    main.setDocument({
      ...colourDoc,
      nodes: [...colourDoc.nodes, node('warp', 'math/add', { b: 1 })],
      edges: [edge('warp', 'noise', 'position'), ...colourDoc.edges],
    });
    run();
    expect(device.links).toBe(2);
    expect(fragmentOfLastDraw()).toContain('// warp math/add');
  });

  it('updates uniforms only on a parameter edit: no compile, no link, the new value drawn', () => {
    const { device, main, run, lastDraw } = setUp();
    main.setDocument(colourDoc);
    run();
    const before = device.stats;
    const draws = device.drawCount;
    main.setDocument(withParam(colourDoc, 'noise', 'scale', 7));
    run();
    expect(device.stats.programLinks - before.programLinks).toBe(0);
    expect(device.stats.shaderCompiles - before.shaderCompiles).toBe(0);
    expect(device.drawCount).toBeGreaterThan(draws);
    expect(lastDraw().uniforms.u_noise_scale.value).toBe(7);
  });

  it('keeps drawing the last good program when a compile fails, and says why', () => {
    const { main, run, lastDraw } = setUp();
    main.setDocument(colourDoc);
    run();
    const good = lastDraw().program.id;
    // A code node whose GLSL the (fake) driver rejects.
    const broken: GraphDocument = {
      ...colourDoc,
      nodes: [...colourDoc.nodes, node('bad', 'code', {}, '#error broken')],
      edges: [edge('bad', 'noise', 'position'), ...colourDoc.edges],
    };
    main.setDocument(broken);
    run();
    expect(main.lastError.length).toBe(1);
    expect(main.lastError[0].message).toContain('syntax error');
    // Redraws (a camera move) still show the good program.
    main.setCamera({ ...main.camera, yaw: 1 });
    run();
    expect(lastDraw().program.id).toBe(good);
    // Back to a good graph: the error goes.
    main.setDocument(withParam(colourDoc, 'noise', 'scale', 3));
    run();
    expect(main.lastError).toEqual([]);
  });

  it('keeps the last good program when the compiler gives no source', () => {
    const { main, run, lastDraw } = setUp();
    main.setDocument(colourDoc);
    run();
    const good = lastDraw().program.id;
    // No node "out": the (fake) compiler reports an error and no source.
    main.setDocument({ ...colourDoc, nodes: [colourDoc.nodes[0]], edges: [] });
    run();
    expect(main.lastError[0].code).toBe('unknown-node');
    main.setCamera({ ...main.camera, yaw: 2 });
    run();
    expect(lastDraw().program.id).toBe(good);
  });

  it('switches solids without a link (one program, another mesh) and links once for the 2D view', () => {
    const { device, main, run, lastDraw } = setUp();
    main.setDocument(colourDoc);
    run();
    const sphere = lastDraw();
    main.setShape('cube');
    run();
    const cube = lastDraw();
    expect(device.links).toBe(1);
    expect(cube.program.id).toBe(sphere.program.id);
    expect(cube.mesh.id).not.toBe(sphere.mesh.id);
    expect(cube.depthTest).toBe(true);
    main.setShape('2d');
    run();
    expect(device.links).toBe(2);
    expect(lastDraw().depthTest).toBe(false);
    expect(lastDraw().uniforms.tg_sliceRect).toBeDefined();
  });

  it('lights a colour graph with the headlight and shades a material graph with the material program', () => {
    const { main, run, lastDraw, fragmentOfLastDraw } = setUp();
    main.setDocument(colourDoc);
    run();
    expect(fragmentOfLastDraw()).toContain('tg_headlight(');
    expect(fragmentOfLastDraw()).not.toContain('tg_materialView');
    main.setDocument(materialDoc);
    run();
    expect(fragmentOfLastDraw()).toContain('// material');
    expect(fragmentOfLastDraw()).toContain('tg_pbr_shade(');
    expect(lastDraw().uniforms.tg_materialView.value).toBe(0);
    expect(lastDraw().uniforms.tg_eye).toBeDefined();
    // Lit in 2D too: the plane seen straight on, under the headlight.
    main.setShape('2d');
    run();
    expect(fragmentOfLastDraw()).toContain('tg_pbr_shade(');
    expect(lastDraw().uniforms.tg_orthographic.value).toBe(1);
    expect(lastDraw().uniforms.tg_lightDirection).toBeDefined();
  });

  it('shows each material channel by a uniform, without linking', () => {
    const { device, main, run, lastDraw } = setUp();
    main.setDocument(materialDoc);
    run();
    const links = device.links;
    for (const view of MATERIAL_VIEWS) {
      main.setChannel(view);
      run();
      expect(main.channel).toBe(view);
      expect(lastDraw().uniforms.tg_materialView.value).toBe(MATERIAL_VIEWS.indexOf(view));
    }
    expect(device.links).toBe(links);
  });

  it('shows a channel of a colour graph through the material program, in 3D and in 2D', () => {
    const { device, main, run, lastDraw, fragmentOfLastDraw } = setUp();
    main.setDocument(colourDoc);
    run();
    main.setChannel('roughness');
    run();
    expect(device.links).toBe(2);
    expect(fragmentOfLastDraw()).toContain('// material');
    expect(lastDraw().uniforms.tg_materialView.value).toBe(MATERIAL_VIEWS.indexOf('roughness'));
    main.setShape('2d');
    run();
    expect(fragmentOfLastDraw()).toContain('// material');
    expect(lastDraw().uniforms.tg_orthographic.value).toBe(1);
    // Lit again: the colour graph's own program.
    main.setChannel('shaded');
    run();
    expect(fragmentOfLastDraw()).not.toContain('// material');
  });

  it('recompiles when a parameter edit makes the output a material (a roughness set on it)', () => {
    const { main, run, fragmentOfLastDraw } = setUp();
    main.setDocument(colourDoc);
    run();
    main.setDocument(withParam(colourDoc, 'out', 'roughness', 0.3));
    run();
    expect(fragmentOfLastDraw()).toContain('// material');
  });
});
