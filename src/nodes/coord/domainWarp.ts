import type { NodeDefinition } from '../types';

/** p displaced by a noise vector. */
const domainWarp: NodeDefinition = {
  type: 'coord/domain_warp',
  title: 'Domain Warp',
  category: 'coord',
  description:
    'Displaces the coordinates by a vector of noise, p + amount * noise(p * frequency), so the texture fed with them bends and flows.',
  keywords: ['distort', 'distortion', 'warp', 'displace', 'perturb', 'turbulence', 'flow', 'noise'],
  reference: 'Ebert et al., Texturing and Modeling: A Procedural Approach, ch. 2; Quilez, "Domain warping"',
  shader: 'coord/domain_warp',
  inputs: {
    p: {
      default: [0, 0, 0],
      widget: 'vector',
      implicit: 'position',
      description: 'The point to evaluate at: connect a Position or UV. Unconnected, it is the texture position.',
    },
    amount: { default: 0.25, widget: 'slider', softMin: 0, softMax: 2 },
    frequency: { default: 2, widget: 'slider', softMin: 0, softMax: 10 },
  },
  settings: [
    {
      name: 'noise',
      label: 'Noise',
      default: 'perlin',
      options: [
        { value: 'perlin', label: 'Perlin', bind: { warp_noise: 'perlin3' } },
        { value: 'simplex', label: 'Simplex', bind: { warp_noise: 'simplex3' } },
      ],
    },
  ],
};
export default domainWarp;
