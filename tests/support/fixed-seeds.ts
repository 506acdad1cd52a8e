/**
 * No dice in `npm test` (vitest setup file, see vitest.config.ts): before every test, fast-check's global seed
 * is set from the test's full name, so each property draws the same cases on every run and a failure is a
 * change's doing, not chance's. SEED_ROTATION changes them all at once — by a commit, never by a run.
 *   VL_FULL=1 (`npm run test:full`): a fresh random seed per test, for exploration (printed by check() in
 *   tests/properties/config.ts, and in fast-check's report of any failure).
 *   VL_SEED=<seed>: that seed for every test (replaying a printed failure).
 * A test that passes its own `seed` to fc.assert or fc.sample keeps it.
 */
import { beforeEach } from 'vitest';
import fc from 'fast-check';

/** Bump to draw a new fixed set of cases for every property (a deliberate, reviewed change). */
export const SEED_ROTATION = 1;

/** FNV-1a of the text: a stable 32-bit signed seed. */
export function fixedSeed(text: string): number {
  let h = 0x811c9dc5;
  for (let i = 0; i < text.length; i++) {
    h ^= text.charCodeAt(i);
    h = Math.imul(h, 0x01000193);
  }
  return h | 0;
}

/** The seed a test runs with: VL_SEED, a random one under VL_FULL=1, else the one fixed by its name. */
export function seedFor(testName: string): number {
  const forced = process.env.VL_SEED;
  if (forced !== undefined && forced !== '') return Number(forced);
  if (process.env.VL_FULL === '1') return (Math.random() * 2 ** 32) | 0;
  return fixedSeed(`${SEED_ROTATION}:${testName}`);
}

beforeEach((ctx) => {
  fc.configureGlobal({ ...fc.readConfigureGlobal(), seed: seedFor(ctx.task.fullName) });
});
