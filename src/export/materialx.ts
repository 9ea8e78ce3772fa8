/**
 * A MaterialX document (1.39) beside a texture set: image nodes reading the set's maps
 * (colour maps as srgb_texture, data maps linear) wired into the standard library's
 * `gltf_pbr` surface shader and a `surfacematerial`, so MaterialX hosts (Houdini, Maya,
 * USD pipelines) load the material in one step. The height map has no gltf_pbr input and
 * is left out; the normal map goes through `normalmap` (DirectX maps flipped back first).
 */
import type { PresetFile } from './presets';
import { fileName } from './presets';

const xml = (s: string) => s.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;').replace(/>/g, '&gt;');

/** gltf_pbr inputs and the nodegraph output feeding each. */
type Wire = readonly [input: string, type: 'color3' | 'float' | 'vector3', output: string];

/** The .mtlx text for a set named `name` made of `files`. */
export function materialxDocument(name: string, files: readonly PresetFile[]): string {
  const nodes: string[] = [];
  const outputs: string[] = [];
  const wires: Wire[] = [];
  const image = (id: string, file: string, type: string, srgb: boolean) =>
    nodes.push(
      `    <image name="${id}" type="${type}">`,
      `      <input name="file" type="filename" value="${xml(file)}"${srgb ? ' colorspace="srgb_texture"' : ''} />`,
      '    </image>',
    );
  const extract = (id: string, from: string, fromType: string, index: number) =>
    nodes.push(
      `    <extract name="${id}" type="float">`,
      `      <input name="in" type="${fromType}" nodename="${from}" />`,
      `      <input name="index" type="integer" value="${index}" />`,
      '    </extract>',
    );
  const out = (input: string, type: Wire[1], node: string) => {
    outputs.push(`    <output name="${input}_output" type="${type}" nodename="${node}" />`);
    wires.push([input, type, `${input}_output`]);
  };
  for (const f of files) {
    const file = fileName(f.file, name);
    switch (f.map) {
      case 'baseColor':
        image('base_color_image', file, 'color4', true);
        nodes.push(
          '    <convert name="base_color" type="color3">',
          '      <input name="in" type="color4" nodename="base_color_image" />',
          '    </convert>',
        );
        extract('alpha', 'base_color_image', 'color4', 3);
        out('base_color', 'color3', 'base_color');
        out('alpha', 'float', 'alpha');
        break;
      case 'baseColorRgb':
        image('base_color', file, 'color3', true);
        out('base_color', 'color3', 'base_color');
        break;
      case 'orm':
        image('orm_image', file, 'vector3', false);
        extract('occlusion', 'orm_image', 'vector3', 0);
        extract('roughness', 'orm_image', 'vector3', 1);
        extract('metallic', 'orm_image', 'vector3', 2);
        out('occlusion', 'float', 'occlusion');
        out('roughness', 'float', 'roughness');
        out('metallic', 'float', 'metallic');
        break;
      case 'metallicSmoothness':
        image('metallic_smoothness_image', file, 'vector4', false);
        extract('metallic', 'metallic_smoothness_image', 'vector4', 0);
        extract('smoothness', 'metallic_smoothness_image', 'vector4', 3);
        nodes.push(
          '    <subtract name="roughness" type="float">',
          '      <input name="in1" type="float" value="1.0" />',
          '      <input name="in2" type="float" nodename="smoothness" />',
          '    </subtract>',
        );
        out('metallic', 'float', 'metallic');
        out('roughness', 'float', 'roughness');
        break;
      case 'roughness':
      case 'metallic':
      case 'occlusion':
        image(f.map, file, 'float', false);
        out(f.map, 'float', f.map);
        break;
      case 'opacity':
        image('alpha', file, 'float', false);
        out('alpha', 'float', 'alpha');
        break;
      case 'normalOpenGL':
      case 'normalDirectX': {
        image('normal_image', file, 'vector3', false);
        let source = 'normal_image';
        if (f.map === 'normalDirectX') {
          // DirectX stores -Y: g' = 1 - g turns it into the OpenGL map normalmap reads.
          nodes.push(
            '    <multiply name="normal_flip" type="vector3">',
            '      <input name="in1" type="vector3" nodename="normal_image" />',
            '      <input name="in2" type="vector3" value="1.0, -1.0, 1.0" />',
            '    </multiply>',
          );
          nodes.push(
            '    <add name="normal_opengl" type="vector3">',
            '      <input name="in1" type="vector3" nodename="normal_flip" />',
            '      <input name="in2" type="vector3" value="0.0, 1.0, 0.0" />',
            '    </add>',
          );
          source = 'normal_opengl';
        }
        nodes.push(
          '    <normalmap name="normal" type="vector3">',
          `      <input name="in" type="vector3" nodename="${source}" />`,
          '    </normalmap>',
        );
        out('normal', 'vector3', 'normal');
        break;
      }
      case 'emission':
        image('emissive', file, 'color3', true);
        out('emissive', 'color3', 'emissive');
        break;
      case 'height':
        break; // gltf_pbr has no height or displacement input
    }
  }
  const id = name.replace(/[^A-Za-z0-9_]/g, '_'); // MaterialX names are identifiers
  const graph = `NG_${id}`;
  return [
    '<?xml version="1.0"?>',
    '<materialx version="1.39" colorspace="lin_rec709">',
    `  <nodegraph name="${xml(graph)}">`,
    ...nodes,
    ...outputs,
    '  </nodegraph>',
    `  <gltf_pbr name="${xml(`SR_${id}`)}" type="surfaceshader">`,
    ...wires.map(
      ([input, type, output]) =>
        `    <input name="${input}" type="${type}" nodegraph="${xml(graph)}" output="${output}" />`,
    ),
    '  </gltf_pbr>',
    `  <surfacematerial name="${xml(`M_${id}`)}" type="material">`,
    `    <input name="surfaceshader" type="surfaceshader" nodename="${xml(`SR_${id}`)}" />`,
    '  </surfacematerial>',
    '</materialx>',
    '',
  ].join('\n');
}
