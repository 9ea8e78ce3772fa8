import type { NodeDefinition } from '../types';

/** 3D simplex noise, equal to Gustavson's SimplexNoise.java. */
const simplex3: NodeDefinition = {
  type: 'noise/simplex3',
  title: 'Simplex Noise 3D',
  category: 'noise',
  description:
    "Perlin's simplex noise of a 3D point (a tetrahedral lattice): fewer directional artefacts than noise on a cube lattice. Range [-1, 1].",
  keywords: ['simplex', 'gradient noise', 'perlin', 'gustavson', '3d', 'solid noise', 'random'],
  reference:
    'S. Gustavson, SimplexNoise.java (2012) and "Simplex noise demystified" (2005), after K. Perlin, "Noise hardware" (2001)',
  shader: 'noise/simplex3',
  previewRange: [-1, 1],
  inputs: {
    p: {
      default: [0, 0, 0],
      widget: 'vector',
      implicit: 'position',
      description:
        'The point to evaluate at: connect a Position (scaled for smaller features). Unconnected, it is the texture position.',
    },
  },
};
export default simplex3;
