import { availableParallelism } from 'node:os';
import { defineConfig } from 'vitest/config';
import SlowFirstSequencer from './tests/support/slow-first-sequencer.ts';

export default defineConfig({
  test: {
    // Unit tests sit beside the code; the property tests, test support and the benchmark's own tests in tests/.
    include: ['src/**/*.test.ts', 'tests/**/*.test.ts', 'scripts/**/*.test.ts', 'build/**/*.test.ts'],
    environment: 'node',
    testTimeout: 60_000,
    // fast-check's seed fixed per test (random only under VL_FULL=1): tests/support/fixed-seeds.ts.
    setupFiles: ['tests/support/fixed-seeds.ts'],
    // The CLI's bundle, built once before any test runs the CLI (a fresh clone has none).
    globalSetup: ['tests/support/cli-bundle-setup.ts'],
    // One worker per core (vitest's default keeps one core free, which on CI's two cores runs the unit phase on
    // one), the longest files first so neither worker idles at the end.
    maxWorkers: Math.max(2, availableParallelism()),
    sequence: { sequencer: SlowFirstSequencer },
  },
});
