import type { NodeDefinition } from '../types';

/** The graph output: what the preview shows, the CLI renders and texture sets export. */
const surface: NodeDefinition = {
  type: 'output/surface',
  title: 'Output',
  category: 'output',
  description:
    'The material: a base colour (what the 2D view shows), the glTF metallic-roughness channels, a tangent-space normal, a bump height, and a displacement along the normal for 3D previews.',
  keywords: [
    'result',
    'material',
    'final',
    'pbr',
    'roughness',
    'metallic',
    'normal map',
    'bump',
    'height',
    'occlusion',
    'emission',
    'opacity',
  ],
  shader: 'output/surface',
  inputs: {
    color: {
      default: [0, 0, 0, 1],
      widget: 'color',
      description: 'Base colour, sRGB-encoded as shown; alpha multiplies opacity.',
    },
    roughness: {
      default: 1,
      min: 0,
      max: 1,
      widget: 'slider',
      description: 'Perceptual roughness (glTF): 0 mirror, 1 matte.',
    },
    metallic: {
      default: 0,
      min: 0,
      max: 1,
      widget: 'slider',
      description: '0 dielectric, 1 metal (the base colour becomes the reflection colour).',
    },
    normal: {
      default: [0, 0, 1],
      widget: 'vector',
      description: 'Tangent-space unit normal: x along u, y along v, z out of the surface.',
    },
    height: {
      default: 0,
      widget: 'slider',
      softMin: 0,
      softMax: 1,
      description:
        'Bump height; its 3D gradient, times bump_strength, bends the shading normal. Exported as the height map.',
    },
    bump_strength: {
      default: 0.1,
      widget: 'slider',
      softMin: 0,
      softMax: 1,
      description: 'Height to relief in texture-space units.',
    },
    occlusion: { default: 1, min: 0, max: 1, widget: 'slider', description: 'Ambient occlusion: 1 fully lit.' },
    emission: { default: [0, 0, 0], widget: 'color', description: 'Emitted colour, sRGB-encoded.' },
    opacity: { default: 1, min: 0, max: 1, widget: 'slider', description: "1 opaque; the base colour map's alpha." },
    displacement: { default: 0, widget: 'slider', softMin: -1, softMax: 1 },
  },
};
export default surface;
