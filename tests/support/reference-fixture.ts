/**
 * Test support (Node only, imported by *.test.ts files): read a reference answer from ../shared/reference and
 * measure a trajectory against it with the spec's error measure
 *   e = max over the reference grid of |ours − ref| / max(max |ref|, 1e-12), per channel.
 */
import type { Trajectory } from '../../src/core/trajectory.ts';

export { loadReference } from './shared-dir.ts';

export function seriesError(traj: Trajectory, t: readonly number[], ref: readonly number[], channel: string): number {
  let peak = 0, worst = 0;
  for (const v of ref) peak = Math.max(peak, Math.abs(v));
  t.forEach((ti, i) => { worst = Math.max(worst, Math.abs(traj.at(ti)[channel] - ref[i])); });
  return worst / Math.max(peak, 1e-12);
}
