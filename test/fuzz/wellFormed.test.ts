// Random well-formed graphs over the whole node library compile without errors, pass
// glslangValidator and render through Mesa (arbitraries/wellFormedGraph.ts says what is
// drawn). The cases are compiled in a fast-check run, then validated in batches (many
// shaders per glslangValidator process) and rendered; a failure in the batch is shrunk
// by replaying its case with the full check, and saved as a fixture that is replayed
// from then on.
import fc from 'fast-check';
import { afterAll, describe, expect, it } from 'vitest';
import { canConvert } from '../../src/graph/conversions';
import { resolvePorts } from '../../src/compiler/resolvePorts';
import type { GraphDocument, NodeInstance, PortType, Scope } from '../../src/graph/types';
import { libraryNodes } from '../../src/nodes/library';
import { validateGlslBatch } from '../../src/node/glslang';
import { closeSharedDevice } from '../../src/node/sharedDevice';
import {
  buildGraph,
  graphPlanArb,
  newCoverage,
  PLAIN_STRINGS,
  type BuiltGraph,
  type GraphPlan,
} from './arbitraries/wellFormedGraph';
import { checkDocument, compileChecked, renderChecked, validateChecked, type CompiledShader } from './checkGraph';
import { loadFixtures, saveFixture } from './fixtures';
import { fuzzRuns, fuzzSeed, fuzzTimeout } from './fuzzConfig';

const RUNS = fuzzRuns(1000);
/** Every case compiles and validates; every RENDER_EVERY-th renders (half by default: a render is an LLVM compile, ~0.1 s on llvmpipe; FUZZ_RENDER_EVERY=1 renders all). */
const RENDER_EVERY = Number(process.env.FUZZ_RENDER_EVERY ?? 2);
const SUITE = 'wellformed';
/** Plans built for the coverage check: three times what a default run draws, for margin when the library grows. */
const COVERAGE_PLANS = 3000;
const SHRINK_SECONDS = Number(process.env.FUZZ_SHRINK_SECONDS ?? 60);

afterAll(() => closeSharedDevice());

/** Checks that each code node's ports are the generated signature's. */
function checkCodePorts(built: BuiltGraph): void {
  const scopes: [Scope, readonly NodeInstance[]][] = [
    [{ kind: 'root' }, built.doc.nodes],
    ...Object.values(built.doc.groups).map((g): [Scope, readonly NodeInstance[]] => [
      { kind: 'group', id: g.id },
      g.nodes,
    ]),
  ];
  for (const { node: id, expected } of built.code) {
    const [scope, nodes] = scopes.find(([, ns]) => ns.some((n) => n.id === id))!;
    const r = resolvePorts(
      nodes.find((n) => n.id === id)!,
      built.doc,
      scope,
    );
    if (!r.ok)
      throw new Error(
        `code node ${id}: ports do not resolve: ${r.problems.map((p) => p.message).join('; ')}\n${expected.code}`,
      );
    const got = (ps: readonly { name: string; type: string }[]) => ps.map((p) => `${p.name}:${p.type}`).join(', ');
    if (got(r.ports.inputs) !== got(expected.inputs) || got(r.ports.outputs) !== got(expected.outputs)) {
      throw new Error(
        `code node ${id}: ports ${got(r.ports.inputs)} -> ${got(r.ports.outputs)}, expected ${got(expected.inputs)} -> ${got(expected.outputs)}\n${expected.code}`,
      );
    }
  }
}

function compilePlan(plan: GraphPlan): { built: BuiltGraph; shaders: CompiledShader[] } {
  const built = buildGraph(plan);
  checkCodePorts(built);
  return { built, shaders: compileChecked(built.doc) };
}

/** The shape case `index` renders on. */
const shapeOf = (index: number) => (index % 2 ? 'sphere' : 'slice');

/** Shrinks the failing case `index` of the run with the full check, saves it and returns the failure text. */
async function shrinkAndSave(seed: number, index: number, stage: 'glslangValidator' | 'render'): Promise<string> {
  const details = await fc.check(
    fc.asyncProperty(graphPlanArb(), async (plan) => {
      const { built, shaders } = compilePlan(plan);
      // Only the failing stage's check: rendering every shrink step costs an LLVM compile.
      if (stage === 'render') await renderChecked(built.doc, shapeOf(index));
      else await validateChecked(shaders);
    }),
    // Shrinking stops after SHRINK_SECONDS with the smallest failing case found so far.
    {
      seed,
      numRuns: RUNS,
      path: String(index),
      interruptAfterTimeLimit: SHRINK_SECONDS * 1000,
      markInterruptAsFailure: false,
    },
  );
  if (!details.failed || !details.counterexample)
    return `${stage} failure in case ${index} (seed ${seed}) did not reproduce on replay`;
  return save(
    details.counterexample[0],
    seed,
    details.counterexamplePath ?? String(index),
    describeError(details.errorInstance),
  );
}

function describeError(error: unknown): string {
  return error instanceof Error ? error.message : String(error);
}

function save(plan: GraphPlan, seed: number, path: string, failure: string): string {
  const doc = buildGraph(plan).doc;
  const name = saveFixture({ suite: SUITE, failure: failure.slice(0, 4000), seed, path, input: doc });
  return `${failure.slice(0, 3000)}\nseed ${seed}, path ${path}; shrunk case saved as test/fuzz/fixtures/${name}`;
}

describe('random well-formed graphs', () => {
  it(
    `${RUNS} graphs compile without errors, pass glslangValidator and render through Mesa`,
    async () => {
      const seed = fuzzSeed();
      // Documents are kept only for the cases that render (10,000 runs hold 40,000 sources already).
      const cases: { doc: GraphDocument | null; shaders: CompiledShader[] }[] = [];
      const t0 = performance.now();
      let collecting = true;
      const compiled = fc.check(
        fc.property(graphPlanArb(), (plan) => {
          const { built, shaders } = compilePlan(plan);
          if (collecting) cases.push({ doc: cases.length % RENDER_EVERY === 0 ? built.doc : null, shaders });
        }),
        { seed, numRuns: RUNS },
      );
      collecting = false;
      if (compiled.failed)
        expect.fail(
          save(
            compiled.counterexample![0],
            seed,
            compiled.counterexamplePath ?? '',
            describeError(compiled.errorInstance),
          ),
        );
      const t1 = performance.now();

      const all = cases.flatMap((c, index) => c.shaders.map((s) => ({ ...s, index })));
      const verdicts = await validateGlslBatch(all);
      const bad = verdicts.findIndex((v) => !v.ok);
      if (bad >= 0) expect.fail(await shrinkAndSave(seed, all[bad].index, 'glslangValidator'));
      const t2 = performance.now();

      let rendered = 0;
      for (let index = 0; index < cases.length; index += RENDER_EVERY) {
        try {
          await renderChecked(cases[index].doc as GraphDocument, shapeOf(index));
        } catch {
          expect.fail(await shrinkAndSave(seed, index, 'render'));
        }
        rendered++;
      }
      const t3 = performance.now();
      console.log(
        `well-formed fuzz: ${cases.length} graphs (seed ${seed}), ${all.length} shaders; compile ${((t1 - t0) / 1000).toFixed(1)} s, ` +
          `glslangValidator ${((t2 - t1) / 1000).toFixed(1)} s, ${rendered} renders ${((t3 - t2) / 1000).toFixed(1)} s`,
      );
    },
    fuzzTimeout(200_000),
  );
});

// What the generator reaches is a property of the generator, not of one run: a random
// seed misses a rare setting option now and then, so coverage is checked on a fixed seed
// (building is cheap; nothing is compiled).
describe('the well-formed generator', () => {
  it('reaches every library type, setting option and conversion, code nodes, groups and nesting depth 3', () => {
    const coverage = newCoverage();
    for (const plan of fc.sample(graphPlanArb(), { seed: 20261212, numRuns: COVERAGE_PLANS }))
      buildGraph(plan, PLAIN_STRINGS, coverage);
    const missing = libraryNodes.map((d) => d.type).filter((t) => !coverage.types.has(t));
    expect(missing, 'library types never drawn').toEqual([]);
    for (const t of ['code', 'group']) expect(coverage.types.has(t), t).toBe(true);
    const options = libraryNodes.flatMap((d) =>
      (d.settings ?? []).flatMap((s) => s.options.map((o) => `${d.type}:${s.name}=${o.value}`)),
    );
    expect(
      options.filter((o) => !coverage.settings.has(o)),
      'setting options never drawn',
    ).toEqual([]);
    const types: PortType[] = ['float', 'vec2', 'vec3', 'vec4', 'int', 'bool'];
    const allowed = types.flatMap((a) => types.filter((b) => canConvert(a, b)).map((b) => `${a}->${b}`));
    expect(
      allowed.filter((c) => !coverage.conversions.has(c)),
      'conversions never wired',
    ).toEqual([]);
    expect(coverage.maxDepth).toBe(3);
  });
});

describe('well-formed regression fixtures', () => {
  const fixtures = loadFixtures(SUITE);
  it('are loaded', () => expect(Array.isArray(fixtures)).toBe(true));
  fixtures.forEach(({ name, fixture }, i) => {
    const run = () => checkDocument(fixture.input as GraphDocument, shapeOf(i));
    if (fixture.knownBug) it.fails(`${name} (known bug: ${fixture.knownBug})`, run, 60_000);
    else it(name, run, 60_000);
  });
});
