import { describe, expect, it } from 'vitest';
import { cruise } from 'dependency-cruiser';
import { createRequire } from 'node:module';

const require = createRequire(import.meta.url);

describe('import rules (docs/architecture.md, "The layers")', () => {
  it('src/ follows graph <- nodes <- compiler <- render <- session <- editor <- app, and only node/ and cli/ touch the OS', async () => {
    const rules = require('../../.dependency-cruiser.cjs');
    const result = await cruise(['src'], { validate: true, ruleSet: rules, ...rules.options });
    if (typeof result.output === 'string') throw new Error(result.output);
    const violations = result.output.summary.violations.map((v) => `${v.rule.name}: ${v.from} -> ${v.to}`);
    expect(result.output.summary.totalCruised).toBeGreaterThan(50);
    expect(violations).toEqual([]);
  });
});
