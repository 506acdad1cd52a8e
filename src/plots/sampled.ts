/** A trajectory sampled once per solve for every plot: uniform in t over what was solved. */
import type { Trajectory } from '../core/trajectory.ts';

export interface Sampled {
  t: Float64Array;
  values: Record<string, Float64Array>;
}

export function sampleTrajectory(traj: Trajectory, n = 1200): Sampled {
  const t = new Float64Array(n + 1);
  const values: Record<string, Float64Array> = {};
  for (const c of traj.channels) values[c] = new Float64Array(n + 1);
  const span = traj.tReached - traj.t0;
  for (let i = 0; i <= n; i++) {
    const ti = traj.t0 + (span * i) / n;
    t[i] = ti;
    const f = traj.at(ti);
    for (const c of traj.channels) values[c][i] = f[c];
  }
  return { t, values };
}
