/**
 * compileMaterial(): the graph output as a material, for PBR shading and texture-set export.
 *
 * The source is a fragment shader without main(): it defines
 *   struct TgMaterial { ... };       // the channels, see MATERIAL_STRUCT
 *   TgMaterial tg_material();        // evaluates the requested channels at the shaded point
 * and a renderer appends its own main() (a channel view, an export packing, the shading of
 * shaders/shading/), so driver-log lines still match nodeLines. Channels not requested keep
 * their defaults and cost nothing.
 *
 * Exact bump normals: the nodes feeding `height` are emitted a second time as
 * `float tg_height()`, a function of the point tg_p (only when the bump needs it: the height
 * channel itself is computed with the others). Every graph function reads the
 * texture position through tg_position, which this header redirects (#define) to the
 * mutable tg_p, so tg_material() can evaluate the height at p0 +- e along each axis:
 * the 3D gradient g by central differences, e half the pixel footprint (floored). The
 * shading normal is then the surface-gradient perturbation n' = normalize(n - s (g - (g.n) n)),
 * s the bump strength, plus the `normal` input's own surface gradient in the tangent frame.
 * A solid texture's gradient is defined everywhere in space, so this is seam-free on every
 * shape and independent of the image resolution. Nodes reading tg_uv or tg_normal see
 * those unchanged at the offset points: a height driven by uv bumps nothing.
 *
 * Names follow compile()'s target 'output' (every node feeding the Output node numbered by
 * id), so uniform names and values equal the colour program's and the vertex stage's.
 */
import type { GraphDocument } from '../graph/types';
import { Compilation, type BlockRange } from './compilation';
import { checkedScope, checkScope } from './checkScope';
import { definitionIndex, failed, outputNode, toVec4, tooDeep } from './compile';
import { emitCalls, inputExpr, localOf, type ScopeContext } from './emitScope';
import { Definitions } from './groupFunction';
import { upstream } from './prune';
import { edgeOnPort, indexedGraph } from './indexedGraph';
import { assemble, FRAGMENT_INTERFACE, PIXEL_DERIVATIVES } from './assemble';
import type { CompileResult } from './types';

/** The channels of a material, in the Output node's order. */
export const MATERIAL_CHANNELS = [
  'baseColor',
  'roughness',
  'metallic',
  'normal',
  'height',
  'occlusion',
  'emission',
  'opacity',
] as const;
export type MaterialChannel = (typeof MATERIAL_CHANNELS)[number];

/** The Output node inputs each channel reads. */
const CHANNEL_PORTS: Readonly<Record<MaterialChannel, readonly string[]>> = {
  baseColor: ['color'],
  roughness: ['roughness'],
  metallic: ['metallic'],
  normal: ['normal', 'height', 'bump_strength'],
  height: ['height'],
  occlusion: ['occlusion'],
  emission: ['emission'],
  opacity: ['opacity'],
};

/** The Output node inputs that make a graph a material (beyond a colour and a displacement). */
export const MATERIAL_PORTS: readonly string[] = [
  'roughness',
  'metallic',
  'normal',
  'height',
  'bump_strength',
  'occlusion',
  'emission',
  'opacity',
];

export interface MaterialOptions {
  /** The channels tg_material() computes; all when absent. */
  readonly channels?: readonly MaterialChannel[];
  /**
   * The program draws the plane (normal +Z everywhere): the gradient's z component, which
   * the tangential projection removes there, is not evaluated (two heights a pixel fewer).
   */
  readonly planar?: boolean;
  /**
   * The vertex stage passes the mesh's tangents as `in vec4 tg_tangent` (xyz along +u, w the
   * bitangent's sign, b = w n x t pointing up the image as glTF reads a normal map): the
   * tangent frame is theirs instead of the screen-derivative one, so a normal map baked into
   * the mesh's UVs reads back in any engine as it was drawn.
   */
  readonly tangents?: boolean;
  /**
   * The caller applies the bump (an export reading the height of neighbouring texels of a
   * height image drawn once): tg_material() skips the offset heights, leaves the bump out of
   * the normals and stores the strength in m.bumpStrength.
   */
  readonly bumpByCaller?: boolean;
}

/** The fields of TgMaterial; colours are sRGB-encoded as the 2D view shows them, the rest linear. */
const MATERIAL_STRUCT = [
  'struct TgMaterial {',
  '    vec4 baseColor;      // sRGB-encoded rgb, alpha',
  '    float roughness;     // perceptual, [0, 1]',
  '    float metallic;      // [0, 1]',
  '    vec3 normal;         // unit shading normal, texture (object) space',
  '    vec3 tangentNormal;  // the same in the tangent frame: x along u, y along v, z out',
  '    float height;        // the height input at the shaded point',
  '    float occlusion;     // [0, 1]',
  '    vec3 emission;       // sRGB-encoded',
  '    float opacity;       // [0, 1]',
  '    float bumpStrength;  // the bump strength input (bumpByCaller programs only; else 0)',
  '};',
];

/** The material program's interface: the fragment interface with tg_position redirected to tg_p. */
const MATERIAL_INTERFACE = [
  // Location 0 declared: an export's main() may add outputs at 1, 2, ... (multiple render targets).
  ...FRAGMENT_INTERFACE.map((line) =>
    line === 'out vec4 tg_fragColor;' ? 'layout(location = 0) out vec4 tg_fragColor;' : line,
  ),
  '// The shaded point; graph functions read tg_p instead, the point tg_material() evaluates at.',
  'vec3 tg_shadedPosition() { return tg_position; }',
  'vec3 tg_p;',
  '#define tg_position tg_p',
  ...PIXEL_DERIVATIVES,
  ...MATERIAL_STRUCT,
];

const MATERIAL_HEADER = [
  ...MATERIAL_INTERFACE,
  '// An orthonormal frame (t along +u, b along +v, n) from screen derivatives of the position and',
  '// uv (Schüler, "Normal Mapping Without Precomputed Tangents", 2013); b = n x t unless uv is mirrored.',
  'mat3 tg_tangentFrame(vec3 n) {',
  '    vec3 dp1 = dFdx(tg_p), dp2 = dFdy(tg_p);',
  '    vec2 duv1 = dFdx(tg_uv), duv2 = dFdy(tg_uv);',
  '    vec3 dp2perp = cross(dp2, n), dp1perp = cross(n, dp1);',
  '    vec3 t = dp2perp * duv1.x + dp1perp * duv2.x;',
  '    vec3 b = dp2perp * duv1.y + dp1perp * duv2.y;',
  '    t -= n * dot(n, t);',
  '    if (dot(t, t) < 1e-24) t = cross(abs(n.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0), n);',
  '    t = normalize(t);',
  '    vec3 bo = cross(n, t);',
  '    return mat3(t, dot(bo, b) < 0.0 ? -bo : bo, n);',
  '}',
];

/** The header of a program drawn with the mesh's tangents (MaterialOptions.tangents). */
const TANGENT_HEADER = [
  ...MATERIAL_INTERFACE,
  'in vec4 tg_tangent;',
  '// The frame of the mesh tangent, Gram-Schmidt against n; b = w n x t as glTF defines it.',
  'mat3 tg_tangentFrame(vec3 n) {',
  '    vec3 t = tg_tangent.xyz - n * dot(n, tg_tangent.xyz);',
  '    if (dot(t, t) < 1e-24) t = cross(abs(n.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0), n);',
  '    t = normalize(t);',
  '    return mat3(t, (tg_tangent.w < 0.0 ? -1.0 : 1.0) * cross(n, t), n);',
  '}',
];

/** Relative step of the bump's central differences, in pixel footprints, and its floor in texture units. */
const BUMP_STEP = '0.5';
const BUMP_FLOOR = '1e-4';

/** Compiles the graph output as a material (see the file comment). */
export function compileMaterial(doc: GraphDocument, options: MaterialOptions = {}): CompileResult {
  const channels = new Set<MaterialChannel>(options.channels ?? MATERIAL_CHANNELS);
  const c = new Compilation(doc, 'fragment');
  if (tooDeep(c, doc)) return failed(c);
  const root = indexedGraph(doc, { kind: 'root' });
  const output = outputNode(c, root);
  if (!output) return failed(c);
  const numbered = upstream(root, [output.id]);
  const sorted = [...numbered].sort();
  const number = new Map<string, number>();
  for (let k = 0; k < sorted.length; k++) number.set(sorted[k], k);
  const definitions = new Definitions(c, definitionIndex(doc, root, numbered));
  c.groupFunction = (group, instancePath) => definitions.function(group, instancePath);
  const scope = checkedScope(root, []);
  const order = checkScope(c, scope, numbered, { ids: sorted, rank: number });
  const typed = scope.typed.get(output.id);
  if (!typed || c.diagnostics.some((d) => d.severity === 'error')) return failed(c);
  const ctx: ScopeContext = { graph: root, typed: scope.typed, number, prefix: 'u_', path: [], locals: new Map() };
  const incoming = root.incoming.get(output.id) ?? [];
  const index = (port: string) => typed.inputs.findIndex((input) => input.port.name === port);
  const expr = (port: string) => inputExpr(c, ctx, typed, index(port));
  const feeding = (ports: readonly string[]) => {
    const starts = ports.flatMap((p) => edgeOnPort(incoming, p)?.from.node ?? []);
    const set = upstream(root, starts);
    return order.filter((id) => set.has(id) && id !== output.id);
  };

  const bumped = channels.has('normal') && edgeOnPort(incoming, 'height') !== undefined && !options.bumpByCaller;
  // tg_height() only for the bump's offset points; at the shaded point the height is computed
  // with the other channels, so nodes they share (a noise feeding colour and height) run once.
  if (bumped) {
    const lines = ['float tg_height() {'];
    const ranges: BlockRange[] = [];
    emitCalls(c, ctx, feeding(['height']), lines, ranges);
    lines.push(`    return ${expr('height')};`, '}');
    c.blocks.push({ lines, ranges });
  }

  const entry = ['TgMaterial tg_material() {', '    tg_p = tg_shadedPosition();'];
  const ranges: BlockRange[] = [];
  const mainPorts = [...channels]
    .flatMap((ch) => CHANNEL_PORTS[ch])
    .filter((p) => p !== 'height' || channels.has('height'));
  emitCalls(c, ctx, feeding(mainPorts), entry, ranges);
  const set = (line: string) => entry.push(`    ${line}`);
  set('TgMaterial m;');
  set('vec3 n = normalize(tg_normal);');
  const color = edgeOnPort(incoming, 'color');
  const source = typed.inputs[index('color')].source;
  set(
    `m.baseColor = ${!channels.has('baseColor') ? 'vec4(1.0)' : color && source ? toVec4(localOf(ctx, source.node, source.output), source.type) : expr('color')};`,
  );
  set(`m.roughness = ${channels.has('roughness') ? `clamp(${expr('roughness')}, 0.0, 1.0)` : '1.0'};`);
  set(`m.metallic = ${channels.has('metallic') ? `clamp(${expr('metallic')}, 0.0, 1.0)` : '0.0'};`);
  set(`m.occlusion = ${channels.has('occlusion') ? `clamp(${expr('occlusion')}, 0.0, 1.0)` : '1.0'};`);
  set(`m.emission = ${channels.has('emission') ? `max(${expr('emission')}, vec3(0.0))` : 'vec3(0.0)'};`);
  set(`m.opacity = ${channels.has('opacity') ? `clamp(${expr('opacity')}, 0.0, 1.0)` : '1.0'};`);
  set(`m.height = ${channels.has('height') ? expr('height') : '0.0'};`);
  set(`m.bumpStrength = ${options.bumpByCaller && channels.has('normal') ? expr('bump_strength') : '0.0'};`);
  if (channels.has('normal')) {
    set('mat3 frame = tg_tangentFrame(n);');
    set("// The normal input as a surface gradient: n' ~ x t + y b + z n = z (n - sg).");
    set(`vec3 nt = ${expr('normal')};`);
    set('vec3 sg = -(nt.x * frame[0] + nt.y * frame[1]) / max(nt.z, 1e-3);');
    if (bumped && options.tangents) {
      // The tangential gradient straight from differences along t and b (orthonormal, both
      // perpendicular to n): four heights instead of six, the same vector as projecting g.
      set('vec3 p0 = tg_p;');
      set(`float e = max(${BUMP_STEP} * tg_footprint(p0), ${BUMP_FLOOR});`);
      set('tg_p = p0 + e * frame[0]; float ht1 = tg_height();');
      set('tg_p = p0 - e * frame[0]; float ht0 = tg_height();');
      set('tg_p = p0 + e * frame[1]; float hb1 = tg_height();');
      set('tg_p = p0 - e * frame[1]; float hb0 = tg_height();');
      set('tg_p = p0;');
      set(`sg += ${expr('bump_strength')} * ((ht1 - ht0) * frame[0] + (hb1 - hb0) * frame[1]) / (2.0 * e);`);
    } else if (bumped) {
      set('vec3 p0 = tg_p;');
      set(`float e = max(${BUMP_STEP} * tg_footprint(p0), ${BUMP_FLOOR});`);
      set('tg_p = p0 + vec3(e, 0.0, 0.0); float hx1 = tg_height();');
      set('tg_p = p0 - vec3(e, 0.0, 0.0); float hx0 = tg_height();');
      set('tg_p = p0 + vec3(0.0, e, 0.0); float hy1 = tg_height();');
      set('tg_p = p0 - vec3(0.0, e, 0.0); float hy0 = tg_height();');
      if (options.planar) set('float hz1 = 0.0, hz0 = 0.0;');
      else {
        set('tg_p = p0 + vec3(0.0, 0.0, e); float hz1 = tg_height();');
        set('tg_p = p0 - vec3(0.0, 0.0, e); float hz0 = tg_height();');
      }
      set('tg_p = p0;');
      set('vec3 g = vec3(hx1 - hx0, hy1 - hy0, hz1 - hz0) / (2.0 * e);');
      set(`sg += ${expr('bump_strength')} * (g - dot(g, n) * n);`);
    }
    set('m.normal = normalize(n - sg);');
    set('m.tangentNormal = normalize(transpose(frame) * m.normal);');
  } else {
    set('m.normal = n;');
    set('m.tangentNormal = vec3(0.0, 0.0, 1.0);');
  }
  set('return m;');
  entry.push('}');
  if (c.diagnostics.some((d) => d.severity === 'error')) return failed(c);
  const { source: text, nodeLines } = assemble(
    c,
    options.tangents ? TANGENT_HEADER : MATERIAL_HEADER,
    { lines: entry, ranges },
    [],
  );
  return { source: text, uniforms: c.uniforms, nodeLines, diagnostics: c.diagnostics };
}

const UV_READ = /\btg_uv\b/g;
const HEADER_UV_READS = MATERIAL_HEADER.join('\n').match(UV_READ)?.length ?? 0;

/**
 * Whether the height reads uv (a UV node, or an unconnected uv input, upstream of it). The
 * exact bump ignores it (uv does not change at the offset points); a gradient taken between
 * neighbouring texels would not, so such a graph's export keeps the exact bump.
 */
export function heightReadsUv(doc: GraphDocument): boolean {
  const { source } = compileMaterial(doc, { channels: ['height'] });
  return (source.match(UV_READ)?.length ?? 0) > HEADER_UV_READS;
}

/** Whether the graph's Output node uses any material input (connected, or set away from its default). */
export function usesMaterialInputs(doc: GraphDocument): boolean {
  const output = doc.nodes.find((n) => n.type === 'output/surface');
  if (!output) return false;
  if (doc.edges.some((e) => e.to.node === output.id && MATERIAL_PORTS.includes(e.to.port))) return true;
  return MATERIAL_PORTS.some((p) => Object.prototype.hasOwnProperty.call(output.params, p));
}
