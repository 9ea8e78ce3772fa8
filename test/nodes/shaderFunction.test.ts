import { describe, expect, it } from 'vitest';
import { libraryNodes } from '../../src/nodes/library';
import { shaderFunctionName, shaderPathsByFunction } from '../../src/nodes/shaderFunction';
import { shaderSources } from '../../src/nodes/shaderSources.generated';
import { parseFunctions } from '../../src/nodes/signature';

describe('shader files and their functions', () => {
  it("names every library node type's GLSL file after the type (math/floor is shaders/math/floor.glsl)", () => {
    const misnamed = libraryNodes.filter((def) => def.shader !== def.type).map((d) => `${d.type} -> ${d.shader}`);
    expect(misnamed).toEqual([]);
  });

  it('finds the one function each file defines, as the GLSL parser reads it', () => {
    for (const path of Object.keys(shaderSources)) {
      const parsed = parseFunctions(shaderSources[path]);
      expect(parsed.ok, path).toBe(true);
      if (!parsed.ok) continue;
      const parserNames = new Set(parsed.functions.map((f) => f.name));
      expect([...parserNames], path).toEqual([shaderFunctionName(path)]);
      expect(shaderPathsByFunction().get(shaderFunctionName(path))).toBe(path);
    }
  });

  it('keeps function names that cannot be the type (a GLSL built-in) apart from the file name', () => {
    expect(shaderFunctionName('math/floor')).toBe('round_down');
    expect(shaderPathsByFunction().get('round_down')).toBe('math/floor');
    expect(shaderPathsByFunction().has('floor')).toBe(false);
  });

  it('says which file is unknown', () => {
    expect(() => shaderFunctionName('math/nope')).toThrow('no shader file shaders/math/nope.glsl');
  });
});
