/**
 * Run sizes and the fast-check settings of the registry-generated property tests.
 *   npm test / npx vitest run tests/properties   a few hundred cases per model (the whole folder well under a minute)
 *   npm run test:full  (VL_FULL=1)                   at least 2 000 cases per property (about 10 × npm test's)
 *   VL_RUNS=<n>                                      n cases per property (e.g. a quick deeper look)
 *   VL_SEED=<seed> [VL_PATH=<path>]                  replay a failure (both are printed with it)
 *   VL_EXTREME=1                                     the extreme tier (down to the smallest subnormal)
 * Seeds are fixed per property in npm test (tests/support/fixed-seeds.ts: the same cases every run); only the
 * full run draws random ones, and prints each. A failure's message carries the seed, the path and the shrunk
 * counterexample.
 */
import fc from 'fast-check';
import { expect } from 'vitest';

export const FULL = process.env.VL_FULL === '1';

/**
 * Cases per property: `ordinary` in npm test, at least FULL_RUNS (or `full`) with VL_FULL=1, or VL_RUNS.
 * FULL_RUNS was 10 000: a run that took hours on the 2-core machines here (free's solve property alone 550 s
 * on a busy one) and so was never finished. 2 000, from fresh seeds each time, is about 10 × npm test's cases
 * (23 minutes here, beside another run); VL_RUNS goes deeper on purpose.
 */
export const FULL_RUNS = 2_000;
export function runs(ordinary: number, full = FULL_RUNS): number {
  const forced = Number(process.env.VL_RUNS);
  if (Number.isInteger(forced) && forced > 0) return forced;
  return FULL ? Math.max(FULL_RUNS, full) : ordinary;
}

/** The per-test timeout (ms): vitest's 60 s normally, two hours in the full run. */
export const TIMEOUT = FULL ? 2 * 3600_000 : 60_000;

function replay(): Pick<fc.Parameters<unknown>, 'seed' | 'path'> {
  const seed = process.env.VL_SEED;
  const path = process.env.VL_PATH;
  const out: Pick<fc.Parameters<unknown>, 'seed' | 'path'> = {};
  if (seed !== undefined && seed !== '') out.seed = Number(seed);
  if (path !== undefined && path !== '') out.path = path;
  return out;
}

/**
 * fc.assert with the suite's settings. On failure the error names the seed, the path and the counterexample
 * (fast-check's report), plus the command that replays it.
 */
export function check<T>(prop: fc.IProperty<T>, numRuns: number, extra: fc.Parameters<T> = {}): void {
  const params: fc.Parameters<T> = { numRuns, includeErrorInReport: true, ...replay(), ...extra };
  if (FULL) console.log(`${expect.getState().currentTestName}: seed ${params.seed ?? fc.readConfigureGlobal().seed}`);
  try {
    fc.assert(prop, params);
  } catch (e) {
    const msg = e instanceof Error ? e.message : String(e);
    const m = /seed: (-?\d+), path: "([^"]*)"/.exec(msg);
    const hint = m ? `\nReplay: VL_SEED=${m[1]} VL_PATH=${m[2]} npx vitest run tests/properties` : '';
    throw new Error(`${msg}${hint}`, { cause: e });
  }
}
