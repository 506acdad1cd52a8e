/**
 * The Poincaré section of a `duffing` run: the state (x, ẋ) once per forcing period, at the times t_n where the
 * forcing phase θ(t) = 2πn (n = 0, 1, …), i.e. stroboscopically in step with the force. A periodic steady state
 * at the forcing frequency is one dot; the transient spirals into it; sub-harmonics and chaos show as several dots
 * or a cloud. With the sweep, θ = Ω t + (Ω₂ − Ω) t²/(2 tEnd), so t_n is the root of a quadratic, taken in the
 * form 2c/(b + √(b² + 4ac)) that has no cancellation (its √ is Ω(t_n) ≥ 0).
 */
import type { Trajectory } from '../../core/trajectory.ts';
import type { DuffingParams } from '../../models/duffing.ts';

type SweepParams = Pick<DuffingParams, 'Omega' | 'Omega2' | 'sweep' | 'tEnd'>;

/** At most this many dots (the slider corner tEnd = 200 s at 40 rad/s has 1 274). */
export const MAX_DOTS = 5000;

/** The times t_n ≤ tMax (s) where θ(t_n) = 2πn, from n = 0, at most MAX_DOTS of them. */
export function poincareTimes(p: SweepParams, tMax: number): number[] {
  const b = p.Omega;
  const a = p.sweep === 'on' ? (p.Omega2 - p.Omega) / (2 * p.tEnd) : 0;
  const out: number[] = [0];
  for (let n = 1; n < MAX_DOTS; n++) {
    const c = 2 * Math.PI * n;
    const disc = b * b + 4 * a * c;
    if (!(disc >= 0)) break;
    const den = b + Math.sqrt(disc);
    if (!(den > 0)) break;
    const t = (2 * c) / den;
    if (!(t <= tMax)) break;
    out.push(t);
  }
  return out;
}

export interface PoincareSection {
  t: number[];
  x: number[];
  v: number[];
}

/** The section of a solved run: (x, v) at every t_n up to the last time solved. */
export function poincareSection(traj: Trajectory, p: SweepParams): PoincareSection {
  const t = poincareTimes(p, traj.tReached);
  const x: number[] = [], v: number[] = [];
  for (const ti of t) {
    const f = traj.at(ti);
    x.push(f.x);
    v.push(f.v);
  }
  return { t, x, v };
}
