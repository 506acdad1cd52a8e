/**
 * The run behind the page's amplitude plot. The shared curve plots see only (params, derived), but the swept
 * amplitude is read off the solved trajectory; panels are handed the trajectory on every solve, before the plots
 * are redrawn (src/shell/view-bindings.ts), so the phase panel records it here and the amplitude plot reads it.
 * Should the parameters ever not match the recorded run, the run is solved again here, so the plot is never stale.
 */
import type { Trajectory } from '../../core/trajectory.ts';
import { solveDuffing } from '../../models/duffing-solve.ts';
import { sweptAmplitude, type SweptAmplitude } from './swept-amplitude.ts';
import type { DuffingDemoParams } from './params.ts';

type P = DuffingDemoParams;

const KEYS = ['m', 'k', 'k3', 'zeta', 'F0', 'Omega', 'sweep', 'Omega2', 'x0', 'v0', 'tEnd'] as const;

let last: { p: P; traj: Trajectory } | null = null;
const swept = new WeakMap<Trajectory, SweptAmplitude>();

function same(a: P, b: P): boolean {
  return a === b || KEYS.every((k) => a[k] === b[k]);
}

export function recordRun(p: P, traj: Trajectory): void {
  last = { p, traj };
}

/** The trajectory for p: the recorded run, or a fresh solve if p is not the recorded one. */
export function runFor(p: P): Trajectory {
  if (!last || !same(last.p, p)) last = { p, traj: solveDuffing(p) };
  return last.traj;
}

/** The swept amplitude of the run for p (null with the sweep off). */
export function sweptFor(p: P): SweptAmplitude | null {
  return p.sweep === 'on' ? envelopeFor(p) : null;
}

/** The largest |x| of each forcing period of the run for p, computed once per trajectory. */
export function envelopeFor(p: P): SweptAmplitude {
  const traj = runFor(p);
  let s = swept.get(traj);
  if (!s) {
    s = sweptAmplitude(traj, p);
    swept.set(traj, s);
  }
  return s;
}
