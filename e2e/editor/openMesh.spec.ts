/**
 * A mesh dropped on the editor: the main preview shows it (its pixels are not the
 * sphere's), a parameter edit and the inspector's texture scale are uniforms (one undo step
 * each), a reload brings it back from IndexedDB, Export texture set… bakes onto it (a GLB the
 * Khronos validator passes), a broken file says why and keeps the graph
 * and the mesh shown, a channel view draws on it, and a document naming a mesh this browser
 * lacks opens on the sphere with a notice.
 */
import { readFileSync } from 'node:fs';
import { deflateRawSync } from 'node:zlib';
import { expect, test, type Page } from '@playwright/test';
// @ts-expect-error gltf-validator ships no type declarations
import { validateBytes } from 'gltf-validator';
import { docJson, mainPixels, settle, stats } from './app';

test.use({ viewport: { width: 1280, height: 800 } });

/** A share link's hash for a small graph (noise on the position: few node previews to wait for). */
function smallGraphHash(): string {
  const doc = {
    format: 'texgraph/1',
    name: 'Noise',
    nodes: [
      { id: 'position', type: 'input/position', position: [0, 0], params: {} },
      { id: 'scale', type: 'coord/scale', position: [220, 0], params: { uniform_factor: 4 } },
      { id: 'noise', type: 'noise/perlin3', position: [440, 0], params: {} },
      { id: 'output', type: 'output/surface', position: [660, 0], params: {} },
    ],
    edges: [
      { id: 'e1', from: { node: 'position', port: 'out' }, to: { node: 'scale', port: 'p' } },
      { id: 'e2', from: { node: 'scale', port: 'out' }, to: { node: 'noise', port: 'p' } },
      { id: 'e3', from: { node: 'noise', port: 'out' }, to: { node: 'output', port: 'color' } },
    ],
    groups: {},
  };
  return `#g=${deflateRawSync(Buffer.from(JSON.stringify(doc))).toString('base64url')}`;
}

/** A GLB of a flat box (2 x 0.5 x 2: a slab, nothing like the sphere), one flat-shaded quad per side, with uvs. */
function slabGlb(): number[] {
  const positions: number[] = [];
  const normals: number[] = [];
  const uvs: number[] = [];
  const indices: number[] = [];
  const half = [1, 0.25, 1];
  for (let axis = 0; axis < 3; axis++)
    for (const sign of [1, -1]) {
      const u = (axis + 1) % 3;
      const v = (axis + 2) % 3;
      const base = positions.length / 3;
      for (const [a, b] of [
        [-1, -1],
        [1, -1],
        [1, 1],
        [-1, 1],
      ]) {
        const p = [0, 0, 0];
        p[axis] = sign * half[axis];
        p[u] = a * half[u];
        p[v] = b * half[v];
        const n = [0, 0, 0];
        n[axis] = sign;
        positions.push(...p);
        normals.push(...n);
        uvs.push((a + 1) / 2, (b + 1) / 2);
      }
      // counter-clockwise seen from outside
      indices.push(...(sign > 0 ? [0, 1, 2, 0, 2, 3] : [0, 2, 1, 0, 3, 2]).map((i) => base + i));
    }
  const bin = Buffer.concat([
    Buffer.from(new Float32Array(positions).buffer),
    Buffer.from(new Float32Array(normals).buffer),
    Buffer.from(new Float32Array(uvs).buffer),
    Buffer.from(new Uint32Array(indices).buffer),
  ]);
  const count = positions.length / 3;
  const json = {
    asset: { version: '2.0' },
    scene: 0,
    scenes: [{ nodes: [0] }],
    nodes: [{ mesh: 0 }],
    meshes: [{ primitives: [{ attributes: { POSITION: 0, NORMAL: 1, TEXCOORD_0: 2 }, indices: 3 }] }],
    accessors: [
      { bufferView: 0, componentType: 5126, count, type: 'VEC3', min: [-1, -0.25, -1], max: [1, 0.25, 1] },
      { bufferView: 1, componentType: 5126, count, type: 'VEC3' },
      { bufferView: 2, componentType: 5126, count, type: 'VEC2' },
      { bufferView: 3, componentType: 5125, count: indices.length, type: 'SCALAR' },
    ],
    bufferViews: [
      { buffer: 0, byteOffset: 0, byteLength: count * 12 },
      { buffer: 0, byteOffset: count * 12, byteLength: count * 12 },
      { buffer: 0, byteOffset: count * 24, byteLength: count * 8 },
      { buffer: 0, byteOffset: count * 32, byteLength: indices.length * 4 },
    ],
    buffers: [{ byteLength: bin.length }],
  };
  let text = Buffer.from(JSON.stringify(json));
  text = Buffer.concat([text, Buffer.alloc((4 - (text.length % 4)) % 4, 0x20)]);
  const header = Buffer.alloc(12);
  header.writeUInt32LE(0x46546c67, 0);
  header.writeUInt32LE(2, 4);
  header.writeUInt32LE(12 + 8 + text.length + 8 + bin.length, 8);
  const chunk = (type: number, body: Buffer) => {
    const h = Buffer.alloc(8);
    h.writeUInt32LE(body.length, 0);
    h.writeUInt32LE(type, 4);
    return Buffer.concat([h, body]);
  };
  return [...Buffer.concat([header, chunk(0x4e4f534a, text), chunk(0x004e4942, bin)])];
}

/** Drops files on the editor window as a user's drag from the desktop does. */
async function drop(page: Page, files: { name: string; bytes: number[] }[]): Promise<void> {
  await page.evaluate((files) => {
    const dt = new DataTransfer();
    for (const f of files) dt.items.add(new File([new Uint8Array(f.bytes)], f.name));
    const root = document.querySelector('.tg-app')!;
    root.dispatchEvent(new DragEvent('dragover', { dataTransfer: dt, bubbles: true, cancelable: true }));
    root.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
  }, files);
}

/** Waits until the app has read the document's mesh and every preview is drawn. */
async function settleMesh(page: Page): Promise<void> {
  await settle(page);
  await page.evaluate(() => (window as any).__texgraph.app.meshes.whenSettled());
  await settle(page);
}

/** The share of pixels whose colour differs by more than 24/255 in a channel. */
function differing(a: { data: number[] }, b: { data: number[] }): number {
  let n = 0;
  for (let i = 0; i < a.data.length; i += 4)
    if ([0, 1, 2].some((c) => Math.abs(a.data[i + c] - b.data[i + c]) > 24)) n++;
  return n / (a.data.length / 4);
}

/** The share of pixels that are not the preview's background (0.12, 0.12, 0.14 linear, as bytes). */
function covered(p: { data: number[] }): number {
  let n = 0;
  const bg = [31, 31, 36];
  for (let i = 0; i < p.data.length; i += 4) if ([0, 1, 2].some((c) => Math.abs(p.data[i + c] - bg[c]) > 6)) n++;
  return n / (p.data.length / 4);
}

test('a dropped GLB shows in the preview, edits on it are uniforms, a reload brings it back, a bake downloads a valid GLB, a broken file keeps it, channels draw on it, a missing one is the sphere', async ({
  page,
}, info) => {
  await page.goto(`/${smallGraphHash()}`);
  await settle(page);
  // the link's graph is the autosaved one now: reloads open it without the link
  await page.evaluate(() => history.replaceState(null, '', '/'));
  const sphere = await mainPixels(page);
  const graph = await docJson(page);

  await drop(page, [{ name: 'slab.glb', bytes: slabGlb() }]);
  await expect.poll(() => page.evaluate(() => (window as any).__texgraph.app.main.shape)).toBe('mesh');
  await settleMesh(page);
  const slab = await mainPixels(page);
  // the slab covers another part of the picture than the sphere did, and is drawn (not background)
  expect(differing(sphere, slab)).toBeGreaterThan(0.1);
  expect(covered(slab)).toBeGreaterThan(0.05);
  expect(covered(sphere) - covered(slab)).toBeGreaterThan(0.05);
  await expect(page.locator('.tg-shapes [data-shape="mesh"]')).toHaveText('slab');
  expect(await docJson(page)).toBe(graph);
  const ref = await page.evaluate(() => (window as any).__texgraph.editor.doc.mesh);
  expect(ref.name).toBe('slab.glb');
  expect(ref.hash).toMatch(/^[0-9a-f]{64}$/);
  // the bytes stay out of the document (and so out of autosave text and share links)
  expect(JSON.stringify(await page.evaluate(() => (window as any).__texgraph.editor.doc)).length).toBeLessThan(
    graph.length + 400,
  );

  // a parameter edit on the mesh, and the inspector's texture scale (nothing selected): uniforms, one undo step each
  await page.evaluate(() => (window as any).__texgraph.editor.setSelection([], null));
  const before = await stats(page);
  await page.evaluate(() => (window as any).__texgraph.editor.edits.setParam('scale', 'uniform_factor', 5));
  const scale = page.locator('.tg-insp-mesh input[aria-label="Scale"]');
  await scale.fill('3');
  await scale.press('Enter');
  await settleMesh(page);
  expect(await page.evaluate(() => (window as any).__texgraph.editor.doc.mesh.transform.scale)).toBe(3);
  const scaled = await mainPixels(page);
  expect(differing(slab, scaled)).toBeGreaterThan(0.02);
  expect(await stats(page)).toMatchObject({
    shaderCompiles: before.shaderCompiles,
    programLinks: before.programLinks,
  });
  await page.screenshot({ path: info.outputPath('mesh-loaded-1280x800.png') });
  await page.evaluate(() => (window as any).__texgraph.editor.undo());
  expect(await page.evaluate(() => (window as any).__texgraph.editor.doc.mesh.transform)).toBeUndefined();
  await page.evaluate(() => (window as any).__texgraph.editor.undo());
  await settleMesh(page);
  expect(await docJson(page)).toBe(graph);
  expect(differing(slab, await mainPixels(page))).toBeLessThan(0.01);

  // a reload finds the mesh in IndexedDB
  await page.evaluate(() => (window as any).__texgraph.app.autosave.flush());
  await page.reload();
  await settleMesh(page);
  expect(await page.evaluate(() => (window as any).__texgraph.app.main.shape)).toBe('mesh');
  expect(differing(slab, await mainPixels(page))).toBeLessThan(0.01);

  // Export texture set… bakes onto the mesh: one GLB of its 24 vertices with the maps embedded
  await page.locator('[data-menu=File]').dispatchEvent('pointerdown');
  await page.locator('.tg-dropdown-item', { hasText: 'Export texture set…' }).click();
  const exportDialog = page.locator('.tg-dialog');
  await exportDialog.locator('[name=size]').selectOption('256');
  await exportDialog.locator('[name=bake]').check();
  await page.screenshot({ path: info.outputPath('bake-dialog-1280x800.png') });
  const [download] = await Promise.all([
    page.waitForEvent('download', { timeout: 120_000 }),
    exportDialog.locator('button', { hasText: 'Export' }).click(),
  ]);
  expect(download.suggestedFilename()).toBe('noise.glb');
  const glb = readFileSync((await download.path())!);
  expect(glb.toString('latin1', 0, 4)).toBe('glTF');
  const gltf = JSON.parse(glb.toString('utf8', 20, 20 + glb.readUInt32LE(12)));
  expect(gltf.accessors[gltf.meshes[0].primitives[0].attributes.POSITION].count).toBe(24);
  expect(gltf.images.length).toBeGreaterThan(0);
  expect(gltf.materials[0].pbrMetallicRoughness.baseColorTexture).toBeDefined();
  const report = await validateBytes(new Uint8Array(glb), { writeTimestamp: false });
  expect(report.issues.numErrors).toBe(0);
  expect(report.issues.numWarnings).toBe(0);

  // a broken file: a message, and the graph and the mesh stay
  await drop(page, [{ name: 'broken.glb', bytes: [...Buffer.from('glTF this is not a mesh')] }]);
  const dialog = page.locator('.tg-dialog');
  await expect(dialog).toContainText('broken.glb could not be opened as a mesh');
  await page.screenshot({ path: info.outputPath('broken-mesh-1280x800.png') });
  await dialog.locator('button', { hasText: 'Close' }).click();
  expect(await page.evaluate(() => (window as any).__texgraph.editor.doc.mesh.hash)).toBe(ref.hash);
  expect(await page.evaluate(() => (window as any).__texgraph.app.main.shape)).toBe('mesh');
  expect(await docJson(page)).toBe(graph);

  // the channel views draw on the mesh
  await page.locator('.tg-channel').selectOption('normal');
  await settleMesh(page);
  expect(await page.evaluate(() => (window as any).__texgraph.app.main.lastError)).toEqual([]);
  expect(differing(slab, await mainPixels(page))).toBeGreaterThan(0.05);

  // a document naming a mesh this browser does not have: a notice, the sphere, the reference kept
  await page.locator('.tg-channel').selectOption('shaded');
  const missing = JSON.stringify({
    ...(await page.evaluate(() => (window as any).__texgraph.editor.doc)),
    mesh: { name: 'elsewhere.glb', hash: 'cd'.repeat(32) },
  });
  await page.evaluate((text) => (window as any).__texgraph.app.openText(text, 'a file', 'trusted'), missing);
  await settleMesh(page);
  await expect(page.locator('.tg-notice[data-notice="mesh-missing"]')).toContainText('elsewhere.glb');
  expect(await page.evaluate(() => (window as any).__texgraph.app.main.shape)).toBe('sphere');
  expect(await page.evaluate(() => (window as any).__texgraph.editor.doc.mesh.name)).toBe('elsewhere.glb');
  await expect(page.locator('.tg-shapes [data-shape="mesh"]')).toBeHidden();
  expect(differing(sphere, await mainPixels(page))).toBeLessThan(0.01);
});
