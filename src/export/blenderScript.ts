/**
 * The Blender preset's Python script: run in Blender (Scripting workspace, or
 * `blender --python FILE`) beside the maps, it builds a Principled BSDF material from them
 * with each image's colour space set (sRGB for colours, Non-Color for data).
 */
import type { PresetFile } from './presets';
import { fileName } from './presets';

/** Principled BSDF wiring per map: Python lines using `img` (the image node) and `bsdf`. */
const WIRING: Partial<Record<PresetFile['map'], { readonly color: boolean; readonly lines: readonly string[] }>> = {
  baseColor: {
    color: true,
    lines: [
      "links.new(img.outputs['Color'], bsdf.inputs['Base Color'])",
      "links.new(img.outputs['Alpha'], bsdf.inputs['Alpha'])",
    ],
  },
  roughness: { color: false, lines: ["links.new(img.outputs['Color'], bsdf.inputs['Roughness'])"] },
  metallic: { color: false, lines: ["links.new(img.outputs['Color'], bsdf.inputs['Metallic'])"] },
  normalOpenGL: {
    color: false,
    lines: [
      "nmap = nodes.new('ShaderNodeNormalMap')",
      'nmap.location = (-300, -500)',
      "links.new(img.outputs['Color'], nmap.inputs['Color'])",
      "links.new(nmap.outputs['Normal'], bsdf.inputs['Normal'])",
    ],
  },
  height: {
    color: false,
    lines: [
      "disp = nodes.new('ShaderNodeDisplacement')",
      'disp.location = (300, -500)',
      "disp.inputs['Scale'].default_value = DISPLACEMENT_SCALE",
      "disp.inputs['Midlevel'].default_value = 0.0",
      "links.new(img.outputs['Color'], disp.inputs['Height'])",
      "links.new(disp.outputs['Displacement'], out.inputs['Displacement'])",
    ],
  },
  emission: {
    color: true,
    lines: [
      "emission = bsdf.inputs.get('Emission Color') or bsdf.inputs['Emission']",
      "links.new(img.outputs['Color'], emission)",
      "if 'Emission Strength' in bsdf.inputs: bsdf.inputs['Emission Strength'].default_value = 1.0",
    ],
  },
};

/** The script for `files` (a preset's files) named for the set `name`. */
export function blenderScript(name: string, files: readonly PresetFile[], displacementScale: number): string {
  const lines = [
    '# Builds the texgraph material "' + name + '" from the maps beside this script (Blender 3.x and 4.x).',
    'import os',
    'import bpy',
    '',
    'HERE = os.path.dirname(os.path.abspath(__file__))',
    `DISPLACEMENT_SCALE = ${displacementScale}`,
    `mat = bpy.data.materials.new(${JSON.stringify(name)})`,
    'mat.use_nodes = True',
    'nodes = mat.node_tree.nodes',
    'links = mat.node_tree.links',
    "bsdf = nodes.get('Principled BSDF')",
    "out = nodes.get('Material Output')",
    '',
    'def image(file, color, y):',
    "    node = nodes.new('ShaderNodeTexImage')",
    '    node.image = bpy.data.images.load(os.path.join(HERE, file))',
    "    node.image.colorspace_settings.name = 'sRGB' if color else 'Non-Color'",
    '    node.location = (-700, y)',
    '    return node',
    '',
  ];
  files.forEach((f, i) => {
    const wiring = WIRING[f.map];
    if (!wiring) return;
    lines.push(
      `img = image(${JSON.stringify(fileName(f.file, name))}, ${wiring.color ? 'True' : 'False'}, ${-300 * i})`,
      ...wiring.lines,
      '',
    );
  });
  lines.push(
    "if hasattr(mat, 'blend_method'): mat.blend_method = 'HASHED'",
    'obj = bpy.context.active_object',
    "if obj is not None and obj.type == 'MESH':",
    '    obj.data.materials.clear()',
    '    obj.data.materials.append(mat)',
    `print('texgraph: built material', mat.name)`,
    '',
  );
  return lines.join('\n');
}
