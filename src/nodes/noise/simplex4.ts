import type { NodeDefinition } from '../types';

/** 4D simplex noise, equal to Gustavson's SimplexNoise.java. */
const simplex4: NodeDefinition = {
  type: 'noise/simplex4',
  title: 'Simplex Noise 4D',
  category: 'noise',
  description:
    "Perlin's simplex noise of a 3D point and a fourth coordinate w, e.g. time (a 4D simplex lattice): fewer directional artefacts than noise on a cube lattice. Range [-1, 1].",
  keywords: ['simplex', 'gradient noise', 'perlin', 'gustavson', '4d', 'animated', 'time', 'random'],
  reference:
    'S. Gustavson, SimplexNoise.java (2012) and "Simplex noise demystified" (2005), after K. Perlin, "Noise hardware" (2001)',
  shader: 'noise/simplex4',
  previewRange: [-1, 1],
  inputs: {
    p: {
      default: [0, 0, 0],
      widget: 'vector',
      implicit: 'position',
      description:
        'The point to evaluate at: connect a Position (scaled for smaller features). Unconnected, it is the texture position.',
    },
    w: {
      default: 0,
      widget: 'slider',
      softMin: 0,
      softMax: 10,
      description: 'Fourth coordinate: connect Time for noise that evolves.',
    },
  },
};
export default simplex4;
