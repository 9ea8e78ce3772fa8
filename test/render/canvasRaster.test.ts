import { describe, expect, it } from 'vitest';
import { canvasRasterFor, context2dSettings } from '../../src/render/canvasRaster';

describe('canvasRasterFor', () => {
  it('rasterizes on the CPU under software GPUs', () => {
    // the strings Chromium (ANGLE on SwiftShader), Mesa and Windows report
    expect(
      canvasRasterFor('ANGLE (Google, Vulkan 1.3.0 (SwiftShader Device (Subzero) (0x0000C0DE)), SwiftShader driver)'),
    ).toBe('cpu');
    expect(canvasRasterFor('llvmpipe (LLVM 15.0.6, 256 bits)')).toBe('cpu');
    expect(canvasRasterFor('softpipe')).toBe('cpu');
    expect(canvasRasterFor('ANGLE (Microsoft, Microsoft Basic Render Driver Direct3D11 vs_5_0 ps_5_0, D3D11)')).toBe(
      'cpu',
    );
  });

  it('leaves hardware GPUs and unknown renderers to the browser', () => {
    expect(canvasRasterFor('ANGLE (NVIDIA, NVIDIA GeForce RTX 3080 Direct3D11 vs_5_0 ps_5_0, D3D11)')).toBe('gpu');
    expect(canvasRasterFor('Apple M2')).toBe('gpu');
    expect(canvasRasterFor(undefined)).toBe('gpu');
    expect(canvasRasterFor('')).toBe('gpu');
  });

  it('asks for a CPU canvas with willReadFrequently', () => {
    expect(context2dSettings('cpu', false)).toEqual({ alpha: false, willReadFrequently: true });
    expect(context2dSettings('gpu')).toEqual({ alpha: true });
  });
});
