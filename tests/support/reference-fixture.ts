/**
 * Test support (Node only, imported by *.test.ts files): read a reference answer from ../shared/reference and
 * measure a trajectory against it with the spec's error measure
 *   e = max over the reference grid of |ours − ref| / max(max |ref|, 1e-12), per channel,
 * and hold it at a case's bound.
 *
 * The spec promises e ≤ 1e-6 (the checker, src/cli/check-reference.test.ts, holds the public promise); the
 * integrator runs at rtol 1e-10 and does far better, so each reference test holds each case at about ten times
 * the error it has today (rounded up to one significant digit). A regression in the integrator or in a model's
 * tolerance scaling (rtol 1e-10 → 1e-8, an atol scaled to the wrong size) then fails, where 1e-6 would pass it.
 */
import { expect } from 'vitest';
import type { Trajectory } from '../../src/core/trajectory.ts';

export { loadReference } from './shared-dir.ts';

/** The spec's accuracy promise for every series. */
export const SPEC_E = 1e-6;

export function seriesError(traj: Trajectory, t: readonly number[], ref: readonly number[], channel: string): number {
  let peak = 0, worst = 0;
  for (const v of ref) peak = Math.max(peak, Math.abs(v));
  t.forEach((ti, i) => { worst = Math.max(worst, Math.abs(traj.at(ti)[channel] - ref[i])); });
  return worst / Math.max(peak, 1e-12);
}

/** The spec's e of sampled values against the reference's (both on the reference grid). */
export function specError(ours: ArrayLike<number>, theirs: readonly number[]): number {
  let worst = 0, peak = 0;
  theirs.forEach((v, i) => { worst = Math.max(worst, Math.abs(ours[i] - v)); peak = Math.max(peak, Math.abs(v)); });
  return worst / Math.max(peak, 1e-12);
}

/**
 * e of case `id` within its bound from `bounds` (a case without one fails: a new reference case needs its own
 * measured bound); no bound may exceed the spec's.
 */
export function expectHeld(e: number, bounds: Readonly<Record<string, number>>, id: string, what = ''): void {
  const bound = bounds[id];
  expect(bound, `${id}: no bound for this reference case`).toBeDefined();
  expect(bound).toBeLessThanOrEqual(SPEC_E);
  expect(e, `${id} ${what}`).toBeLessThanOrEqual(bound);
}
