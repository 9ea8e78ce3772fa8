/**
 * Editor performance in headless Chromium: figures printed (first preview after load, a
 * slider drag on a 200-node graph, panning a 500-node graph). What depends on the machine's
 * speed is only printed; the tests assert what holds on any machine, however loaded: the
 * previews appear, a drag links and compiles no program, a pan moves the camera.
 */
import { expect, test, type Page } from '@playwright/test';
import { settle } from './app';

test.use({ viewport: { width: 1440, height: 900 } });

/**
 * A grid of `n` nodes: Add nodes in rows, each row a chain starting from a Position node, the
 * first row into the output. Chains are 5 long, so the preview programs repeat (the compiler
 * names nodes by rank, so same-shaped targets share one cached program) and SwiftShader does
 * not have to compile hundreds of programs first.
 */
async function bigGraph(page: Page, n: number): Promise<void> {
  await page.evaluate((n) => {
    const nodes: any[] = [{ id: 'pos', type: 'input/position', position: [-250, 0], params: {} }];
    const edges: any[] = [];
    const cols = 20;
    for (let i = 0; i < n - 2; i++) {
      const id = `n${i}`;
      nodes.push({
        id,
        type: 'math/add',
        position: [(i % cols) * 230, Math.floor(i / cols) * 260],
        params: { b: (i % 7) / 10 },
      });
      const prev = i % 5 === 0 ? 'pos' : `n${i - 1}`;
      edges.push({ id: `e${i}`, from: { node: prev, port: 'out' }, to: { node: id, port: 'a' } });
    }
    nodes.push({ id: 'out', type: 'output/surface', position: [cols * 230, 0], params: {} });
    edges.push({ id: 'eo', from: { node: 'n4', port: 'out' }, to: { node: 'out', port: 'color' } });
    (window as any).__texgraph.editor.load({ format: 'texgraph/1', name: 'Big', nodes, edges, groups: {} });
  }, n);
}

test('first preview after load: the main and a node preview appear (times printed)', async ({ page }) => {
  await page.goto('/');
  await settle(page);
  const { ms, main, node } = await page.evaluate(() => {
    const app = (window as any).__texgraph.app;
    return {
      ms: app.firstPreviewMs as number,
      main: app.firstMainPreviewMs as number,
      node: app.firstNodePreviewMs as number,
    };
  });
  // the dev server the tests run on; polishStartup.spec.ts compares it with what `npm start` serves (the build)
  console.log(
    `first preview on screen (dev server): ${ms.toFixed(0)} ms after navigation (main preview ${main?.toFixed(0)} ms, first node preview ${node?.toFixed(0)} ms)`,
  );
  for (const t of [ms, main, node]) expect(Number.isFinite(t) && t > 0, 'each first preview was recorded').toBe(true);
});

test('slider drag on a 200-node graph: 0 program links and 0 shader compiles (frame times printed)', async ({
  page,
}) => {
  test.setTimeout(600_000);
  await page.goto('/');
  await settle(page);
  await bigGraph(page, 200);
  // look at the first row closely enough to grab a widget
  await page.evaluate(() => {
    const ed = (window as any).__texgraph.editor;
    ed.setCamera({ ...ed.camera, zoom: 1, x: 500, y: 150 });
  });
  await settle(page);
  const before = await page.evaluate(() => (window as any).__texgraph.stats());
  const paramB = () =>
    page.evaluate(() => (window as any).__texgraph.editor.doc.nodes.find((x: any) => x.id === 'n2').params.b as number);
  const b0 = await paramB();
  const at = await page.evaluate(() => {
    const ed = (window as any).__texgraph.editor;
    const w = ed.layouts.get('n2').widgets.find((x: any) => x.param === 'b').rect;
    const c = ed.camera,
      r = ed.canvas.element.getBoundingClientRect();
    return {
      x: r.left + (w.x + w.w * 0.3 - c.x) * c.zoom + c.width / 2,
      y: r.top + (w.y + w.h / 2 - c.y) * c.zoom + c.height / 2,
    };
  });
  await page.evaluate(() => ((window as any).__frames = []));
  await page.mouse.move(at.x, at.y);
  await page.mouse.down();
  for (let i = 1; i <= 30; i++) {
    await page.mouse.move(at.x + i * 4, at.y);
    await page.evaluate(() =>
      new Promise((r) => requestAnimationFrame(() => r(null))).then(() =>
        (window as any).__frames.push((window as any).__texgraph.editor.canvas.lastFrameMs),
      ),
    );
  }
  await page.mouse.up();
  await settle(page);
  const after = await page.evaluate(() => (window as any).__texgraph.stats());
  const frames: number[] = await page.evaluate(() => (window as any).__frames);
  const worst = Math.max(...frames);
  const mean = frames.reduce((a, b) => a + b, 0) / frames.length;
  // lastFrameMs is the script that issues the drawing; a read-back of one pixel waits for
  // the canvas's raster too (on the CPU here: render/canvasRaster.ts), so this is a frame's whole work
  const rastered = await page.evaluate(() => {
    const ed = (window as any).__texgraph.editor;
    const ctx = ed.canvas.element.getContext('2d');
    const times: number[] = [];
    for (let i = 0; i < 30; i++) {
      ctx.getImageData(0, 0, 1, 1);
      const t = performance.now();
      ed.redraw();
      ed.canvas.drawNow();
      ctx.getImageData(0, 0, 1, 1);
      times.push(performance.now() - t);
    }
    return {
      mean: times.reduce((a, b) => a + b, 0) / times.length,
      worst: Math.max(...times),
      raster: (window as any).__texgraph.app.raster as string,
    };
  });
  console.log(
    `200 nodes, slider drag: program links +${after.programLinks - before.programLinks}, compiles +${after.shaderCompiles - before.shaderCompiles}; canvas frame (script) mean ${mean.toFixed(2)} ms, worst ${worst.toFixed(2)} ms; a whole frame with its ${rastered.raster} raster, mean ${rastered.mean.toFixed(2)} ms, worst ${rastered.worst.toFixed(2)} ms`,
  );
  expect(after.programLinks).toBe(before.programLinks);
  expect(after.shaderCompiles).toBe(before.shaderCompiles);
  // the drag reached the slider: its parameter changed
  expect(await paramB()).not.toBe(b0);
});

/** Frame figures of a pan: rAF rate and deltas, and the canvas's own work per frame (lastFrameMs). */
interface PanFigures {
  fps: number;
  frames: number;
  deltaMedian: number;
  deltaP95: number;
  deltaWorst: number;
  drawMean: number;
  drawP95: number;
  drawWorst: number;
  /** Frames shown by moving the pan layer (draw/PanLayer.ts) instead of drawing, its tiles drawn, and the layers it started. */
  moved: number;
  /** How far the camera ended from where the drag began, in screen pixels, and how far the drag ended from its start. */
  panned: number;
  expected: number;
  tiles: number;
  starts: number;
}

/**
 * Pans by scripted middle-button mouse drags for `ms` (back and forth across the canvas, as
 * a hand would), recording every requestAnimationFrame delta and the canvas's lastFrameMs of
 * each frame it drew.
 */
async function panFor(page: Page, ms: number, target = '.tg-graph-canvas'): Promise<PanFigures> {
  const box = (await page.locator(target).boundingBox())!;
  const cx = box.x + box.width / 2,
    cy = box.y + box.height / 2;
  await page.evaluate(() => {
    const w = window as any;
    // the ceiling page has no editor: its rAF rate is what the browser and machine allow
    const ed = w.__texgraph?.editor ?? { canvas: { frames: 0 } };
    // this run's record: the loop of an earlier run stops on its own record, not on this one
    const pan = (w.__pan = {
      deltas: [] as number[],
      draws: [] as number[],
      frames: 0,
      on: true,
      hits: ed.panLayer?.hits ?? 0,
      tiles: ed.panLayer?.tilesDrawn ?? 0,
      starts: ed.panLayer?.starts ?? 0,
    });
    let last = performance.now(),
      drawn = ed.canvas.frames;
    const tick = (t: number) => {
      if (!pan.on) return;
      pan.deltas.push(t - last);
      last = t;
      if (ed.canvas.frames !== drawn) {
        drawn = ed.canvas.frames;
        pan.draws.push(ed.canvas.lastFrameMs);
      }
      requestAnimationFrame(tick);
    };
    requestAnimationFrame((t) => {
      last = t;
      requestAnimationFrame(tick);
    });
  });
  const camera = () =>
    page.evaluate(() => {
      const c = (window as any).__texgraph?.editor.camera;
      return c ? { x: c.x as number, y: c.y as number, zoom: c.zoom as number } : null;
    });
  const cam0 = await camera();
  await page.mouse.move(cx, cy);
  await page.mouse.down({ button: 'middle' });
  const t0 = Date.now();
  // at least a few moves however slow the machine, then as many as `ms` allows
  for (let i = 0; i < 5 || Date.now() - t0 < ms; i++) {
    const a = (i / 40) * Math.PI * 2;
    await page.mouse.move(cx + Math.sin(a) * box.width * 0.3, cy + Math.sin(a * 0.7) * box.height * 0.25);
  }
  // end a known distance from where the drag began: the camera must have followed
  await page.mouse.move(cx + box.width * 0.2, cy);
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r(null))));
  await page.mouse.up({ button: 'middle' });
  const cam1 = await camera();
  const r = await page.evaluate(() => {
    const w = window as any;
    w.__pan.on = false;
    const l = w.__texgraph?.editor.panLayer;
    return {
      deltas: w.__pan.deltas.slice(1) as number[],
      draws: w.__pan.draws as number[],
      moved: (l?.hits ?? 0) - w.__pan.hits,
      tiles: (l?.tilesDrawn ?? 0) - w.__pan.tiles,
      starts: (l?.starts ?? 0) - w.__pan.starts,
    };
  });
  const sorted = (v: number[]) => [...v].sort((a, b) => a - b);
  const q = (v: number[], p: number) => (v.length ? sorted(v)[Math.min(v.length - 1, Math.floor(p * v.length))] : NaN);
  const total = r.deltas.reduce((a, b) => a + b, 0);
  return {
    fps: (r.deltas.length * 1000) / total,
    frames: r.draws.length,
    deltaMedian: q(r.deltas, 0.5),
    deltaP95: q(r.deltas, 0.95),
    deltaWorst: Math.max(...r.deltas),
    drawMean: r.draws.reduce((a, b) => a + b, 0) / Math.max(1, r.draws.length),
    drawP95: q(r.draws, 0.95),
    drawWorst: Math.max(0, ...r.draws),
    moved: r.moved,
    // graph units the camera ended from where it began (the drag's 0.2 of the box width)
    panned: cam0 && cam1 ? Math.hypot(cam1.x - cam0.x, cam1.y - cam0.y) * cam0.zoom : NaN,
    expected: box.width * 0.2,
    tiles: r.tiles,
    starts: r.starts,
  };
}

function panLine(label: string, f: PanFigures): string {
  return `${label.padEnd(46)} ${f.fps.toFixed(1).padStart(5)} frames/s (rAF), delta median ${f.deltaMedian.toFixed(1)} p95 ${f.deltaP95.toFixed(1)} worst ${f.deltaWorst.toFixed(1)} ms; canvas work per frame (${f.frames} frames, ${f.moved} moved, ${f.tiles} tiles drawn, ${f.starts} layers) mean ${f.drawMean.toFixed(2)} p95 ${f.drawP95.toFixed(2)} worst ${f.drawWorst.toFixed(2)} ms`;
}

/**
 * The least a pan can cost in this browser: a page that moves one opaque canvas, the size
 * of the graph canvas, by its CSS transform on each mouse move (no drawing at all).
 */
async function ceilingPage(page: Page): Promise<void> {
  await page.setContent(`<html><body style="margin:0;background:#141416;overflow:hidden">
    <canvas id="box" width="1110" height="820" style="position:absolute;left:0;top:40px;will-change:transform"></canvas>
    <script>
      const c = document.getElementById('box'), g = c.getContext('2d', { alpha: false });
      for (let i = 0; i < 400; i++) { g.fillStyle = 'hsl(' + (i * 37) % 360 + ',40%,30%)'; g.fillRect((i % 20) * 56, Math.floor(i / 20) * 41, 50, 36); }
      let from = null;
      c.addEventListener('pointerdown', (e) => (from = { x: e.clientX, y: e.clientY }));
      addEventListener('pointermove', (e) => { if (from) c.style.transform = 'translate(' + (e.clientX - from.x) + 'px,' + (e.clientY - from.y) + 'px)'; });
      addEventListener('pointerup', () => (from = null));
    </script></body></html>`);
}

test('panning a 500-node graph by mouse drags: every pan moves the camera (frame rates against an empty-graph baseline printed)', async ({
  page,
  context,
}) => {
  // a loaded machine (the other suites beside it) takes minutes to draw 500 previews twice
  test.setTimeout(900_000);
  page.on('crash', () => console.log('the page crashed'));
  const blank = await context.newPage();
  await ceilingPage(blank);
  const ceiling = await panFor(blank, 3000, '#box');
  // one page open at a time: a page behind another may be throttled
  await blank.close();
  await page.bringToFront();
  await page.goto('/');
  await settle(page);
  // the baseline: the same drags over an empty graph (what this machine's load allows)
  await page.evaluate(() =>
    (window as any).__texgraph.editor.load({ format: 'texgraph/1', name: 'Empty', nodes: [], edges: [], groups: {} }),
  );
  await settle(page);
  const empty = await panFor(page, 3000);
  await bigGraph(page, 500);
  const lines: string[] = [];
  const pans: PanFigures[] = [empty];
  // the pan layer (draw/PanLayer.ts) off and on, interleaved so the machine's load hits both alike
  const both = async (on: Page, label: string, ms = 2500, rounds = 2) => {
    for (const layer of Array.from({ length: rounds }, () => [false, true]).flat()) {
      await on.evaluate((layer) => ((window as any).__texgraph.editor.panLayer.enabled = layer), layer);
      const f = await panFor(on, ms);
      pans.push(f);
      lines.push(panLine(`${label}, ${layer ? 'moving the layer' : 'drawing frames'}`, f));
    }
  };
  await page.evaluate(() => (window as any).__texgraph.editor.view.frameAll(false));
  await settle(page);
  await both(page, '500 nodes, all on screen');
  // closer: about a tenth of the graph on screen, previews and widgets drawn
  await page.evaluate(() => {
    const ed = (window as any).__texgraph.editor;
    ed.setCamera({ ...ed.camera, zoom: 0.5, x: 2000, y: 2500 });
  });
  await settle(page);
  await both(page, '500 nodes, zoom 0.5');
  const synchronous = await page.evaluate(() => {
    const ed = (window as any).__texgraph.editor;
    const t1 = performance.now();
    for (let i = 0; i < 60; i++) {
      ed.setCamera({ ...ed.camera, x: ed.camera.x - 8 });
      ed.canvas.drawNow();
    }
    return (performance.now() - t1) / 60;
  });
  // the browser's default raster (the GPU, here SwiftShader) for comparison, with
  // PERF_GPU_RASTER=1: on a loaded machine its raster of 500 previews takes many minutes
  const raster = await page.evaluate(() => (window as any).__texgraph.app.raster);
  await page.close();
  if (process.env.PERF_GPU_RASTER === '1') {
    const gpu = await context.newPage();
    await gpu.goto('/?raster=gpu');
    await settle(gpu);
    await bigGraph(gpu, 500);
    await gpu.evaluate(() => (window as any).__texgraph.editor.view.frameAll(false));
    await settle(gpu);
    await both(gpu, '500 nodes, all on screen, GPU raster', 2000, 1);
    await gpu.close();
  }
  console.log(
    [
      `panning by middle-button drags (3 s ceiling and empty, 2.5 s each other; raster: ${raster}):`,
      panLine('one canvas moved by CSS (the ceiling)', ceiling),
      panLine('empty graph (baseline)', empty),
      ...lines,
      `synchronous draw at zoom 0.5 (a pan of the last frame): ${synchronous.toFixed(2)} ms/frame`,
    ].join('\n'),
  );
  // how often the layer moved rather than drew depends on the machine's speed (printed above);
  // on any machine, every pan, layer on or off, ends with the camera where the drag put it
  for (const f of pans)
    expect(
      Math.abs(f.panned - f.expected),
      `camera moved ${f.panned.toFixed(1)} px for a ${f.expected.toFixed(1)} px drag`,
    ).toBeLessThan(2);
});
