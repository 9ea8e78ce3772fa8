/**
 * Golden images of every example graph and every library node, rendered by Mesa
 * (docs/architecture.md, "Golden images"). Never writes goldens: on a failure the actual, expected
 * and diff images land in test-results/golden/; review them, then `npm run golden:update`
 * rewrites only the failing or missing goldens.
 */
import { afterAll, describe, expect, it } from 'vitest';
import { runGolden } from '../../src/node/golden';
import { graphCases, libraryCases } from '../../src/node/goldenCases';
import { libraryNodes } from '../../src/nodes/library';
import { closeSharedDevice } from '../../src/node/sharedDevice';
import { existsSync, readdirSync, readFileSync } from 'node:fs';

const DIR = 'test/golden';
const EXAMPLES = 'public/examples';
const cases = [...(await graphCases(EXAMPLES, 'example-')), ...libraryCases()];

afterAll(() => closeSharedDevice());

describe('golden images (mesa-llvmpipe)', () => {
  it('covers every example graph and every library node', () => {
    const examples = existsSync(EXAMPLES) ? readdirSync(EXAMPLES).filter((f) => f.endsWith('.json') && !Array.isArray(JSON.parse(readFileSync(`${EXAMPLES}/${f}`, 'utf8')))) : [];
    expect(cases.filter((c) => c.name.startsWith('example-')).length).toBe(examples.length * 2);
    expect(cases.filter((c) => c.name.startsWith('node-')).length).toBe(libraryNodes.length - 1);
  });

  it.each(cases.map((c) => [c.name, c] as const))('%s', async (_name, c) => {
    const [result] = await runGolden([c], { dir: DIR });
    expect(result.status, result.message).toBe('pass');
  });
});
