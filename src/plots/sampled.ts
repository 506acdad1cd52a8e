/** A trajectory sampled once per solve for every plot: uniform in t over what was solved. */
import { channelReader, type Trajectory } from '../core/trajectory.ts';

export interface Sampled {
  t: Float64Array;
  values: Record<string, Float64Array>;
}

export function sampleTrajectory(traj: Trajectory, n = 1200): Sampled {
  const t = new Float64Array(n + 1);
  const values: Record<string, Float64Array> = {};
  const cols = traj.channels.map((c) => (values[c] = new Float64Array(n + 1)));
  const read = channelReader(traj), row: number[] = new Array(cols.length).fill(0);
  const span = traj.tReached - traj.t0;
  for (let i = 0; i <= n; i++) {
    const ti = traj.t0 + (span * i) / n;
    t[i] = ti;
    read(ti, row);
    for (let c = 0; c < cols.length; c++) cols[c][i] = row[c];
  }
  return { t, values };
}
