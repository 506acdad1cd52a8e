/**
 * The energy check of the spec's added channels: on n + 1 equally spaced times of a run, the largest change of
 * KE + PE + Ediss − Ein from its value at t = 0, relative to the run's largest kinetic energy.
 */
import type { Trajectory } from '../../src/core/trajectory.ts';

export function energyDrift(traj: Trajectory, n = 2000): { drift: number; maxKE: number } {
  const f0 = traj.at(0);
  const e0 = f0.KE + f0.PE + f0.Ediss - f0.Ein;
  let worst = 0, maxKE = 0;
  for (let i = 0; i <= n; i++) {
    const f = traj.at((traj.tReached * i) / n);
    maxKE = Math.max(maxKE, f.KE);
    worst = Math.max(worst, Math.abs(f.KE + f.PE + f.Ediss - f.Ein - e0));
  }
  return { drift: worst / maxKE, maxKE };
}
