/**
 * Reading a decaying oscillation off its trajectory, as a student reads it off a plot:
 *   peaks    the local maxima of a channel (t, value), located on the dense output, not on plot samples;
 *   δ        the logarithmic decrement between peaks i and j = i + n: δ = (1/n)·ln(x_i / x_j);
 *   ζ        the damping ratio it implies, ζ = δ / √(4π² + δ²) (exact for viscous damping: successive
 *            maxima of x(t) = A e^{−ζωn t} cos(ωd t − φ) are one damped period Td apart and in the ratio
 *            e^{ζωn Td} = e^{2πζ/√(1−ζ²)}).
 * Maxima are bracketed on a grid of `samples` points, then refined by golden-section search to the double's
 * resolution of t (the value's error is second order in that of t).
 */
import type { Trajectory } from './trajectory.ts';
import { maxOn as refineMax } from './refine.ts';

export interface Peak { t: number; value: number }

/** The interior local maxima of a channel over the time solved, at most `max` of them, in time order. */
export function peaksOf(traj: Trajectory, channel: string, samples = 2000, max = 50): Peak[] {
  const t0 = traj.t0, t1 = traj.tReached;
  if (!(t1 > t0)) return [];
  const g = (t: number): number => traj.at(t)[channel];
  const dt = (t1 - t0) / samples;
  const out: Peak[] = [];
  let a = g(t0), b = g(t0 + dt);
  for (let i = 2; i <= samples && out.length < max; i++) {
    const c = g(t0 + i * dt);
    if (b > a && b >= c && Number.isFinite(b)) out.push(refineMax(g, t0 + (i - 2) * dt, t0 + i * dt));
    a = b; b = c;
  }
  return out;
}

/** δ between peaks i and j (0-based, j > i, both positive), per cycle; null where it is not defined. */
export function logDecrement(peaks: readonly Peak[], i: number, j: number): number | null {
  const p = peaks[i], q = peaks[j];
  if (!p || !q || !(j > i) || !(p.value > 0) || !(q.value > 0)) return null;
  const d = Math.log(p.value / q.value) / (j - i);
  return Number.isFinite(d) ? d : null;
}

/** The damping ratio a logarithmic decrement implies. */
export function zetaFromDecrement(delta: number): number {
  return delta / Math.sqrt(4 * Math.PI * Math.PI + delta * delta);
}
