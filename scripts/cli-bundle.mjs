// The CLI's bundle (src/cli/main.ts → .cache/cli/main.mjs), built by scripts/ssr-bundle.mjs when stale. Used by
// scripts/sim.mjs, and by the unit tests' global setup, which builds it once before the test files that run the
// CLI start (each would otherwise build the same bundle at once in a fresh clone).
import { join } from 'node:path';
import { bundleOnce, root } from './ssr-bundle.mjs';

export const bundle = join(root, '.cache', 'cli', 'main.mjs');

export async function ensureBundle() {
  await bundleOnce('src/cli/main.ts', 'cli');
}
