import type { NodeDefinition } from '../types';

/** 2D simplex noise, equal to Gustavson's SimplexNoise.java. */
const simplex2: NodeDefinition = {
  type: 'noise/simplex2',
  title: 'Simplex Noise 2D',
  category: 'noise',
  description:
    "Perlin's simplex noise of a 2D point (a triangle lattice): fewer directional artefacts than noise on a cube lattice. Range [-1, 1].",
  keywords: ['simplex', 'gradient noise', 'perlin', 'gustavson', '2d', 'uv', 'random'],
  reference:
    'S. Gustavson, SimplexNoise.java (2012) and "Simplex noise demystified" (2005), after K. Perlin, "Noise hardware" (2001)',
  shader: 'noise/simplex2',
  previewRange: [-1, 1],
  inputs: {
    p: {
      default: [0, 0],
      widget: 'vector',
      implicit: 'position',
      description:
        'The point to evaluate at: connect a UV or Position (its x and y are used). Unconnected, it is the texture position.',
    },
  },
};
export default simplex2;
