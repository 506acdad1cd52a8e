/**
 * Where a softening Duffing run first leaves its potential well: the first t with |x(t)| > B, B = √(k/|k3|).
 * Beyond B the model has no meaning for the page (x runs off to infinity in finite time), so the solve ends at
 * the last time inside: found by scanning the dense output on a grid finer than the integrator's steps and
 * bisecting the first bracket to the last double inside (|x(t*)| ≤ B < |x(t* + ulp)|, up to rounding).
 */
import type { Trajectory } from '../core/trajectory.ts';

/**
 * Grid points per integrator step in the scan. The steps resolve the motion (≈ 100 a period at rtol 1e-10), so an
 * excursion past B short enough to fall between samples a quarter step apart rises above B by only ~1e-5 of the
 * amplitude. The cap is about 4 a step at the step cap of a 3-state solve (≈ 0.5 s of lookups at worst).
 */
const SAMPLES_PER_STEP = 4;
const MIN_SAMPLES = 2000;
const MAX_SAMPLES = 1_100_000;

/**
 * The last time inside the barrier before |x| first exceeds it, or null if |x| ≤ B on all of [t0, tReached].
 * `channel` names the displacement channel of `traj`.
 */
export function lastTimeInsideBarrier(traj: Trajectory, channel: string, barrier: number): number | null {
  if (!Number.isFinite(barrier)) return null;
  const outside = (t: number): boolean => Math.abs(traj.at(t)[channel]) > barrier;
  const { t0, tReached } = traj;
  if (outside(t0)) return t0;
  const steps = traj.stats?.steps ?? 0;
  const n = Math.min(MAX_SAMPLES, Math.max(MIN_SAMPLES, SAMPLES_PER_STEP * steps));
  const span = tReached - t0;
  let prev = t0;
  for (let i = 1; i <= n; i++) {
    const t = i === n ? tReached : t0 + (span * i) / n;
    if (outside(t)) return bisect(outside, prev, t);
    prev = t;
  }
  return null;
}

/** Bisect [inside, out] down to adjacent doubles; returns the inside end. */
function bisect(outside: (t: number) => boolean, inside: number, out: number): number {
  let lo = inside, hi = out;
  for (let i = 0; i < 200; i++) {
    const mid = lo + 0.5 * (hi - lo);
    if (mid <= lo || mid >= hi) break;
    if (outside(mid)) hi = mid;
    else lo = mid;
  }
  return lo;
}

/** A trajectory cut at tStop (tReached = tStop, every lookup clamped there) with a notice as its truncation. */
export function truncateAt(traj: Trajectory, tStop: number, notice: string): Trajectory {
  return {
    t0: traj.t0,
    tEnd: traj.tEnd,
    tReached: tStop,
    truncated: notice,
    channels: traj.channels,
    stats: traj.stats,
    at: (t) => traj.at(Math.min(t, tStop)),
  };
}
