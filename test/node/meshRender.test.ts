import { afterAll, describe, expect, it } from 'vitest';
import { readMesh } from '../../src/mesh';
import { render, type Image } from '../../src/node/render';
import { closeSharedDevice } from '../../src/node/sharedDevice';
import { displacesMesh, MIN_DISPLACEMENT_DENSITY, meshDensity } from '../../src/render/meshDisplacement';
import { glbFile, gltfDocument, type PrimitiveSpec } from '../mesh/meshFiles';
import { torusKnot } from '../mesh/models';
import { sphereSpec } from '../mesh/sphereModel';
import { graph } from './graphs';

afterAll(() => closeSharedDevice());

/** Perlin noise of the position scaled by `factor` as the colour, and (optionally) as displacement. */
const noise = (factor: number, displaced = false) =>
  graph(
    [
      ['pos', 'input/position'],
      ['scale', 'coord/scale', { uniform_factor: factor }],
      ['noise', 'noise/perlin3'],
      ['out', 'output/surface'],
    ],
    [
      'pos.out->scale.p',
      'scale.out->noise.p',
      'noise.out->out.color',
      ...(displaced ? ['noise.out->out.displacement'] : []),
    ],
  );

const BACKGROUND = [0, 0, 1, 1] as const;
const SIZE = 96;

async function meshOf(
  spec: PrimitiveSpec,
  node: { scale?: [number, number, number]; translation?: [number, number, number] } = {},
) {
  return (await readMesh([await glbFile('model.glb', gltfDocument([{ primitives: [spec], ...node }]))])).mesh;
}

/** The largest channel difference between two images, and how many pixels differ by more than `tolerance`. */
function compare(a: Image, b: Image, tolerance = 2): { worst: number; differing: number } {
  let worst = 0;
  let differing = 0;
  for (let p = 0; p < a.data.length; p += 4) {
    let most = 0;
    for (let c = 0; c < 4; c++) most = Math.max(most, Math.abs(a.data[p + c] - b.data[p + c]));
    worst = Math.max(worst, most);
    if (most > tolerance) differing++;
  }
  return { worst, differing };
}

/** Pixels not showing the background. */
function covered(img: Image): number {
  let n = 0;
  for (let p = 0; p < img.data.length; p += 4)
    if (!(img.data[p] === 0 && img.data[p + 1] === 0 && img.data[p + 2] === 255)) n++;
  return n;
}

describe('render on a user mesh (Mesa)', () => {
  it("draws the built-in sphere's mesh, given as a file at another size and place, as the sphere shape: framed, lit and textured alike", async () => {
    const mesh = await meshOf(sphereSpec(), { scale: [5, 5, 5], translation: [20, -3, 7] });
    const doc = noise(4);
    const onMesh = await render(doc, { width: SIZE, height: SIZE, mesh, background: BACKGROUND });
    const onShape = await render(doc, { width: SIZE, height: SIZE, shape: 'sphere', background: BACKGROUND });
    expect(covered(onShape)).toBeGreaterThan(SIZE * SIZE * 0.3);
    // The same points after normalisation, the same camera distance, the same light: the same pixels.
    expect(compare(onMesh, onShape).worst).toBeLessThanOrEqual(1);
  });

  it("displaces a dense mesh like the shape, and the sphere's mesh is dense enough", async () => {
    const mesh = await meshOf(sphereSpec(), { scale: [0.01, 0.01, 0.01] });
    expect(meshDensity(mesh)).toBeGreaterThan(MIN_DISPLACEMENT_DENSITY);
    const doc = noise(3, true);
    const onMesh = await render(doc, { width: SIZE, height: SIZE, mesh, background: BACKGROUND });
    const onShape = await render(doc, { width: SIZE, height: SIZE, shape: 'sphere', background: BACKGROUND });
    const flat = await render(noise(3), { width: SIZE, height: SIZE, mesh, background: BACKGROUND });
    expect(compare(onMesh, onShape).differing).toBeLessThan(SIZE * 0.5);
    // The displacement shows: the silhouette and the shading change.
    expect(compare(onMesh, flat).differing).toBeGreaterThan(SIZE * SIZE * 0.05);
  });

  it('does not displace a coarse mesh (a 12-triangle box): the same picture as without displacement', async () => {
    const box: PrimitiveSpec = { positions: [], indices: [] };
    const corners = [-1, 1].flatMap((x) => [-1, 1].flatMap((y) => [-1, 1].map((z) => [x, y, z])));
    box.positions = corners.flat();
    // Faces as quads of corner numbers (x * 4 + y * 2 + z), wound outward.
    for (const [a, b, c, d] of [
      [0, 1, 3, 2],
      [4, 6, 7, 5],
      [0, 4, 5, 1],
      [2, 3, 7, 6],
      [0, 2, 6, 4],
      [1, 5, 7, 3],
    ])
      box.indices!.push(a, b, c, a, c, d);
    const mesh = await meshOf(box);
    expect(displacesMesh(mesh)).toBe(false);
    const displaced = await render(noise(3, true), { width: SIZE, height: SIZE, mesh, background: BACKGROUND });
    const plain = await render(noise(3), { width: SIZE, height: SIZE, mesh, background: BACKGROUND });
    expect(compare(displaced, plain).worst).toBe(0);
  });

  it("applies the document's mesh transform: scale 2 looks like the graph scaling its position by 2", async () => {
    const mesh = await meshOf(torusKnot({ tubular: 128, radial: 12 }), { scale: [30, 30, 30] });
    const transform = { offset: [0, 0, 0] as const, scale: 2, rotation: [0, 0, 0] as const };
    const hash = '0'.repeat(64);
    const withTransform = await render(
      { ...noise(3), mesh: { name: 'model.glb', hash, transform } },
      { width: SIZE, height: SIZE, mesh, background: BACKGROUND },
    );
    const scaledGraph = await render(noise(6), { width: SIZE, height: SIZE, mesh, background: BACKGROUND });
    const plain = await render(noise(3), { width: SIZE, height: SIZE, mesh, background: BACKGROUND });
    expect(compare(withTransform, scaledGraph).worst).toBeLessThanOrEqual(2);
    expect(compare(withTransform, plain).differing).toBeGreaterThan(SIZE * 4);
    // An explicit transform wins over the document's.
    const explicit = await render(
      { ...noise(3), mesh: { name: 'model.glb', hash, transform } },
      {
        width: SIZE,
        height: SIZE,
        mesh,
        background: BACKGROUND,
        meshTransform: { offset: [0, 0, 0], scale: 1, rotation: [0, 0, 0] },
      },
    );
    expect(compare(explicit, plain).worst).toBe(0);
  });

  it('frames a torus knot whole and fills the image as the shapes do', async () => {
    const mesh = await meshOf(torusKnot(), { scale: [100, 100, 100], translation: [500, 0, 0] });
    const img = await render(noise(3), { width: SIZE, height: SIZE, mesh, background: BACKGROUND });
    let [minX, minY, maxX, maxY] = [SIZE, SIZE, -1, -1];
    for (let y = 0; y < SIZE; y++)
      for (let x = 0; x < SIZE; x++) {
        const p = (y * SIZE + x) * 4;
        if (img.data[p] === 0 && img.data[p + 1] === 0 && img.data[p + 2] === 255) continue;
        [minX, minY, maxX, maxY] = [Math.min(minX, x), Math.min(minY, y), Math.max(maxX, x), Math.max(maxY, y)];
      }
    // Nothing touches the border, and the knot spans most of the image one way.
    expect(Math.min(minX, minY)).toBeGreaterThan(0);
    expect(Math.max(maxX, maxY)).toBeLessThan(SIZE - 1);
    expect(Math.max(maxX - minX, maxY - minY)).toBeGreaterThan(SIZE * 0.6);
  });

  it('refuses a mesh with a shape or tileable, in words', async () => {
    const mesh = await meshOf(sphereSpec());
    await expect(render(noise(3), { width: 8, height: 8, mesh, shape: 'cube' })).rejects.toThrow(
      'a mesh is drawn instead of a shape: give mesh or shape, not both (got shape cube)',
    );
    await expect(render(noise(3), { width: 8, height: 8, mesh, tileable: true })).rejects.toThrow(/cannot be tileable/);
  });
});
