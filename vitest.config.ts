import { availableParallelism } from 'node:os';
import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    include: ['test/**/*.test.ts'],
    testTimeout: 30_000,
    // One worker per core, where Vitest's default leaves one core free: many suites wait on
    // child processes (glslangValidator, the Mesa renderer, Chromium), and on two cores the
    // suite took 235 s with one worker against 138 s with two.
    maxWorkers: Math.max(1, availableParallelism()),
  },
});
