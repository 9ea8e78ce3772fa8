import type { NodeDefinition } from '../types';

/** Worley's cellular noise in 3D: F1, F2 and F2 - F1. */
const cellular3: NodeDefinition = {
  type: 'noise/cellular3',
  title: 'Cellular Noise 3D',
  category: 'noise',
  description:
    'Worley noise: distances to the nearest (f1) and second-nearest (f2) of random feature points, one per cell, f2 - f1 (cell borders), and cell_random, a random value in [0, 1) per cell (one shade per stone or tile: feed it a colour ramp): cells, stones, scales, mosaics. The distance setting measures them Euclidean (round cells), Manhattan (diamonds) or Chebyshev (squares). Euclidean f1 in [0, about 1.2], f2 in [0, about 1.3] for jitter 1.',
  keywords: [
    'worley',
    'cellular',
    'voronoi',
    'cells',
    'f1',
    'f2',
    'stones',
    'scales',
    'crackle',
    'manhattan',
    'chebyshev',
    'taxicab',
    'distance metric',
    'mosaic',
    'random colour',
    'cell colour',
  ],
  reference: 'S. Worley, "A Cellular Texture Basis Function", SIGGRAPH 1996',
  shader: 'noise/cellular3',
  settings: [
    {
      name: 'distance',
      label: 'Distance',
      default: 'euclidean',
      options: [
        {
          value: 'euclidean',
          label: 'Euclidean (round cells)',
          bind: { cellular_metric: 'cellular_euclidean', cellular_reach: 'cellular_reach_1' },
        },
        {
          value: 'manhattan',
          label: 'Manhattan (diamonds)',
          bind: { cellular_metric: 'cellular_manhattan', cellular_reach: 'cellular_reach_2' },
        },
        {
          value: 'chebyshev',
          label: 'Chebyshev (squares)',
          bind: { cellular_metric: 'cellular_chebyshev', cellular_reach: 'cellular_reach_1' },
        },
      ],
    },
  ],
  inputs: {
    p: {
      default: [0, 0, 0],
      widget: 'vector',
      implicit: 'position',
      description:
        'The point to evaluate at: connect a Position (scaled for smaller features). Unconnected, it is the texture position.',
    },
    jitter: {
      default: 1,
      min: 0,
      max: 1,
      widget: 'slider',
      description: 'How far feature points stray from the cell centres: 0 is a regular grid.',
    },
  },
};
export default cellular3;
