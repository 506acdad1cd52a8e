/**
 * The swept amplitude of a `duffing` run: the envelope of x(t) read against the instantaneous forcing frequency
 * Ω(t), so a slow sweep can be laid over the harmonic-balance curve A(Ω) and its jumps seen. One point per
 * forcing period: the largest |x| at a turning point (ẋ = 0) inside that period, at the Ω of that turning point.
 * Read off the dense output on a grid finer than the integrator's steps, each turning point refined by the
 * secant through the bracketing v samples; geometry of the solved trajectory only, no new physics.
 */
import type { Trajectory } from '../../core/trajectory.ts';
import { forcingFrequencyAt, forcingPhaseAt, type DuffingParams } from '../../models/duffing.ts';

type SweepParams = Pick<DuffingParams, 'Omega' | 'Omega2' | 'sweep' | 'tEnd'>;

export interface SweptAmplitude {
  /** Ω(t) at each period's largest turning point (rad/s). */
  Omega: number[];
  /** That largest |x| (m). */
  A: number[];
  /** Its time (s). */
  t: number[];
}

/**
 * Integrator steps per grid point: at rtol 1e-10 the steps resolve the motion (about 100 a period), so a point
 * every four steps (about 25 a period) still brackets every turning point, each refined by the secant through the
 * two v samples around it (v is nearly straight there, so |x| at the root is right to many digits). Each lookup
 * costs a few µs, and this runs on every change of the parameters.
 */
const STEPS_PER_SAMPLE = 4;
const MIN_SAMPLES = 4000;
const MAX_SAMPLES = 100_000;

export function sweptAmplitude(traj: Trajectory, p: SweepParams): SweptAmplitude {
  const out: SweptAmplitude = { Omega: [], A: [], t: [] };
  const span = traj.tReached - traj.t0;
  if (!(span > 0)) return out;
  const n = Math.min(MAX_SAMPLES, Math.max(MIN_SAMPLES, Math.round((traj.stats?.steps ?? 0) / STEPS_PER_SAMPLE)));
  let period = -1, best = -1, bestT = 0;
  const flush = (): void => {
    if (best < 0) return;
    out.Omega.push(forcingFrequencyAt(p, bestT));
    out.A.push(best);
    out.t.push(bestT);
  };
  let prev = traj.at(traj.t0);
  for (let i = 1; i <= n; i++) {
    const t = traj.t0 + (span * i) / n;
    const f = traj.at(t);
    const v0 = prev.v, v1 = f.v;
    if ((v0 > 0 && v1 <= 0) || (v0 < 0 && v1 >= 0)) {
      const s = v0 === v1 ? 1 : v0 / (v0 - v1);
      const tt = prev.t + s * (f.t - prev.t);
      const a = Math.abs(traj.at(tt).x);
      const k = Math.floor(forcingPhaseAt(p, tt) / (2 * Math.PI));
      if (k !== period) { flush(); period = k; best = -1; }
      if (a > best) { best = a; bestT = tt; }
    }
    prev = f;
  }
  flush();
  return out;
}
