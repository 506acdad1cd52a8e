/**
 * The energy check of the spec's energy channels: over a fine grid of the solved run, the largest change of
 * KE + PE + Ediss − Ein from its t = 0 value, relative to the run's largest kinetic energy. The balance is an
 * independent form of the physics: each term is computed from its own formula (½mv², ½kx², the integrated
 * powers), so an error in any one — a wrong sign, a missing dashpot, the wrong work — shows as drift.
 */
import type { Trajectory } from '../../src/core/trajectory.ts';

export function balanceDrift(traj: Trajectory, samples = 4000): { drift: number; maxKE: number } {
  const t0 = traj.t0, t1 = traj.tReached;
  const balance = (t: number): { b: number; ke: number } => {
    const f = traj.at(t);
    for (const k of ['KE', 'PE', 'Ediss', 'Ein']) if (!Number.isFinite(f[k])) throw new Error(`${k} is not finite at t = ${t}`);
    return { b: f.KE + f.PE + f.Ediss - f.Ein, ke: f.KE };
  };
  const b0 = balance(t0).b;
  let worst = 0, maxKE = 0;
  for (let i = 0; i <= samples; i++) {
    const { b, ke } = balance(t0 + ((t1 - t0) * i) / samples);
    worst = Math.max(worst, Math.abs(b - b0));
    maxKE = Math.max(maxKE, ke);
  }
  return { drift: maxKE > 0 ? worst / maxKE : worst, maxKE };
}

/** The same check under the name the pendulum and chain tests use (n + 1 times). */
export function energyDrift(traj: Trajectory, n = 2000): { drift: number; maxKE: number } {
  return balanceDrift(traj, n);
}
