import type { SettingSpec } from '../types';

/**
 * The basis noise of a fractal sum: binds `basis_noise` in fbm/turbulence/ridged to one
 * of the shaders/fractal/basis_* adapters, which all take (vec4 q, vec3 period), and
 * `basis_stats` to its measured statistics (basis_*_stats: mean, mean |n|, mean n^2),
 * which filtering fades dropped octaves to, and `basis_filter` to its measured share kept
 * by a pixel's box filter (basis_*_filter), which filtering scales each octave by.
 */
export const basisSetting: SettingSpec = {
  name: 'basis',
  label: 'Basis noise',
  default: 'perlin3',
  options: [
    {
      value: 'perlin3',
      label: 'Perlin 3D',
      bind: { basis_noise: 'basis_perlin3', basis_stats: 'basis_perlin3_stats', basis_filter: 'basis_perlin3_filter' },
    },
    {
      value: 'perlin2',
      label: 'Perlin 2D',
      bind: { basis_noise: 'basis_perlin2', basis_stats: 'basis_perlin2_stats', basis_filter: 'basis_perlin2_filter' },
    },
    {
      value: 'perlin4',
      label: 'Perlin 4D (uses w)',
      bind: { basis_noise: 'basis_perlin4', basis_stats: 'basis_perlin4_stats', basis_filter: 'basis_perlin4_filter' },
    },
    {
      value: 'perlin3_periodic',
      label: 'Tileable Perlin (uses period)',
      bind: {
        basis_noise: 'basis_perlin3_periodic',
        basis_stats: 'basis_perlin3_periodic_stats',
        basis_filter: 'basis_perlin3_periodic_filter',
      },
    },
    {
      value: 'simplex3',
      label: 'Simplex 3D',
      bind: {
        basis_noise: 'basis_simplex3',
        basis_stats: 'basis_simplex3_stats',
        basis_filter: 'basis_simplex3_filter',
      },
    },
    {
      value: 'simplex2',
      label: 'Simplex 2D',
      bind: {
        basis_noise: 'basis_simplex2',
        basis_stats: 'basis_simplex2_stats',
        basis_filter: 'basis_simplex2_filter',
      },
    },
    {
      value: 'simplex4',
      label: 'Simplex 4D (uses w)',
      bind: {
        basis_noise: 'basis_simplex4',
        basis_stats: 'basis_simplex4_stats',
        basis_filter: 'basis_simplex4_filter',
      },
    },
    {
      value: 'value3',
      label: 'Value 3D',
      bind: { basis_noise: 'basis_value3', basis_stats: 'basis_value3_stats', basis_filter: 'basis_value3_filter' },
    },
    {
      value: 'cellular_f1',
      label: 'Cellular F1',
      bind: {
        basis_noise: 'basis_cellular_f1',
        basis_stats: 'basis_cellular_f1_stats',
        basis_filter: 'basis_cellular_f1_filter',
      },
    },
    {
      value: 'cellular_f2',
      label: 'Cellular F2',
      bind: {
        basis_noise: 'basis_cellular_f2',
        basis_stats: 'basis_cellular_f2_stats',
        basis_filter: 'basis_cellular_f2_filter',
      },
    },
    {
      value: 'cellular_f2_minus_f1',
      label: 'Cellular F2 - F1',
      bind: {
        basis_noise: 'basis_cellular_f2_minus_f1',
        basis_stats: 'basis_cellular_f2_minus_f1_stats',
        basis_filter: 'basis_cellular_f2_minus_f1_filter',
      },
    },
  ],
};
