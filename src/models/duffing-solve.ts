/**
 * The `duffing` time history from our integrator (equations in duffing.ts): state [x, ẋ, θ], channels
 *   x (m), v (m/s), F = F0 cos θ (N), forcingFreq = Ω(t) (rad/s); KE = ½ m ẋ², PE = ½ k x² + ¼ k3 x⁴ (zero at x = 0;
 *   a softening spring's is positive inside its barrier, where the run stays), Ediss = ∫ c ẋ² dt,
 *   Ein = ∫ F ẋ dt (J; the last two integrated as extra states, energy-rates.ts).
 * A softening run (k3 < 0) stops with a plain notice when |x| first exceeds the barrier √(k/|k3|): tReached is
 * the last time inside it, and nothing past it is ever shown (so no run-away values and never NaN).
 */
import type { Trajectory } from '../core/trajectory.ts';
import { duffingDamping, duffingRhs, forcingFrequencyAt, softeningBarrier, type DuffingParams } from './duffing.ts';
import { lastTimeInsideBarrier, truncateAt } from './duffing-barrier.ts';
import { integrate } from './integrate.ts';
import { withEnergyRates } from './energy-rates.ts';
import { ENERGY_KEYS } from '../core/energy-channels.ts';

export const DUFFING_CHANNELS = ['x', 'v', 'F', 'forcingFreq', ...ENERGY_KEYS] as const;

export function solveDuffing(p: DuffingParams): Trajectory {
  const c = duffingDamping(p);
  const amp = displacementScale(p);
  const wEff = Math.sqrt((p.k + Math.max(p.k3, 0) * amp * amp) / p.m);
  const wMax = Math.max(wEff, p.Omega, p.sweep === 'on' ? p.Omega2 : 0);
  const traj = integrate(
    {
      // [x, ẋ, θ, Ediss, Ein]: the dashpot dissipates c ẋ², the force puts in F0 cos θ · ẋ.
      rhs: withEnergyRates(duffingRhs(p), 3, (_t, y) => c * y[1] * y[1], (_t, y) => p.F0 * Math.cos(y[2]) * y[1]),
      y0: [p.x0, p.v0, 0, 0, 0],
      tEnd: p.tEnd,
      scale: [amp, amp * wMax, Math.max(1, wMax * p.tEnd), 1, 1],
      shortestPeriod: (2 * Math.PI) / wMax,
      errorDimension: 3,
    },
    DUFFING_CHANNELS,
    (t, y, out) => {
      out[0] = y[0];
      out[1] = y[1];
      out[2] = p.F0 * Math.cos(y[2]);
      out[3] = forcingFrequencyAt(p, t);
      const x2 = y[0] * y[0];
      out[4] = 0.5 * p.m * y[1] * y[1]; out[5] = 0.5 * p.k * x2 + 0.25 * p.k3 * x2 * x2; out[6] = y[3]; out[7] = y[4];
    },
  );
  const B = softeningBarrier(p);
  const tStop = lastTimeInsideBarrier(traj, 'x', B);
  return tStop === null ? traj : truncateAt(traj, tStop, barrierNotice(B, tStop, p.tEnd));
}

function barrierNotice(B: number, tStop: number, tEnd: number): string {
  const r = (x: number): string => String(Number(x.toPrecision(3)));
  const when = tStop > 0 ? `at t = ${r(tStop)} s` : 'at the start';
  return `The mass went over the top of the softening spring's potential (|x| = √(k/|k3|) = ${r(B)} m) ${when}: beyond it the spring pushes the mass away and x runs off to infinity, so the model ends there; showing the first ${r(tStop)} s of ${r(tEnd)} s.`;
}

/**
 * A typical |x| (m) for the absolute tolerance: the larger of the free amplitude that the starting energy
 * reaches on the (hardening or linear) spring and the static deflection under F0, k x + k3 x³ = F0, whichever
 * term dominates; for a softening spring no more than the barrier.
 */
function displacementScale(p: DuffingParams): number {
  const hard = Math.max(p.k3, 0);
  const E = 0.5 * p.m * p.v0 * p.v0 + 0.5 * p.k * p.x0 * p.x0 + 0.25 * hard * p.x0 ** 4;
  const free = hard > 0 ? Math.min(Math.sqrt((2 * E) / p.k), Math.pow((4 * E) / hard, 0.25)) : Math.sqrt((2 * E) / p.k);
  const stat = hard > 0 ? Math.min(p.F0 / p.k, Math.cbrt(p.F0 / hard)) : Math.min(p.F0 / p.k, softeningBarrier(p));
  const s = Math.max(free, stat, Math.abs(p.x0));
  return Number.isFinite(s) && s > 0 ? s : 1;
}
