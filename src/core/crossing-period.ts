/**
 * A period measured as a student times a swing: between successive zero crossings of a channel in the same
 * direction (upward, or downward, as the first crossing goes). Crossings are bracketed by sign changes on a grid
 * of the dense output and refined by bisection to the double's resolution of t; a start exactly at zero counts
 * as a crossing in the direction the channel leaves it.
 */
import type { Trajectory } from './trajectory.ts';
import { rootOn } from './refine.ts';

export interface CrossingPeriod {
  /** The crossings used (s), all in the first crossing's direction. */
  crossings: number[];
  /** +1 upward, −1 downward. */
  direction: 1 | -1;
  /** The mean period (last − first)/(count − 1), or null with fewer than two crossings. */
  period: number | null;
  /** The largest difference of one period from another (s); 0 for a single period. */
  spread: number;
}

export function crossingPeriod(traj: Trajectory, channel: string, samples = 4000): CrossingPeriod {
  const t0 = traj.t0, t1 = traj.tReached;
  const g = (t: number): number => traj.at(t)[channel];
  const n = Math.max(8, Math.floor(samples));
  const all: { t: number; dir: 1 | -1 }[] = [];
  let ta = t0, ga = g(t0);
  for (let i = 1; i <= n && t1 > t0; i++) {
    const tb = i === n ? t1 : t0 + ((t1 - t0) * i) / n, gb = g(tb);
    // A sample at exactly zero is stepped over: the crossing is bracketed by the nonzero samples either side.
    if (gb === 0 || !Number.isFinite(gb)) continue;
    if (ga === 0) { if (ta === t0) all.push({ t: t0, dir: gb > 0 ? 1 : -1 }); }
    else if ((ga > 0) !== (gb > 0)) all.push({ t: rootOn(g, ta, tb), dir: gb > 0 ? 1 : -1 });
    ta = tb; ga = gb;
  }
  const direction = all[0]?.dir ?? 1;
  const crossings = all.filter((c) => c.dir === direction).map((c) => c.t);
  const m = crossings.length;
  const periods = crossings.slice(1).map((t, i) => t - crossings[i]);
  const spread = periods.length ? Math.max(...periods) - Math.min(...periods) : 0;
  return { crossings, direction, period: m >= 2 ? (crossings[m - 1] - crossings[0]) / (m - 1) : null, spread };
}
