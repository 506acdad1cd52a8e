/**
 * Settling time read off a trajectory: the last time |x| leaves a band of ±share·A1 around 0, A1 the first
 * amplitude (the first local maximum of |x|, or |x(t0)| when |x| falls from the start). Found on the dense
 * output: the maxima of |x| are bracketed on a grid and refined by golden-section search, the last one above the
 * band is followed down to where |x| crosses it, and that crossing is refined by bisection to the double's
 * resolution of t. A run whose |x| is still outside the band at the end does not settle within it.
 */
import type { Trajectory } from './trajectory.ts';
import { maxOn, rootOn } from './refine.ts';

export type Settling =
  | { kind: 'settles'; t: number; band: number; first: number }
  | { kind: 'late'; band: number; first: number }
  | { kind: 'rest' };

export function settlingTime(traj: Trajectory, channel: string, share: number, samples = 4000): Settling {
  const t0 = traj.t0, t1 = traj.tReached;
  const g = (t: number): number => Math.abs(traj.at(t)[channel]);
  const n = Math.max(8, Math.floor(samples));
  const dt = (t1 - t0) / n;
  const ts = Array.from({ length: n + 1 }, (_, i) => (i === n ? t1 : t0 + i * dt));
  const v = ts.map(g);
  if (!(t1 > t0) || !v.every(Number.isFinite)) return { kind: 'rest' };
  // Maxima of |x|: the start when |x| falls from it, then every interior local maximum, refined.
  const maxima: { t: number; value: number }[] = [];
  if (v[0] >= v[1]) maxima.push({ t: t0, value: v[0] });
  for (let i = 1; i < n; i++) if (v[i] > v[i - 1] && v[i] >= v[i + 1]) maxima.push(maxOn(g, ts[i - 1], ts[i + 1]));
  const first = maxima.length ? maxima[0].value : v[0];
  if (!(first > 0)) return { kind: 'rest' };
  const band = share * first;
  if (v[n] > band) return { kind: 'late', band, first };
  let last = -1;
  for (let k = maxima.length - 1; k >= 0; k--) if (maxima[k].value > band) { last = k; break; }
  if (last < 0) return { kind: 'settles', t: t0, band, first };
  const tp = maxima[last].t;
  let j = ts.findIndex((t) => t > tp);
  while (j < n && v[j] > band) j++;
  return { kind: 'settles', t: rootOn((t) => g(t) - band, tp, ts[j]), band, first };
}
